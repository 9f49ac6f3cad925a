/**
 * Every widget's tools row (Share…, Full screen) and its share dialog: the link to the page as it
 * is (with a QR code for a classroom screen), the <iframe> snippet of the embed page, and the
 * custom-element snippet whose attributes give the same state. Where links point is the site's
 * business: a page of the PBR Lab site installs a ShareLinks (src/site/share-links.ts); on an
 * author's own page there is none, and the dialog offers the element snippet alone.
 */
import type { LinkEntry } from '../../state/link';
import type { Schema } from '../../state/schema';
import { escapeHtml } from '../../format';
import { EXPORT_SCALE, pngBytes, svgText, type WidgetExports } from './exports';
import { downloadBlob, downloadText } from './download';

/** The links a site page makes for a widget (null: that kind of link is not offered). */
export interface ShareLinks {
  /** This page, with every widget as it is now, scrolled to `el`. */
  pageLink(el: HTMLElement): string | null;
  /** The embed page with `el` alone (`embed.html#w=...&s=...`). */
  embedLink(el: HTMLElement): string | null;
}

let shareLinks: ShareLinks | null = null;

/** The site installs its links once per page; an author's page has none. */
export function setShareLinks(links: ShareLinks | null): void {
  shareLinks = links;
}

/** What the tools need of their widget. */
export interface ToolsHost extends HTMLElement {
  /** The widget's own part of a link (for the element snippet). */
  linkEntry(key: string): LinkEntry;
  /** Its label or tag, for the dialog's title and the iframe's title. */
  readonly shareTitle: string;
  /** What it can save (a PNG, an SVG, a CSV). */
  readonly exports: WidgetExports;
}

/** The frame size the <iframe> snippet suggests: the widget's size on this page, plus a margin. */
const FRAME_MARGIN_PX = 24;
/** Quiet zone around the QR code, in modules (ISO/IEC 18004 asks for 4). */
const QR_QUIET_ZONE = 4;

/** The tools row, appended after the widget's own markup. */
export function createTools(host: ToolsHost, schema: Schema): HTMLElement {
  const row = document.createElement('div');
  row.className = 'tools';
  row.setAttribute('part', 'tools');
  const share = button('Share…', 'share');
  share.setAttribute('aria-haspopup', 'dialog');
  const full = button('Full screen', 'fullscreen');
  full.hidden = !document.fullscreenEnabled;
  row.append(...exportButtons(host, schema), share, full);
  let dialog: HTMLDialogElement | null = null;
  share.addEventListener('click', () => {
    dialog ??= createDialog(row);
    fillDialog(dialog, host, schema);
    dialog.showModal();
  });
  full.addEventListener('click', () => toggleFullscreen(host));
  // On the host, not the document: the event is fired at the element entering or leaving full
  // screen, and a document listener per widget would keep every removed widget alive.
  host.addEventListener('fullscreenchange', () => {
    const on = document.fullscreenElement === host;
    full.textContent = on ? 'Exit full screen' : 'Full screen';
    full.setAttribute('aria-pressed', String(on));
  });
  return row;
}

/** "Save PNG", "Save SVG", "Save CSV": the ones the widget has. */
function exportButtons(host: ToolsHost, schema: Schema): HTMLButtonElement[] {
  const { image, svg, csv } = host.exports;
  const out: HTMLButtonElement[] = [];
  const base = host.localName;
  if (image) {
    const b = button('Save PNG', 'save-png');
    b.title = `The picture at ${EXPORT_SCALE}x, with its link in the file`;
    b.addEventListener('click', () => void savePng(host, schema, image));
    out.push(b);
  }
  if (svg) {
    const b = button('Save SVG', 'save-svg');
    b.addEventListener('click', () => {
      const doc = svg();
      if (doc) downloadText(`${base}.svg`, svgText(doc), 'image/svg+xml');
    });
    out.push(b);
  }
  if (csv) {
    const b = button('Save CSV', 'save-csv');
    b.addEventListener('click', () => {
      const table = csv();
      if (table) downloadText(table.name, table.text);
    });
    out.push(b);
  }
  return out;
}

