/**
 * What a widget can save: a PNG of its picture (at twice the CSS resolution where the picture
 * can be drawn again, with the state link in the PNG's text chunks), its plots as SVG, and its
 * numbers as CSV. Each widget says which it has (PbrElement.exports); the tools row offers them.
 */

/** What one widget can save; each function returns null when there is nothing to save now. */
export interface WidgetExports {
  /** The picture as a canvas (drawn at EXPORT_SCALE where the widget can be drawn again). */
  image?: () => Promise<HTMLCanvasElement | null>;
  /** The plots, as one standalone SVG document. */
  svg?: () => SVGSVGElement | null;
  /** The numbers shown, as CSV text. */
  csv?: () => { name: string; text: string } | null;
}

/** Device pixels per CSS pixel of an exported picture: crisp on a 2x screen or a printed page. */
export const EXPORT_SCALE = 2;

const SVG_NS = 'http://www.w3.org/2000/svg';

/**
 * Computed style properties copied onto every element of an exported SVG: the plots are styled
 * by the widget's shadow-root stylesheet (and the page's custom properties), which a standalone
 * file does not have.
 */
const SVG_STYLE_PROPERTIES = [
  'fill',
  'fill-opacity',
  'stroke',
  'stroke-width',
  'stroke-opacity',
  'stroke-dasharray',
  'stroke-linecap',
  'stroke-linejoin',
  'opacity',
  'font-family',
  'font-size',
  'font-weight',
  'font-style',
  'text-anchor',
  'dominant-baseline',
  'visibility',
  'display',
  // A handle placed by a CSS transform (the lobe's v marker) keeps its place.
  'transform',
  'transform-origin',
  'transform-box',
] as const;

/** A copy of `svg` that looks the same on its own: computed styles inlined. */
function standaloneSvg(svg: SVGSVGElement): SVGSVGElement {
  const copy = svg.cloneNode(true) as SVGSVGElement;
  const from = [svg, ...svg.querySelectorAll('*')];
  const to = [copy, ...copy.querySelectorAll('*')];
  from.forEach((el, i) => {
    const style = getComputedStyle(el);
    const target = to[i] as SVGElement;
    target.removeAttribute('class');
    target.style.cssText = SVG_STYLE_PROPERTIES.map((p) => `${p}:${style.getPropertyValue(p)}`).join(';');
  });
  return copy;
}

/** A widget's plot layers: each plot's SVG and the overlay drawn over it (handles, cursors). */
export function plotSvgs(root: ParentNode): SVGSVGElement[] {
  return [...root.querySelectorAll<SVGSVGElement>('svg.plot, svg.overlay')];
}

/**
 * The visible plots in one SVG document, each where it is on the page relative to the others
 * (two panels side by side stay side by side; an overlay stays over its plot), styles inlined;
 * null when none shows.
 */
export function combinedSvg(svgs: readonly SVGSVGElement[]): SVGSVGElement | null {
  const shown = svgs.map((svg) => ({ svg, box: svg.getBoundingClientRect() })).filter(({ box }) => box.width > 0 && box.height > 0);
  if (!shown.length) return null;
  const left = Math.min(...shown.map(({ box }) => box.left));
  const top = Math.min(...shown.map(({ box }) => box.top));
  const width = Math.max(...shown.map(({ box }) => box.right)) - left;
  const height = Math.max(...shown.map(({ box }) => box.bottom)) - top;
  const out = document.createElementNS(SVG_NS, 'svg');
  out.setAttribute('xmlns', SVG_NS);
  out.setAttribute('width', String(width));
  out.setAttribute('height', String(height));
  out.setAttribute('viewBox', `0 0 ${width} ${height}`);
  for (const { svg, box } of shown) {
    const part = standaloneSvg(svg);
    part.setAttribute('x', String(box.left - left));
    part.setAttribute('y', String(box.top - top));
    part.setAttribute('width', String(box.width));
    part.setAttribute('height', String(box.height));
    out.append(part);
  }
  return out;
}

export function svgText(svg: SVGSVGElement): string {
  return `<?xml version="1.0" encoding="UTF-8"?>\n${new XMLSerializer().serializeToString(svg)}\n`;
}

