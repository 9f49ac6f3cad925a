/**
 * The widget reference (reference.html, a generated page: ./pages.ts): per widget, every
 * attribute and property, the read-out type, the events and the other properties and methods.
 * It is rendered from the same analysis that writes custom-elements.json
 * (./reference-manifest.ts, with the schemas of src/state that validate the attributes), when
 * the page is served or built, so it says what the code does.
 *
 * The site's Vite config imports this module (through ./pages.ts), so it imports neither the
 * analysis nor the schemas: their modules use extensionless imports, which Vite's coming native
 * config loader refuses (it warns about each today). `renderReferencePageFromSource` runs the
 * analysis in a child Node through Vite's module runner, as custom-elements-manifest.config.mjs does.
 */
import { execFileSync } from 'node:child_process';
import path from 'node:path';
import type { Attribute, Event } from 'custom-elements-manifest/schema';
import { pageHead } from './template.ts';
import { escapeHtml } from '../format.ts';
import type { ParamSpec } from '../state/schema.ts';
import type { MemberDoc, WidgetDoc } from './reference-manifest.ts';
import { defaultText, describeParam, rangeText, typeText } from './reference-schema.ts';

/** The repository root: the element sources are read from there. */
const ROOT = path.resolve(import.meta.dirname, '../..');

/** The child's program: analyze the widgets, print them (declarations and schemas) as JSON. */
const ANALYZE = `
import { runnerImport } from 'vite';
const root = process.cwd();
const { module } = await runnerImport(root + '/src/site/reference-manifest.ts', { configFile: false, logLevel: 'error', root });
process.stdout.write(JSON.stringify(module.analyzeWidgets(root).widgets));
`;

/** The widgets as the source says now (a child process: see the header). */
export function analyzeWidgetsFromSource(root = ROOT): WidgetDoc[] {
  const out = execFileSync(process.execPath, ['--input-type=module', '-e', ANALYZE], { cwd: root, encoding: 'utf8', maxBuffer: 64 * 1024 * 1024 });
  return JSON.parse(out) as WidgetDoc[];
}

/** reference.html for the source as it is now. */
export function renderReferencePageFromSource(root = ROOT): string {
  return renderReferencePage(analyzeWidgetsFromSource(root));
}

const code = (text: string) => `<code>${escapeHtml(text)}</code>`;
const cell = (html: string) => `<td>${html}</td>`;

function table(caption: string, head: readonly string[], rows: readonly string[][]): string {
  const th = head.map((h) => `<th scope="col">${escapeHtml(h)}</th>`).join('');
  const body = rows.map((r) => `<tr>${r.map(cell).join('')}</tr>`).join('\n');
  return `<div class="table-scroll"><table>\n<caption>${escapeHtml(caption)}</caption>\n<thead><tr>${th}</tr></thead>\n<tbody>\n${body}\n</tbody>\n</table></div>`;
}

/** One row per schema parameter: what validates it, in the manifest's words. */
function paramRow(spec: ParamSpec): string[] {
  return [code(spec.attribute), code(spec.name), code(typeText(spec)), escapeHtml(rangeText(spec)), code(defaultText(spec)), escapeHtml(describeParam(spec))];
}

/** A common or own attribute (not in the schema), from the manifest. */
function attributeRow(a: Attribute): string[] {
  return [
    code(a.name),
    a.fieldName ? code(a.fieldName) : '',
    a.type ? code(a.type.text) : '',
    '',
    a.default ? code(a.default) : '',
    escapeHtml(a.description ?? ''),
  ];
}

function eventRow(e: Event): string[] {
  return [code(e.name), code(e.type.text), escapeHtml(e.description ?? '')];
}

function memberType(m: MemberDoc): string {
  return m.kind === 'field' && m.type ? code(m.type.text) : m.kind === 'method' ? 'method' : '';
}

