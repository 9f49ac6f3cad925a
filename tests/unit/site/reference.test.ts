/**
 * The custom-elements.json analysis (src/site/reference-manifest.ts) and the reference page
 * (src/site/reference-template.ts): every parameter of every widget's schema is in the
 * manifest, as attribute and property, with its type and default, and on the page; the
 * attributes that are not parameters, the events and the read-out types are what the element
 * classes say. The schemas are imported here directly, not through WIDGET_SCHEMAS, so a widget
 * the table forgot fails too.
 */
import { readFileSync } from 'node:fs';
import path from 'node:path';
import { pathToFileURL } from 'node:url';
import { describe, expect, it } from 'vitest';
import { ENERGY_SCHEMA } from '../../../src/state/energy';
import { FURNACE_SCHEMA } from '../../../src/state/furnace';
import { IBL_SCHEMA } from '../../../src/state/ibl';
import { LOBE_SCHEMA } from '../../../src/state/lobe';
import { MATERIAL_SCHEMA } from '../../../src/state/material';
import { PLAYGROUND_SCHEMA } from '../../../src/state/playground';
import type { Schema } from '../../../src/state/schema';
import { analyzeWidgets, BUNDLE_MODULE, headerSummary, pbrWidgetsPlugin, widgetModules, type ElementDoc } from '../../../src/site/reference-manifest';
import { renderReferencePage } from '../../../src/site/reference-template';
import { defaultText, typeText } from '../../../src/site/reference-schema';

const ROOT = path.resolve(import.meta.dirname, '../../..');

const SCHEMAS: Readonly<Record<string, Schema>> = {
  'pbr-material': MATERIAL_SCHEMA,
  'pbr-lobe': LOBE_SCHEMA,
  'pbr-energy': ENERGY_SCHEMA,
  'pbr-furnace': FURNACE_SCHEMA,
  'pbr-ibl': IBL_SCHEMA,
  'pbr-playground': PLAYGROUND_SCHEMA,
};

/** Attributes that are not schema parameters, per widget (its commonAttributes and extraAttributes). */
const OTHER_ATTRIBUTES: Readonly<Record<string, readonly string[]>> = {
  'pbr-material': ['compact', 'controls', 'label', 'controls-from'],
  'pbr-lobe': ['compact', 'controls', 'compare', 'follow-pick', 'view'],
  'pbr-energy': ['compact', 'controls'],
  'pbr-furnace': ['label'],
  'pbr-ibl': ['compact', 'controls', 'label'],
  'pbr-playground': ['controls', 'exercise', 'label'],
};

const READOUTS: Readonly<Record<string, string>> = {
  'pbr-material': 'MaterialReadout',
  'pbr-lobe': 'LobeElementReadout',
  'pbr-energy': 'EnergyReadout',
  'pbr-furnace': 'FurnaceReadout',
  'pbr-ibl': 'IblReadout',
  'pbr-playground': 'PlaygroundReadout',
};

const { manifest, widgets } = analyzeWidgets(ROOT);
const elements = manifest.modules.flatMap((m) => m.declarations ?? []).filter((d): d is ElementDoc & { tagName: string } => 'tagName' in d && !!d.tagName);
const byTag = new Map(elements.map((d) => [d.tagName, d]));