/** An SVG document drawn into a canvas at `scale` pixels per SVG unit, on white. */
export async function rasterizeSvg(svg: SVGSVGElement, scale = EXPORT_SCALE): Promise<HTMLCanvasElement> {
  const width = Number(svg.getAttribute('width'));
  const height = Number(svg.getAttribute('height'));
  const url = URL.createObjectURL(new Blob([svgText(svg)], { type: 'image/svg+xml' }));
  try {
    const img = new Image();
    img.src = url;
    await img.decode();
    const canvas = document.createElement('canvas');
    canvas.width = Math.round(width * scale);
    canvas.height = Math.round(height * scale);
    const ctx = canvas.getContext('2d')!;
    ctx.fillStyle = '#fff';
    ctx.fillRect(0, 0, canvas.width, canvas.height);
    ctx.drawImage(img, 0, 0, canvas.width, canvas.height);
    return canvas;
  } finally {
    URL.revokeObjectURL(url);
  }
}

/**
 * A copy of a canvas as it is now, at EXPORT_SCALE device pixels per CSS pixel, for a picture
 * that cannot be drawn again at that size (a converging ground truth: its pixels are what was
 * summed). Each pixel is repeated, not interpolated (imageSmoothingEnabled off), so the file
 * shows the computed pixels sharply; a canvas already drawn at that density is copied as it is.
 */
export function copyCanvas(source: HTMLCanvasElement): HTMLCanvasElement {
  const scale = Math.max(1, Math.round((EXPORT_SCALE * (source.clientWidth || source.width)) / source.width));
  const canvas = document.createElement('canvas');
  canvas.width = source.width * scale;
  canvas.height = source.height * scale;
  const ctx = canvas.getContext('2d');
  if (ctx) {
    ctx.imageSmoothingEnabled = false;
    ctx.drawImage(source, 0, 0, canvas.width, canvas.height);
  }
  return canvas;
}

// ---- PNG text chunks (PNG specification, 3rd edition, §11.3.3.2 tEXt) -------------------------

/** CRC-32 of the PNG chunks (ISO 3309 / ITU-T V.42 polynomial, reflected: 0xEDB88320). */
const CRC_TABLE = (() => {
  const table = new Uint32Array(256);
  for (let n = 0; n < 256; n++) {
    let c = n;
    for (let k = 0; k < 8; k++) c = c & 1 ? 0xedb88320 ^ (c >>> 1) : c >>> 1;
    table[n] = c >>> 0;
  }
  return table;
})();

export function crc32(bytes: Uint8Array): number {
  let c = 0xffffffff;
  for (const b of bytes) c = CRC_TABLE[(c ^ b) & 0xff]! ^ (c >>> 8);
  return (c ^ 0xffffffff) >>> 0;
}

/** One tEXt chunk: keyword, NUL, Latin-1 text (a character outside Latin-1 becomes '?'). */
function textChunk(keyword: string, text: string): Uint8Array {
  const data = Uint8Array.from(`${keyword}\0${text}`, (ch) => {
    const code = ch.charCodeAt(0);
    return code < 256 ? code : 63;
  });
  const chunk = new Uint8Array(12 + data.length);
  const view = new DataView(chunk.buffer);
  view.setUint32(0, data.length);
  chunk.set([0x74, 0x45, 0x58, 0x74], 4); // "tEXt"
  chunk.set(data, 8);
  view.setUint32(8 + data.length, crc32(chunk.subarray(4, 8 + data.length)));
  return chunk;
}

/** PNG bytes with tEXt chunks added before IEND (the last 12 bytes of a PNG). */
export function withPngText(png: Uint8Array, texts: Readonly<Record<string, string>>): Uint8Array {
  const chunks = Object.entries(texts).map(([k, v]) => textChunk(k, v));
  const end = png.length - 12;
  const out = new Uint8Array(png.length + chunks.reduce((n, c) => n + c.length, 0));
  out.set(png.subarray(0, end), 0);
  let at = end;
  for (const c of chunks) {
    out.set(c, at);
    at += c.length;
  }
  out.set(png.subarray(end), at);
  return out;
}

/** The canvas as PNG bytes with text chunks. */
export async function pngBytes(canvas: HTMLCanvasElement, texts: Readonly<Record<string, string>>): Promise<Uint8Array> {
  const blob = await new Promise<Blob | null>((resolve) => canvas.toBlob(resolve, 'image/png'));
  if (!blob) throw new Error('the picture could not be encoded as PNG');
  return withPngText(new Uint8Array(await blob.arrayBuffer()), texts);
}
