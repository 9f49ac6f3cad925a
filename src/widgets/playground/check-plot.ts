/**
 * Where a failed check fails, drawn beside its words: a small SVG plot of the check's curve
 * (src/gl/playground/checks.ts CheckPlot) — the reader's value (solid) against the reference's
 * (dashed) along the swept argument, or a measured curve (albedo over n.v, the NDF's integral
 * over roughness) against its limit (dashed red) — with a ring at the worst input. Loaded with
 * the checks, on demand. Scales and paths from src/plots/cartesian.ts (d3).
 */
import type { CheckPlot } from '../../gl/playground/checks';
import { linePath, type PlotFrame, type XY, xyScales } from '../../plots/cartesian';

const SVG_NS = 'http://www.w3.org/2000/svg';
const FRAME: PlotFrame = { width: 320, height: 150, margin: { top: 10, right: 12, bottom: 32, left: 52 } };

function el<K extends keyof SVGElementTagNameMap>(name: K, attrs: Record<string, string | number>, text?: string): SVGElementTagNameMap[K] {
  const e = document.createElementNS(SVG_NS, name);
  for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, String(v));
  if (text !== undefined) e.textContent = text;
  return e;
}

/** The finite points of a curve (a NaN or infinite value leaves a gap's worth out). */
function points(x: readonly number[], y: readonly number[]): XY[] {
  return x.map((xi, i) => ({ x: xi, y: y[i]! })).filter((p) => Number.isFinite(p.y));
}

/** The y range the plot shows: every finite value, the limit, and 0. */
function yDomain(plot: CheckPlot): [number, number] {
  const ys = [...plot.y, ...(plot.reference ?? []), ...(plot.limit !== undefined ? [plot.limit] : []), 0].filter(Number.isFinite);
  const lo = Math.min(...ys);
  const hi = Math.max(...ys);
  const pad = (hi - lo || 1) * 0.06;
  return [lo < 0 ? lo - pad : 0, hi + pad];
}

/** Index of the x nearest `x0`. */
function nearest(xs: readonly number[], x0: number): number {
  let best = 0;
  xs.forEach((x, i) => {
    if (Math.abs(x - x0) < Math.abs(xs[best]! - x0)) best = i;
  });
  return best;
}

/** What the plot shows, in words (the figure's accessible name and caption). */
export function describePlot(plot: CheckPlot): string {
  const against = plot.reference ? 'yours (solid) against the reference (dashed)' : `the measured curve (solid) against its limit ${plot.limit} (dashed)`;
  const mark = plot.markX !== undefined ? `; the ring marks the worst input, ${plot.xLabel} = ${Number(plot.markX.toPrecision(3))}` : '';
  return `${plot.yLabel} over ${plot.xLabel}: ${against}${mark}.`;
}

/** The plot of a check's curve, in a <figure> with its caption. */
export function checkPlotFigure(plot: CheckPlot): HTMLElement {
  const xs = plot.x.filter(Number.isFinite);
  const s = xyScales(FRAME, [Math.min(...xs), Math.max(...xs)], yDomain(plot), 4);
  const { width, height, margin } = FRAME;
  const svg = el('svg', { viewBox: `0 0 ${width} ${height}`, class: 'check-plot', 'aria-hidden': 'true' });
  const bottom = height - margin.bottom;
  svg.append(el('path', { d: `M${margin.left},${margin.top}V${bottom}H${width - margin.right}`, class: 'axis' }));
  for (const t of s.xTicks) svg.append(el('text', { x: t.pos, y: bottom + 13, 'text-anchor': 'middle' }, t.label));
  for (const t of s.yTicks) svg.append(el('text', { x: margin.left - 5, y: t.pos + 4, 'text-anchor': 'end' }, t.label));
  svg.append(el('text', { x: (margin.left + width - margin.right) / 2, y: height - 3, 'text-anchor': 'middle', class: 'axis-label' }, plot.xLabel));
  if (plot.limit !== undefined) svg.append(el('path', { d: `M${margin.left},${s.y(plot.limit)}H${width - margin.right}`, class: 'limit' }));
  if (plot.reference) svg.append(el('path', { d: linePath(points(plot.x, plot.reference), s), class: 'reference' }));
  svg.append(el('path', { d: linePath(points(plot.x, plot.y), s), class: 'yours' }));
  if (plot.markX !== undefined) {
    const i = nearest(plot.x, plot.markX);
    const y = plot.y[i]!;
    if (Number.isFinite(y)) svg.append(el('circle', { cx: s.x(plot.x[i]!), cy: s.y(y), r: 5, class: 'worst' }));
  }
  const figure = document.createElement('figure');
  figure.className = 'check-figure';
  const caption = document.createElement('figcaption');
  caption.textContent = describePlot(plot);
  figure.append(svg, caption);
  return figure;
}
