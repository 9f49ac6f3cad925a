/**
 * DOM helpers shared by the plot widgets (<pbr-lobe>, <pbr-energy>): SVG element creation, the
 * schema-driven controls (re-exported from ./controls), the message list and the CSV
 * download. The numbers and geometry they show come from src/plots, which has no DOM.
 */
import PLOT_CSS from './plots.css?inline';
export { schemaControl, type Control } from './controls';

export const PLOT_STYLES: string = PLOT_CSS;

const SVG_NS = 'http://www.w3.org/2000/svg';

export type Attrs = Record<string, string | number>;

export function setAttrs(el: Element, attrs: Attrs): void {
  for (const [k, v] of Object.entries(attrs)) el.setAttribute(k, String(v));
}

export function svgEl<K extends keyof SVGElementTagNameMap>(tag: K, attrs: Attrs = {}, parent?: Element): SVGElementTagNameMap[K] {
  const el = document.createElementNS(SVG_NS, tag);
  setAttrs(el, attrs);
  parent?.append(el);
  return el;
}

export function svgText(text: string, attrs: Attrs, parent?: Element): SVGTextElement {
  const el = svgEl('text', attrs, parent);
  el.textContent = text;
  return el;
}

/** x to `digits` significant digits, without exponent clutter for everyday magnitudes. */
export function sig(x: number, digits = 3): string {
  if (!Number.isFinite(x)) return String(x);
  if (x === 0) return '0';
  const a = Math.abs(x);
  if (a >= 1e5 || a < 1e-3) return x.toExponential(digits - 1);
  return Number(x.toPrecision(digits)).toString();
}

export function percent(x: number, decimals = 1): string {
  return `${(100 * x).toFixed(decimals)}%`;
}

/** A signed number with an explicit sign and a real minus. */
export function signed(x: number, decimals = 1): string {
  const s = Math.abs(x).toFixed(decimals);
  return Number(s) === 0 ? s : `${x < 0 ? '−' : '+'}${s}`;
}

export function fieldset(legendText: string, children: HTMLElement[]): HTMLFieldSetElement {
  const fs = document.createElement('fieldset');
  const legend = document.createElement('legend');
  legend.textContent = legendText;
  fs.append(legend, ...children);
  return fs;
}

/** Show `messages` in a list (hidden when empty). */
export function renderMessages(list: HTMLElement, messages: readonly string[]): void {
  list.replaceChildren(
    ...messages.map((m) => {
      const li = document.createElement('li');
      li.textContent = m;
      return li;
    }),
  );
  list.hidden = messages.length === 0;
}

/** Offer `text` as a file download (a Blob URL on a temporary link). */
export function downloadText(filename: string, text: string, type = 'text/csv'): void {
  const url = URL.createObjectURL(new Blob([text], { type }));
  const a = document.createElement('a');
  a.href = url;
  a.download = filename;
  a.style.display = 'none';
  document.body.append(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(url), 10_000);
}

/** Pointer position in the user units of an SVG's viewBox. */
export function svgPoint(svg: SVGSVGElement, clientX: number, clientY: number): { x: number; y: number } | null {
  const ctm = svg.getScreenCTM();
  if (!ctm) return null;
  const p = new DOMPoint(clientX, clientY).matrixTransform(ctm.inverse());
  return { x: p.x, y: p.y };
}
