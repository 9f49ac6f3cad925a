/** SVG element creation, shared by the plot widgets' views (<pbr-lobe>, <pbr-energy>). */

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

/** Pointer position in the user units of an SVG's viewBox. */
export function svgPoint(svg: SVGSVGElement, clientX: number, clientY: number): { x: number; y: number } | null {
  const ctm = svg.getScreenCTM();
  if (!ctm) return null;
  const p = new DOMPoint(clientX, clientY).matrixTransform(ctm.inverse());
  return { x: p.x, y: p.y };
}

/** Width of a glyph as a fraction of its font size, where a text cannot be measured. */
const GLYPH_WIDTH_EM = 0.62;

/**
 * An SVG text's box in viewBox units: measured when it is laid out, else estimated from its
 * font size (a hidden plot measures 0; it is drawn again when shown).
 */
export function svgTextSize(text: SVGTextElement): { width: number; height: number } {
  const box = text.getBBox?.();
  if (box && box.width > 0) return { width: box.width, height: box.height };
  const em = Number.parseFloat(getComputedStyle(text).fontSize) || 12;
  return { width: GLYPH_WIDTH_EM * em * (text.textContent ?? '').length, height: 1.2 * em };
}
