/**
 * The widgets' custom-elements.json (the Custom Elements Manifest format), made by
 * @custom-elements-manifest/analyzer with one plugin of ours, `pbrWidgetsPlugin`.
 *
 * The analyzer reads classes from source, but a widget's parameters are not in its class: they
 * are its schema (src/state), turned into accessors at run time by `defineWidget`
 * (src/widgets/base/element.ts), and the tag is given to `defineWidget`, not to
 * `customElements.define`. So the plugin reads from each element module the facts the analyzer
 * does not know to look for (the `defineWidget('pbr-x', PbrX)` call, the names in
 * `static schema`, `static commonAttributes` and `static extraAttributes`, the type of the
 * `readout` getter, the detail type of each `new CustomEvent<T>(name)`), takes each schema's
 * parameters from WIDGET_SCHEMAS (below), and writes the public interface of
 * each element: every attribute and property with type, default and description, the events
 * with their detail types, and the read-out. The manifest describes the bundle: one module,
 * the bundle's file, that declares every class.
 *
 * `custom-elements-manifest.config.mjs` (the `cem analyze` CLI, run by `npm run build:widgets`)
 * and the reference page (./reference-template.ts, via `analyzeWidgets`) use the same modules
 * and plugin, so the page and the manifest say the same.
 */
import { readdirSync, readFileSync } from 'node:fs';
import path from 'node:path';
import * as analyzer from '@custom-elements-manifest/analyzer';
import type { AnalyzePhaseParams, Plugin } from '@custom-elements-manifest/analyzer';
import type { Attribute, ClassDeclaration, ClassField, ClassMethod, CustomElement, Event, Package, Reference } from 'custom-elements-manifest/schema';
import { ENERGY_SCHEMA } from '../state/energy.ts';
import { PLAYGROUND_SCHEMA } from '../state/playground.ts';
import { FURNACE_SCHEMA } from '../state/furnace.ts';
import { IBL_SCHEMA } from '../state/ibl.ts';
import { LOBE_SCHEMA } from '../state/lobe.ts';
import { MATERIAL_SCHEMA } from '../state/material.ts';
import type { Schema } from '../state/schema.ts';
import { defaultText, manifestDescription, typeText } from './reference-schema.ts';

/**
 * Every widget schema, by the name its element class assigns to `static schema` (the plugin
 * reads that name from the source), in the order the manifest and the reference list the
 * widgets. A widget whose schema is missing here fails the analysis, naming this table.
 */
export const WIDGET_SCHEMAS: Readonly<Record<string, Schema>> = {
  MATERIAL_SCHEMA,
  LOBE_SCHEMA,
  ENERGY_SCHEMA,
  FURNACE_SCHEMA,
  IBL_SCHEMA,
  PLAYGROUND_SCHEMA,
};

type Ts = AnalyzePhaseParams['ts'];
type Node = AnalyzePhaseParams['node'];

/** The module path the manifest gives every class: the bundle's entry, beside the manifest. */
export const BUNDLE_MODULE = 'pbr-lab.js';

/** The class holding what every widget shares (change event, common attributes). */
const BASE_CLASS = 'PbrElement';

/** Events are named in code without prose; what an author needs to know of each. */
const EVENT_DESCRIPTIONS: Readonly<Record<string, string>> = {
  change:
    'A parameter took a new value (after validation): detail { name, value, source }, source one of attribute, property, control, pointer, keyboard. Bubbles and is composed.',
  'pbr-pick': 'A click (or Enter) picked a point of the surface: detail holds every BRDF term there, from the TS reference. Bubbles and is composed.',
};

/**
 * A class of the manifest, with the custom-element fields (the schema package's
 * ElementDoc omits them) and fields that name their attribute.
 */
export type ElementDoc = Omit<ClassDeclaration, 'members'> &
  Partial<Pick<CustomElement, 'tagName' | 'attributes' | 'events' | 'customElement'>> & { members?: MemberDoc[] };
export type MemberDoc = (ClassField & { attribute?: string }) | ClassMethod;

/** What the plugin reads from one class's source that the analyzer does not. */
interface ClassFacts {
  tag?: string;
  schemaName?: string;
  commonAttributes?: string[];
  extraAttributes?: string[];
  readoutType?: string;
  /** Event name -> `CustomEvent<Detail>`. */
  events: Map<string, string>;
  /** First paragraph of the module's header comment. */
  summary?: string;
}

/** A custom element of the manifest, with the schema the plugin gave it. */
export interface WidgetDoc {
  readonly declaration: ElementDoc;
  readonly schema: Schema;
}