/**
 * The PNG, with the widget's link in its text chunks (the page link where there is one, else
 * the element snippet), so a saved picture can always be opened again as it was.
 */
async function savePng(host: ToolsHost, schema: Schema, image: NonNullable<WidgetExports['image']>): Promise<void> {
  const canvas = await image();
  if (!canvas) return;
  const link = shareLinks?.pageLink(host) ?? null;
  const texts: Record<string, string> = { Software: 'PBR Lab', Title: host.shareTitle };
  texts[link ? 'Source' : 'Comment'] = link ?? elementSnippet(host.localName, host.linkEntry(''), schema);
  const bytes = await pngBytes(canvas, texts);
  downloadBlob(`${host.localName}.png`, new Blob([bytes as BlobPart], { type: 'image/png' }));
}

function toggleFullscreen(host: HTMLElement): void {
  if (document.fullscreenElement === host) void document.exitFullscreen();
  // A refusal (no user gesture, a frame without allowfullscreen) leaves the page as it was.
  else host.requestFullscreen().catch(() => {});
}

function button(text: string, cls: string): HTMLButtonElement {
  const b = document.createElement('button');
  b.type = 'button';
  b.className = cls;
  b.textContent = text;
  return b;
}

function createDialog(after: HTMLElement): HTMLDialogElement {
  const dialog = document.createElement('dialog');
  dialog.className = 'share-dialog';
  dialog.setAttribute('part', 'share-dialog');
  dialog.setAttribute('aria-labelledby', 'share-title');
  // A click on the backdrop (outside the dialog's box) closes it, as Escape does.
  dialog.addEventListener('click', (e) => {
    if (e.target === dialog) dialog.close();
  });
  after.after(dialog);
  return dialog;
}

/** (Re)build the dialog's content for the widget's state now. */
function fillDialog(dialog: HTMLDialogElement, host: ToolsHost, schema: Schema): void {
  const title = document.createElement('h2');
  title.id = 'share-title';
  title.textContent = `Share ${host.shareTitle}`;
  const parts: HTMLElement[] = [title];
  const page = shareLinks?.pageLink(host) ?? null;
  const embed = shareLinks?.embedLink(host) ?? null;
  if (page) {
    parts.push(copyField('Link to this page, with this widget as it is now', page, 'link'));
    parts.push(qrFigure(page));
  }
  if (embed) parts.push(copyField('Frame it in another page (iframe)', iframeSnippet(embed, host), 'iframe', true));
  parts.push(copyField('Or use the element (with pbr-lab.js on the page)', elementSnippet(host.localName, host.linkEntry(''), schema), 'element', true));
  if (!page) {
    const note = document.createElement('p');
    note.className = 'share-note';
    note.textContent = 'This page is not part of the PBR Lab site, so there is no link to it; the element snippet gives the same state.';
    parts.push(note);
  }
  const close = button('Close', 'close');
  close.addEventListener('click', () => dialog.close());
  parts.push(close);
  dialog.replaceChildren(...parts);
}

/** A labelled read-only field with a Copy button and a status that says when it was copied. */
function copyField(label: string, text: string, name: string, multiline = false): HTMLElement {
  const wrap = document.createElement('div');
  wrap.className = `share-field share-${name}`;
  const id = `share-${name}`;
  const lab = document.createElement('label');
  lab.htmlFor = id;
  lab.textContent = label;
  const field = multiline ? document.createElement('textarea') : document.createElement('input');
  field.id = id;
  field.readOnly = true;
  field.value = text;
  if (field instanceof HTMLTextAreaElement) field.rows = Math.min(6, text.split('\n').length + 1);
  field.addEventListener('focus', () => field.select());
  const copy = button('Copy', 'copy');
  const status = document.createElement('span');
  status.className = 'copy-status';
  status.setAttribute('role', 'status');
  copy.addEventListener('click', () => void copyText(field, status));
  wrap.append(lab, field, copy, status);
  return wrap;
}

