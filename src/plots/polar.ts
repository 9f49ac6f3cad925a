/**
 * Geometry of the 2D polar lobe plot, as data (path strings, tick positions, labels): no DOM, so
 * it can be unit-tested and the widget only copies it into SVG. Scales and ticks are d3-scale's,
 * curves d3-shape's lineRadial.
 *
 * Coordinates are relative to the plot centre (the point on the surface where n starts), y down
 * as in SVG; a direction at signed angle t from the normal (positive to the right) and radius r
 * sits at (r sin t, -r cos t), the convention of d3's lineRadial.
 */
import { scaleLinear, scaleLog } from 'd3-scale';
import { lineRadial } from 'd3-shape';

export type RadialScaleKind = 'linear' | 'log';

export interface PolarFrame {
  width: number;
  height: number;
  /** centre of the plot inside the SVG viewBox */
  cx: number;
  cy: number;
  /** radius of the outermost tick, px */
  radius: number;
}

export const LOBE_FRAME: PolarFrame = { width: 640, height: 332, cx: 320, cy: 298, radius: 228 };

export interface RadialTick {
  value: number;
  r: number;
  label: string;
}

export interface RadialAxis {
  kind: RadialScaleKind;
  /** [inner, outer] value: 0 and the nice maximum (linear) or two powers of ten (log) */
  domain: [number, number];
  radius: number;
  /** px from the centre; 0 for values at or below the inner end (log: below the floor) */
  toRadius(value: number): number;
  /** the value drawn at radius r (the inverse of toRadius above the floor) */
  fromRadius(r: number): number;
  ticks: RadialTick[];
}

/** Decades shown by the log scale below its (nice) maximum. */
export const LOG_DECADES = 4;

/**
 * The radial axis for values up to `maxValue`: linear from 0 (d3 `nice`, about four ticks) or
 * logarithmic over LOG_DECADES decades ending at the power of ten above the maximum.
 */
export function radialAxis(kind: RadialScaleKind, maxValue: number, radius: number): RadialAxis {
  const max = maxValue > 0 && Number.isFinite(maxValue) ? maxValue : 1;
  if (kind === 'log') {
    const top = 10 ** Math.ceil(Math.log10(max));
    const scale = scaleLog()
      .domain([top * 10 ** -LOG_DECADES, top])
      .range([0, radius])
      .clamp(true);
    const [lo, hi] = scale.domain() as [number, number];
    const format = scale.tickFormat(LOG_DECADES + 1, '~g');
    const ticks = scale
      .ticks()
      .map((value) => ({ value, r: scale(value), label: format(value) }))
      .filter((t) => t.label !== '');
    return {
      kind,
      domain: [lo, hi],
      radius,
      toRadius: (value) => (value > lo ? scale(value) : 0),
      fromRadius: (r) => scale.invert(r),
      ticks,
    };
  }
  const scale = scaleLinear().domain([0, max]).range([0, radius]).nice(4);
  const [lo, hi] = scale.domain() as [number, number];
  const format = scale.tickFormat(4);
  const ticks = scale
    .ticks(4)
    .filter((value) => value > 0)
    .map((value) => ({ value, r: scale(value), label: format(value) }));
  return {
    kind,
    domain: [lo, hi],
    radius,
    toRadius: (value) => Math.max(0, scale(value)),
    fromRadius: (r) => scale.invert(r),
    ticks,
  };
}

/** (r sin t, -r cos t): a direction at signed angle t and radius r, relative to the centre. */
export function polarPoint(t: number, r: number): [number, number] {
  return [r * Math.sin(t), -r * Math.cos(t)];
}

/** A lobe curve through (t, value) points as an SVG path (d3 lineRadial, 3 decimals). */
export function radialPath(points: readonly { t: number; value: number }[], axis: RadialAxis): string {
  const line = lineRadial<{ t: number; value: number }>()
    .angle((d) => d.t)
    .radius((d) => axis.toRadius(d.value));
  return line(points as { t: number; value: number }[]) ?? '';
}