/**
 * The element modules, relative to `root`: the base, then each widget folder's element.ts
 * (a new widget folder is picked up without a list to update).
 */
export function widgetModules(root: string): string[] {
  const dir = path.join(root, 'src/widgets');
  const folders = readdirSync(dir, { withFileTypes: true })
    .filter((e) => e.isDirectory() && e.name !== 'base')
    .map((e) => e.name)
    .sort();
  const modules = folders.map((f) => `src/widgets/${f}/element.ts`).filter((f) => readdirSync(path.join(root, path.dirname(f))).includes('element.ts'));
  return ['src/widgets/base/element.ts', ...modules];
}

/** A string array literal (`['a', 'b'] as const`), or undefined for anything else. */
function stringArray(ts: Ts, node: Node | undefined): string[] | undefined {
  let n = node;
  while (n && (ts.isAsExpression(n) || ts.isSatisfiesExpression(n) || ts.isParenthesizedExpression(n))) n = n.expression;
  if (!n || !ts.isArrayLiteralExpression(n)) return undefined;
  return n.elements.filter(ts.isStringLiteralLike).map((e) => e.text);
}

/** The name of the class declaration `node` is inside, if any. */
function enclosingClass(ts: Ts, node: Node): string | undefined {
  for (let n: Node | undefined = node.parent; n; n = n.parent) if (ts.isClassDeclaration(n)) return n.name?.text;
  return undefined;
}

/**
 * `text` without the notes for maintainers an author cannot use: parentheses that cite a source
 * file ("(./pick.ts)", "(src/...)") or a class's statics ("(a widget that has `compact` in its
 * commonAttributes)").
 */
export function withoutSourceNotes(text: string): string {
  return text
    .replace(/\s*\([^()]*(\.\/|src\/|commonAttributes|extraAttributes)[^()]*\)/g, '')
    .replace(/\s+/g, ' ')
    .trim();
}

/** The first paragraph of the module's header comment, without source notes. */
export function headerSummary(source: string): string | undefined {
  const m = /^\s*\/\*\*([\s\S]*?)\*\//.exec(source);
  if (!m) return undefined;
  const lines = m[1]!.split('\n').map((l) => l.replace(/^\s*\* ?/, ''));
  const start = lines.findIndex((l) => l.trim() !== '');
  const end = lines.findIndex((l, i) => i > start && l.trim() === '');
  const text = withoutSourceNotes(lines.slice(start, end < 0 ? undefined : end).join(' '));
  return text || undefined;
}

/** Collects ClassFacts from one module's AST (the analyze phase visits every node). */
function readFacts(ts: Ts, node: Node, moduleDoc: AnalyzePhaseParams['moduleDoc'], facts: Map<string, ClassFacts>): void {
  const of = (name: string) => {
    let f = facts.get(name);
    if (!f) {
      f = { events: new Map() };
      facts.set(name, f);
    }
    return f;
  };
  if (ts.isSourceFile(node)) {
    const summary = headerSummary(node.getFullText());
    for (const s of node.statements) if (ts.isClassDeclaration(s) && s.name && summary) of(s.name.text).summary = summary;
    return;
  }
  // defineWidget('pbr-x', PbrX): the tag, and the definition export the analyzer links to the class.
  if (ts.isCallExpression(node) && ts.isIdentifier(node.expression) && node.expression.text === 'defineWidget') {
    const [tag, cls] = node.arguments;
    if (!tag || !cls || !ts.isStringLiteralLike(tag) || !ts.isIdentifier(cls)) return;
    of(cls.text).tag = tag.text;
    moduleDoc.exports = [
      ...(moduleDoc.exports ?? []),
      { kind: 'custom-element-definition', name: tag.text, declaration: { name: cls.text, module: moduleDoc.path ?? '' } },
    ];
    return;
  }
  if (ts.isPropertyDeclaration(node) && ts.isIdentifier(node.name) && ts.isClassDeclaration(node.parent) && node.parent.name) {
    const f = of(node.parent.name.text);
    const init = node.initializer;
    if (node.name.text === 'schema' && init && ts.isIdentifier(init)) f.schemaName = init.text;
    if (node.name.text === 'commonAttributes') f.commonAttributes = stringArray(ts, init);
    if (node.name.text === 'extraAttributes') f.extraAttributes = stringArray(ts, init);
    return;
  }
  if (ts.isGetAccessorDeclaration(node) && ts.isIdentifier(node.name) && node.name.text === 'readout' && node.type) {
    const cls = enclosingClass(ts, node);
    if (cls) of(cls).readoutType = node.type.getText();
    return;
  }
  // new CustomEvent<Detail>('name', ...): the event's detail type.
  if (ts.isNewExpression(node) && ts.isIdentifier(node.expression) && node.expression.text === 'CustomEvent') {
    const name = node.arguments?.[0];
    const detail = node.typeArguments?.[0];
    const cls = enclosingClass(ts, node);
    if (cls && name && ts.isStringLiteralLike(name)) of(cls).events.set(name.text, detail ? `CustomEvent<${detail.getText()}>` : 'CustomEvent');
  }
}

