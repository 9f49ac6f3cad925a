/**
 * The run-time-against-error plot of the direct-lighting benchmark as a standalone SVG string
 * (tests/bench/results/direct.svg): one panel per light count, frame time as a ratio to the
 * default variant across, RMSE (log) up, one point per variant and per peer, the Pareto front
 * drawn as a staircase; its points and the peers are numbered, with a key under the panel
 * (48 long names do not fit beside their points). Pure: no DOM.
 */
import { scaleLinear, scaleLog } from 'd3-scale';
import { paretoFront } from './direct-metrics';

export interface PlotPoint {
  label: string;
  /** frame time / the default variant's, same run and light count */
  ratio: number;
  rmse: number;
  peer: boolean;
}

export interface PlotPanel {
  title: string;
  points: PlotPoint[];
}

const PANEL_WIDTH = 460;
const PANEL_HEIGHT = 360;
const MARGIN = { top: 34, right: 16, bottom: 44, left: 64 };
const OURS = '#1f5fbf';
const PEER = '#c2571a';
const FRONT = '#1d1f23';
const KEY_LINE = 13;

const toFrontPoint = (p: PlotPoint) => ({ time: p.ratio, error: p.rmse });
const escapeXml = (s: string) => s.replace(/&/g, '&amp;').replace(/</g, '&lt;').replace(/>/g, '&gt;').replace(/"/g, '&quot;');
const num = (x: number) => Number(x.toFixed(1));

/** Axis domains with a little room around the data (log domain for the error, which spans decades). */
function domains(points: readonly PlotPoint[]): { x: [number, number]; y: [number, number] } {
  const xs = points.map((p) => p.ratio);
  const ys = points.map((p) => p.rmse).filter((y) => y > 0);
  const [x0, x1] = [Math.min(...xs), Math.max(...xs)];
  const pad = Math.max(0.02, (x1 - x0) * 0.08);
  return { x: [x0 - pad, x1 + pad], y: [Math.min(...ys) / 1.6, Math.max(...ys) * 1.6] };
}

function panelSvg(panel: PlotPanel, offsetX: number): string {
  const innerW = PANEL_WIDTH - MARGIN.left - MARGIN.right;
  const innerH = PANEL_HEIGHT - MARGIN.top - MARGIN.bottom;
  const d = domains(panel.points);
  const x = scaleLinear().domain(d.x).range([0, innerW]).nice();
  const y = scaleLog().domain(d.y).range([innerH, 0]);
  const out: string[] = [`<g transform="translate(${offsetX + MARGIN.left},${MARGIN.top})">`];
  out.push(`<text x="${innerW / 2}" y="-14" text-anchor="middle" font-weight="600">${escapeXml(panel.title)}</text>`);
  out.push(`<rect width="${innerW}" height="${innerH}" fill="none" stroke="#c9ccd2"/>`);
  for (const t of x.ticks(6)) {
    out.push(`<line x1="${num(x(t))}" x2="${num(x(t))}" y1="${innerH}" y2="${innerH + 4}" stroke="#555"/>`);
    out.push(`<text x="${num(x(t))}" y="${innerH + 16}" text-anchor="middle">${t.toFixed(2)}</text>`);
  }
  for (const t of y.ticks(4)) {
    const label = y.tickFormat(4, '.0e')(t);
    if (!label) continue;
    out.push(`<line x1="-4" x2="0" y1="${num(y(t))}" y2="${num(y(t))}" stroke="#555"/>`);
    out.push(`<text x="-7" y="${num(y(t)) + 4}" text-anchor="end">${label}</text>`);
  }
  out.push(`<text x="${innerW / 2}" y="${innerH + 34}" text-anchor="middle">frame time / default variant's</text>`);
  out.push(`<text transform="translate(-50,${innerH / 2}) rotate(-90)" text-anchor="middle">RMSE of radiance (W m⁻² sr⁻¹)</text>`);
  const front = paretoFront(panel.points.map(toFrontPoint));
  // The staircase: from each front point across to the next one's time, then down to its error.
  const stairs = front.map((i, k) => {
    const p = panel.points[i]!;
    const px = num(x(p.ratio));
    if (k === 0) return `M${px},${num(y(p.rmse))}`;
    return `L${px},${num(y(panel.points[front[k - 1]!]!.rmse))}L${px},${num(y(p.rmse))}`;
  });
  out.push(`<path d="${stairs.join('')}" fill="none" stroke="${FRONT}" stroke-dasharray="4 3"/>`);
  const numbered = panel.points.map((p, i) => ({ p, i })).filter(({ p, i }) => p.peer || front.includes(i));
  numbered.sort((a, b) => a.p.ratio - b.p.ratio);
  const numberOf = new Map(numbered.map(({ i }, k) => [i, k + 1]));
  panel.points.forEach((p, i) => {
    const [cx, cy] = [num(x(p.ratio)), num(y(p.rmse))];
    const color = p.peer ? PEER : OURS;
    const onFront = front.includes(i);
    const title = `<title>${escapeXml(`${p.label}: ${p.ratio.toFixed(3)}x, RMSE ${p.rmse.toExponential(2)}`)}</title>`;
    out.push(
      p.peer
        ? `<rect x="${cx - 4}" y="${cy - 4}" width="8" height="8" fill="${color}">${title}</rect>`
        : `<circle cx="${cx}" cy="${cy}" r="${onFront ? 4 : 3}" fill="${onFront ? color : 'none'}" stroke="${color}">${title}</circle>`,
    );
    const n = numberOf.get(i);
    if (n !== undefined) out.push(`<text x="${cx + 5}" y="${cy - 5}" font-size="10" font-weight="600" fill="${color}">${n}</text>`);
  });
  numbered.forEach(({ p }, k) => {
    const text = `${k + 1}  ${p.label}: ${p.ratio.toFixed(2)}x, RMSE ${p.rmse.toExponential(2)}`;
    out.push(`<text x="-40" y="${innerH + 56 + k * KEY_LINE}" font-size="10" fill="${p.peer ? PEER : OURS}">${escapeXml(text)}</text>`);
  });
  out.push('</g>');
  return out.join('\n');
}

/** The whole figure: panels side by side, a legend under them. */
export function timeErrorSvg(panels: readonly PlotPanel[], caption: string): string {
  const width = PANEL_WIDTH * panels.length;
  const keyLines = Math.max(...panels.map((p) => p.points.filter((q, i) => q.peer || paretoFront(p.points.map(toFrontPoint)).includes(i)).length));
  const legendY = PANEL_HEIGHT + 18 + keyLines * KEY_LINE;
  const height = legendY + 22;
  return [
    `<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 ${width} ${height}" width="${width}" height="${height}" font-family="system-ui, sans-serif" font-size="11" role="img" aria-labelledby="direct-plot-title">`,
    `<title id="direct-plot-title">${escapeXml(caption)}</title>`,
    `<rect width="${width}" height="${height}" fill="#fbfaf7"/>`,
    ...panels.map((p, k) => panelSvg(p, k * PANEL_WIDTH)),
    `<g transform="translate(${MARGIN.left},${legendY})">`,
    `<circle cx="0" cy="0" r="4" fill="${OURS}"/><text x="8" y="4">our variant on the Pareto front (numbered)</text>`,
    `<circle cx="260" cy="0" r="3" fill="none" stroke="${OURS}"/><text x="268" y="4">other variant</text>`,
    `<rect x="366" y="-4" width="8" height="8" fill="${PEER}"/><text x="380" y="4">three.js</text>`,
    `<line x1="450" x2="480" y1="0" y2="0" stroke="${FRONT}" stroke-dasharray="4 3"/><text x="486" y="4">Pareto front (faster and more accurate are down and left)</text>`,
    '</g>',
    '</svg>',
    '',
  ].join('\n');
}