const DEG = Math.PI / 180;

/** A grid arc of the radial axis: the upper half circle at radius r. */
export function gridArcPath(r: number): string {
  const points = Array.from({ length: 181 }, (_, i) => ({ t: (i - 90) * DEG, r }));
  return (
    lineRadial<{ t: number; r: number }>()
      .angle((d) => d.t)
      .radius((d) => d.r)(points) ?? ''
  );
}

export interface AngleTick {
  deg: number;
  /** spoke from the centre to the outer radius */
  x: number;
  y: number;
  /** label position, or null for an unlabelled spoke */
  label: { text: string; x: number; y: number } | null;
}

/** Spokes every 10 degrees from the normal (d3 ticks of [-90, 90]); labels every 30 degrees. */
export function angleTicks(radius: number, labelOffset = 14): AngleTick[] {
  const angle = scaleLinear()
    .domain([-90, 90])
    .range([-Math.PI / 2, Math.PI / 2]);
  return angle.ticks(18).map((deg) => {
    const [x, y] = polarPoint(angle(deg), radius);
    const [lx, ly] = polarPoint(angle(deg), radius + labelOffset);
    return { deg, x, y, label: deg % 30 === 0 ? { text: `${Math.abs(deg)}°`, x: lx, y: ly } : null };
  });
}

/** A ray label placed by `placeRayLabels`: its anchor point (plot coordinates) and SVG text-anchor. */
export interface PlacedLabel {
  x: number;
  y: number;
  anchor: 'start' | 'middle' | 'end';
}

/** Rays closer than this (8 degrees) have labels that would run into each other at the plot's label radius. */
export const CLOSE_RAYS_RAD = (8 * Math.PI) / 180;
/** Width of a label character at the plots' 12 px bold text, an upper estimate (0.62 em), for laying out a row of labels. */
const LABEL_CHAR_PX = 7.5;
/** Space between two labels laid out in one row, px. */
const LABEL_GAP_PX = 8;

/**
 * Labels for rays at angles t, at radius r. A lone ray's label sits where the ray meets the circle,
 * anchored away from the normal. Rays within CLOSE_RAYS_RAD of each other (a chain of neighbours)
 * share one row, in angle order left to right, centred where their mean angle meets the circle and
 * shifted to stay inside [xMin, xMax]: at a view straight down the normal, "v", "mirror" and
 * "peak" all point at 0 degrees and were drawn on top of each other.
 */
export function placeRayLabels(labels: readonly { t: number; text: string }[], r: number, xMin: number, xMax: number): PlacedLabel[] {
  const out: PlacedLabel[] = new Array(labels.length);
  const order = labels.map((_, i) => i).sort((a, b) => labels[a]!.t - labels[b]!.t);
  const groups: number[][] = [];
  for (const i of order) {
    const last = groups.at(-1);
    if (last && labels[i]!.t - labels[last.at(-1)!]!.t < CLOSE_RAYS_RAD) last.push(i);
    else groups.push([i]);
  }
  const width = (i: number) => labels[i]!.text.length * LABEL_CHAR_PX;
  for (const g of groups) {
    if (g.length === 1) {
      const t = labels[g[0]!]!.t;
      const [x, y] = polarPoint(t, r);
      out[g[0]!] = { x, y, anchor: t < -0.05 ? 'end' : t > 0.05 ? 'start' : 'middle' };
      continue;
    }
    const mean = g.reduce((s, i) => s + labels[i]!.t, 0) / g.length;
    const [cx, y] = polarPoint(mean, r);
    const total = g.reduce((s, i) => s + width(i), 0) + LABEL_GAP_PX * (g.length - 1);
    let x = Math.min(Math.max(cx - total / 2, xMin), xMax - total);
    for (const i of g) {
      out[i] = { x, y, anchor: 'start' };
      x += width(i) + LABEL_GAP_PX;
    }
  }
  return out;
}