const camel = (attribute: string) => attribute.replace(/-([a-z])/g, (_, c: string) => c.toUpperCase());

/** The attribute and the property of one schema parameter. */
function schemaMembers(schema: Schema): { attributes: Attribute[]; fields: MemberDoc[] } {
  const attributes: Attribute[] = [];
  const fields: MemberDoc[] = [];
  for (const [name, spec] of Object.entries(schema)) {
    const common = { type: { text: typeText(spec) }, default: defaultText(spec), description: manifestDescription(spec) };
    attributes.push({ name: spec.attribute, fieldName: name, ...common });
    fields.push({ kind: 'field', name, attribute: spec.attribute, ...common });
  }
  return { attributes, fields };
}

/** An event with the detail type its `new CustomEvent<T>` gives, and what it means. */
function typedEvent(e: Event, facts: ClassFacts, base: ClassFacts): Event {
  const type = facts.events.get(e.name) ?? base.events.get(e.name) ?? e.type.text;
  return { ...e, type: { text: type }, description: e.description || (EVENT_DESCRIPTIONS[e.name] ?? '') };
}

/** A public, non-static member of the element's API (the analyzer also lists internals). */
function isPublic(m: MemberDoc): boolean {
  return !m.static && (m.privacy === undefined || m.privacy === 'public') && !m.name.startsWith('#');
}

/**
 * One widget's public interface, from the analyzer's class (with inherited members) and the
 * facts: schema attributes first, then the common ones it has, then its own extra ones.
 */
function completeWidget(decl: ElementDoc, facts: ClassFacts, base: ClassFacts, common: ReadonlySet<string>, schemas: Readonly<Record<string, Schema>>): Schema {
  const schema = facts.schemaName ? schemas[facts.schemaName] : undefined;
  if (!schema) {
    throw new Error(
      `<${decl.tagName}> (${decl.name}) has schema ${facts.schemaName ?? '(none)'}, which is not in WIDGET_SCHEMAS (src/site/reference-manifest.ts).`,
    );
  }
  const members = (decl.members ?? []).filter(isPublic);
  const fieldOf = (attribute: string) => members.find((m) => m.name === camel(attribute));
  const own = (names: readonly string[] | undefined): Attribute[] =>
    (names ?? []).map((attribute) => {
      const field = fieldOf(attribute);
      const type = field && 'type' in field ? field.type : undefined;
      return { name: attribute, fieldName: camel(attribute), ...(type ? { type } : {}), description: withoutSourceNotes(field?.description ?? '') };
    });
  const { attributes, fields } = schemaMembers(schema);
  decl.attributes = [...attributes, ...own(facts.commonAttributes ?? base.commonAttributes), ...own(facts.extraAttributes ?? base.extraAttributes)];
  const rest = members
    .filter((m) => !(m.name in schema))
    .map((member): MemberDoc => {
      const m = member.description ? { ...member, description: withoutSourceNotes(member.description) } : member;
      if (m.kind !== 'field') return m;
      const attribute = decl.attributes?.find((a) => a.fieldName === m.name)?.name;
      // The widget's own `readout` getter overrides the base's abstract one (of type unknown).
      const { inheritedFrom: _, ...own } = m;
      const typed = m.name === 'readout' && facts.readoutType ? { ...own, type: { text: facts.readoutType }, readonly: true } : m;
      return attribute ? { ...typed, attribute } : typed;
    })
    // A common attribute the widget does not list (the furnace has no `compact`) is not its API,
    // though the base declares its property for every widget.
    .filter((m) => m.kind !== 'field' || !common.has(m.name) || decl.attributes?.some((a) => a.fieldName === m.name));
  decl.members = [...fields, ...rest];
  decl.events = (decl.events ?? []).map((e) => typedEvent(e, facts, base));
  if (facts.summary && !decl.description) decl.description = facts.summary;
  return schema;
}