function renderWidget({ declaration: d, schema }: WidgetDoc): string {
  const tag = d.tagName ?? d.name;
  const fromSchema = Object.values(schema);
  const schemaAttributes = new Set(fromSchema.map((s) => s.attribute));
  const others = (d.attributes ?? []).filter((a) => !schemaAttributes.has(a.name));
  const attributeNames = new Set((d.attributes ?? []).map((a) => a.fieldName));
  const members = (d.members ?? []).filter((m) => !attributeNames.has(m.name) && m.name !== 'readout');
  const readout = d.members?.find((m) => m.name === 'readout');
  const readoutType = readout?.kind === 'field' && readout.type ? readout.type.text : 'unknown';
  const parts = [
    `<section class="reference-widget" id="${escapeHtml(tag)}" aria-labelledby="${escapeHtml(tag)}-title">`,
    `<h2 id="${escapeHtml(tag)}-title">${code(`<${tag}>`)} <span class="reference-class">${escapeHtml(d.name)}</span></h2>`,
    d.description ? `<p>${escapeHtml(d.description)}</p>` : '',
    `<h3>Attributes and properties</h3>`,
    `<p>Each parameter is an attribute and a property; a value is validated (clamped or refused, with a message on the widget and a console warning) and an accepted change fires <code>change</code>.</p>`,
    table(
      `Attributes and properties of <${tag}>`,
      ['Attribute', 'Property', 'Type', 'Range or options', 'Default', 'Description'],
      [...fromSchema.map(paramRow), ...others.map(attributeRow)],
    ),
    `<h3>Read-out</h3>`,
    `<p>${code('readout')}: ${code(readoutType)} (a type exported by ${code('pbr-lab')}). ${escapeHtml(readout?.description ?? '')}</p>`,
    `<h3>Events</h3>`,
    table(`Events of <${tag}>`, ['Event', 'Type', 'Description'], (d.events ?? []).map(eventRow)),
    members.length
      ? `<h3>Other properties and methods</h3>\n${table(
          `Other properties and methods of <${tag}>`,
          ['Name', 'Type', 'Description'],
          members.map((m) => [code(m.name), memberType(m), escapeHtml(m.description ?? '')]),
        )}`
      : '',
    `</section>`,
  ];
  return parts.filter(Boolean).join('\n');
}

/** The page for `widgets` (from analyzeWidgets). */
export function renderReferencePage(widgets: readonly WidgetDoc[]): string {
  const toc = widgets.map((w) => `<li><a href="#${escapeHtml(w.declaration.tagName ?? '')}">${code(`<${w.declaration.tagName}>`)}</a></li>`).join('\n');
  return `${pageHead({
    title: 'Widget reference · PBR Lab',
    description: 'Every attribute, property, event and read-out of the PBR Lab widgets, generated from their schemas.',
    script: '/src/site/reference-page.ts',
    bodyClass: 'reference-page',
  })}
<a class="skip-link" href="#main">Skip to the reference</a>
<header class="site-header">
<a class="site-name" href="index.html">PBR Lab</a>
<span class="site-where">Widget reference</span>
</header>
<main id="main">
<article class="reference">
<h1>Widget reference</h1>
<p class="lesson-summary">Every attribute, property, event and read-out of the embeddable widgets, generated from the schemas that validate them and from the same analysis that writes the package's <code>custom-elements.json</code>.</p>
<p>Install the package (<code>npm run pack:widgets</code> makes <code>dist/pbr-lab-&lt;version&gt;.tgz</code>), import it once, and use the tags: <code>import 'pbr-lab';</code></p>
<nav aria-label="Widgets"><ul class="reference-toc">
${toc}
</ul></nav>
${widgets.map(renderWidget).join('\n')}
</article>
</main>
<footer class="site-footer"><p>Generated from <code>src/state</code> (the schemas) and <code>src/widgets</code> (the elements) by <code>src/site/reference-manifest.ts</code>, which also writes <code>custom-elements.json</code>.</p></footer>
</body>
</html>
`;
}