/** Copy through the Clipboard API, or select the text and say how when it is refused. */
async function copyText(field: HTMLInputElement | HTMLTextAreaElement, status: HTMLElement): Promise<void> {
  try {
    await navigator.clipboard.writeText(field.value);
    status.textContent = 'Copied.';
  } catch {
    field.focus();
    field.select();
    status.textContent = 'Selected: press Ctrl+C (⌘C) to copy.';
  }
}

/**
 * The link as a QR code: SVG, one path of dark modules, crisp at any size. The encoder (uqr) is
 * imported when a Share dialog first opens, not with every page.
 */
function qrFigure(text: string): HTMLElement {
  const ns = 'http://www.w3.org/2000/svg';
  const svg = document.createElementNS(ns, 'svg');
  svg.setAttribute('shape-rendering', 'crispEdges');
  svg.setAttribute('role', 'img');
  svg.setAttribute('aria-label', 'QR code of the link');
  const figure = document.createElement('figure');
  figure.className = 'share-qr';
  const caption = document.createElement('figcaption');
  figure.append(svg, caption);
  void import('uqr').then(({ encode }) => {
    const qr = encode(text, { ecc: 'L', boostEcc: true, border: QR_QUIET_ZONE });
    svg.setAttribute('viewBox', `0 0 ${qr.size} ${qr.size}`);
    const bg = document.createElementNS(ns, 'rect');
    bg.setAttribute('width', String(qr.size));
    bg.setAttribute('height', String(qr.size));
    bg.setAttribute('fill', '#fff');
    const path = document.createElementNS(ns, 'path');
    path.setAttribute('d', qrPath(qr.data));
    path.setAttribute('fill', '#000');
    svg.append(bg, path);
    caption.textContent = `Scan to open (${text.length} characters, QR version ${qr.version}).`;
  });
  return figure;
}

/** One SVG path of unit squares, one per dark module. */
export function qrPath(modules: readonly (readonly boolean[])[]): string {
  let d = '';
  modules.forEach((row, y) => {
    row.forEach((dark, x) => {
      if (dark) d += `M${x} ${y}h1v1h-1z`;
    });
  });
  return d;
}

function iframeSnippet(src: string, host: ToolsHost): string {
  const box = host.getBoundingClientRect();
  const w = Math.round(box.width + FRAME_MARGIN_PX);
  const h = Math.round(box.height + FRAME_MARGIN_PX);
  return `<iframe src="${escapeHtml(src)}" width="${w}" height="${h}" style="border:0;max-width:100%" allowfullscreen title="${escapeHtml(`PBR Lab: ${host.shareTitle}`)}"></iframe>`;
}

/** Attribute text of one parameter value, as the schema reads it back. */
function attributeValue(value: unknown): string {
  return Array.isArray(value) ? value.join(' ') : String(value);
}

/**
 * The custom element whose attributes give `entry`'s state: a parameter as its attribute (a flag
 * as "true"/"false", which the schema reads), then the widget's other attributes as they are.
 */
export function elementSnippet(tag: string, entry: LinkEntry, schema: Schema): string {
  const attrs: string[] = [];
  for (const [name, value] of Object.entries(entry.p)) {
    const spec = schema[name];
    if (spec) attrs.push(`${spec.attribute}="${escapeHtml(attributeValue(value))}"`);
  }
  for (const [attr, text] of Object.entries(entry.a ?? {})) {
    if (text === null) continue;
    attrs.push(text === '' ? attr : `${attr}="${escapeHtml(text)}"`);
  }
  return `<${tag}${attrs.map((a) => ` ${a}`).join('')}></${tag}>`;
}