/** Every `module` of a reference inside `value` pointed at the bundle (the classes' one home). */
function pointAtBundle(value: unknown, modulePath: string): void {
  if (Array.isArray(value)) for (const v of value) pointAtBundle(v, modulePath);
  else if (value && typeof value === 'object') {
    const ref = value as Partial<Reference> & Record<string, unknown>;
    if (typeof ref.name === 'string' && typeof ref.module === 'string' && !ref.package) ref.module = modulePath;
    for (const v of Object.values(ref)) pointAtBundle(v, modulePath);
  }
}

export interface PbrWidgetsPluginOptions {
  /** Schemas by the name a class's `static schema` gives (default WIDGET_SCHEMAS). */
  readonly schemas?: Readonly<Record<string, Schema>>;
  /** The module path every class is given (default BUNDLE_MODULE). */
  readonly modulePath?: string;
  /** Called with every widget and its schema once the manifest is complete. */
  readonly onWidgets?: (widgets: readonly WidgetDoc[]) => void;
}

/** The analyzer plugin: see the header of this file. */
export function pbrWidgetsPlugin(options: PbrWidgetsPluginOptions = {}): Plugin {
  const schemas = options.schemas ?? WIDGET_SCHEMAS;
  const modulePath = options.modulePath ?? BUNDLE_MODULE;
  const facts = new Map<string, ClassFacts>();
  return {
    name: 'pbr-lab-widgets',
    analyzePhase({ ts, node, moduleDoc }) {
      readFacts(ts, node, moduleDoc, facts);
    },
    packageLinkPhase({ customElementsManifest }) {
      const base = facts.get(BASE_CLASS) ?? { events: new Map() };
      const classes = customElementsManifest.modules.flatMap((m) => m.declarations ?? []).filter((d) => d.kind === 'class') as ElementDoc[];
      const order = Object.keys(schemas);
      // The common attributes: every one some widget lists in `static commonAttributes`.
      const common = new Set([...facts.values()].flatMap((f) => f.commonAttributes ?? []));
      const widgets: WidgetDoc[] = classes
        .filter((d) => d.tagName)
        .map((declaration) => ({
          declaration,
          schema: completeWidget(declaration, facts.get(declaration.name) ?? { events: new Map() }, base, common, schemas),
        }))
        .sort((a, b) => order.indexOf(facts.get(a.declaration.name)?.schemaName ?? '') - order.indexOf(facts.get(b.declaration.name)?.schemaName ?? ''));
      const baseClass = classes.find((d) => d.name === BASE_CLASS);
      if (baseClass) {
        baseClass.members = (baseClass.members ?? []).filter(isPublic);
        baseClass.events = (baseClass.events ?? []).map((e) => typedEvent(e, base, base));
      }
      const declarations = [...(baseClass ? [baseClass] : []), ...widgets.map((w) => w.declaration)];
      pointAtBundle(declarations, modulePath);
      customElementsManifest.modules = [
        {
          kind: 'javascript-module',
          path: modulePath,
          declarations,
          exports: [
            ...declarations.map((d) => ({ kind: 'js' as const, name: d.name, declaration: { name: d.name, module: modulePath } })),
            ...widgets.map((w) => ({
              kind: 'custom-element-definition' as const,
              name: w.declaration.tagName ?? '',
              declaration: { name: w.declaration.name, module: modulePath },
            })),
          ],
        },
      ];
      options.onWidgets?.(widgets);
    },
  };
}

/** The analyzer's programmatic entry (its typings declare only the plugin API). */
const { create, ts } = analyzer as unknown as {
  create(options: { modules: unknown[]; plugins: Plugin[]; context?: Record<string, unknown> }): Package;
  ts: Ts;
};

/** Parse the element modules as the analyzer's CLI does. */
export function widgetSourceFiles(root: string, files = widgetModules(root)): unknown[] {
  return files.map((f) => ts.createSourceFile(f, readFileSync(path.join(root, f), 'utf8'), ts.ScriptTarget.ES2015, true));
}

/**
 * The manifest and the widgets in it (with their schemas), computed now from the source, as
 * `cem analyze` with custom-elements-manifest.config.mjs computes it.
 */
export function analyzeWidgets(root: string, options: Omit<PbrWidgetsPluginOptions, 'onWidgets'> = {}): { manifest: Package; widgets: readonly WidgetDoc[] } {
  let widgets: readonly WidgetDoc[] = [];
  const plugin = pbrWidgetsPlugin({ ...options, onWidgets: (w) => (widgets = w) });
  const manifest = create({ modules: widgetSourceFiles(root), plugins: [plugin], context: { dev: false } });
  return { manifest, widgets };
}