describe('custom-elements.json', () => {
  it('declares the six widgets, in one module (the bundle), each defined under its tag', () => {
    expect(elements.map((d) => d.tagName)).toEqual(Object.keys(SCHEMAS));
    expect(manifest.modules.map((m) => m.path)).toEqual([BUNDLE_MODULE]);
    const definitions = (manifest.modules[0]!.exports ?? []).filter((e) => e.kind === 'custom-element-definition');
    expect(Object.fromEntries(definitions.map((e) => [e.name, e.declaration.name]))).toEqual(Object.fromEntries(elements.map((d) => [d.tagName, d.name])));
    for (const d of elements) expect(d.customElement).toBe(true);
  });

  for (const [tag, schema] of Object.entries(SCHEMAS)) {
    it(`<${tag}>: every schema parameter is an attribute and a property with its type, default and description`, () => {
      const d = byTag.get(tag)!;
      for (const [name, spec] of Object.entries(schema)) {
        const attribute = d.attributes?.find((a) => a.name === spec.attribute);
        expect(attribute, spec.attribute).toMatchObject({ fieldName: name, type: { text: typeText(spec) }, default: defaultText(spec) });
        expect(attribute?.description).toContain(spec.label);
        const field = d.members?.find((m) => m.name === name);
        expect(field, name).toMatchObject({ kind: 'field', attribute: spec.attribute, type: { text: typeText(spec) } });
      }
      // And nothing else: the other attributes are exactly the widget's common and own ones.
      const others = (d.attributes ?? []).map((a) => a.name).filter((a) => !Object.values(schema).some((s) => s.attribute === a));
      expect(others.sort()).toEqual([...OTHER_ATTRIBUTES[tag]!].sort());
    });
  }

  it('types the events: change on every widget, pbr-pick on <pbr-material>', () => {
    for (const d of elements) expect(d.events?.find((e) => e.name === 'change')?.type.text, d.tagName).toBe('CustomEvent<ChangeDetail>');
    expect(byTag.get('pbr-material')?.events?.find((e) => e.name === 'pbr-pick')).toMatchObject({ type: { text: 'CustomEvent<PickDetail>' } });
    // A new event needs words: a `@fires name - what it means` tag on its class, or an entry in EVENT_DESCRIPTIONS.
    for (const d of elements) for (const e of d.events ?? []) expect(e.description, `<${d.tagName}> fires ${e.name} undescribed`).not.toBe('');
  });

  it("names each widget's read-out type, and the bundle exports it", () => {
    const index = readFileSync(path.join(ROOT, 'src/widgets/index.ts'), 'utf8');
    for (const d of elements) {
      const readout = d.members?.find((m) => m.name === 'readout');
      expect(readout && 'type' in readout ? readout.type?.text : undefined, d.tagName).toBe(READOUTS[d.tagName]);
      // The widget's own getter, not the base's abstract one.
      expect(readout, d.tagName).not.toHaveProperty('inheritedFrom');
      expect(index).toMatch(new RegExp(`type ${READOUTS[d.tagName]}\\b`));
    }
  });

  it('lists only the public interface: no private, protected or static members', () => {
    for (const d of elements) {
      for (const m of d.members ?? []) {
        expect(m.privacy ?? 'public', `${d.tagName}.${m.name}`).toBe('public');
        expect(m.static ?? false, `${d.tagName}.${m.name}`).toBe(false);
      }
    }
    // The furnace has no `compact` (not in its commonAttributes), though its base declares one.
    expect(byTag.get('pbr-furnace')?.members?.some((m) => m.name === 'compact')).toBe(false);
  });

  it('refuses a widget whose schema it was not given', () => {
    expect(() => analyzeWidgets(ROOT, { schemas: { MATERIAL_SCHEMA } })).toThrow(/LOBE_SCHEMA|ENERGY_SCHEMA|FURNACE_SCHEMA|IBL_SCHEMA/);
  });

  it('custom-elements-manifest.config.mjs (`cem analyze`) reads the same modules with the same plugin', async () => {
    const config = (await import(pathToFileURL(path.join(ROOT, 'custom-elements-manifest.config.mjs')).href)).default as {
      globs: string[];
      plugins: ReturnType<typeof pbrWidgetsPlugin>[];
      packagejson: boolean;
    };
    expect(config.globs).toEqual(widgetModules(ROOT));
    expect(config.globs).toEqual(expect.arrayContaining(['src/widgets/base/element.ts', 'src/widgets/material/element.ts']));
    // The CLI must not write into the repository's package.json.
    expect(config.packagejson).toBe(false);
    expect(config.plugins.map((p) => p.name)).toEqual([pbrWidgetsPlugin().name]);
  }, 60_000);

  it("describes a widget by its module header's first paragraph, without source paths", () => {
    const header = '/**\n * <pbr-x>: a thing (./thing.ts) drawn twice (see src/gl/x.ts).\n * Second line.\n *\n * Internals.\n */\nimport x from "y";';
    expect(headerSummary(header)).toBe('<pbr-x>: a thing drawn twice. Second line.');
    expect(byTag.get('pbr-material')?.description).toMatch(/^<pbr-material>: /);
  });
});

describe('reference.html', () => {
  const page = renderReferencePage(widgets);
  const section = (tag: string) => {
    const start = page.indexOf(`<section class="reference-widget" id="${tag}"`);
    return start < 0 ? '' : page.slice(start, page.indexOf('</section>', start));
  };

  for (const [tag, schema] of Object.entries(SCHEMAS)) {
    it(`<${tag}>: lists every attribute and property, the events and the read-out type`, () => {
      const html = section(tag);
      expect(html, tag).not.toBe('');
      for (const spec of Object.values(schema)) {
        expect(html, spec.attribute).toContain(`<td><code>${spec.attribute}</code></td><td><code>${spec.name}</code></td>`);
      }
      for (const attribute of OTHER_ATTRIBUTES[tag]!) expect(html, attribute).toContain(`<td><code>${attribute}</code></td>`);
      for (const e of byTag.get(tag)?.events ?? []) expect(html).toContain(`<td><code>${e.name}</code></td>`);
      expect(html).toContain(`<code>${READOUTS[tag]}</code>`);
    });
  }

  it('escapes what it quotes: tag names and types are text, not markup', () => {
    // No live widget on the page: every <pbr-...> is written as text.
    expect(page).not.toMatch(/<pbr-/);
    expect(page).toContain('<code>&lt;pbr-material&gt;</code>');
    expect(section('pbr-material')).toContain('CustomEvent&lt;PickDetail&gt;');
  });

  it('is the page the site serves at reference.html', async () => {
    const { SITE_PAGES } = await import('../../../src/site/pages');
    const entry = SITE_PAGES.find((p) => p.path === 'reference.html');
    expect(entry?.render()).toBe(page);
  });
});
