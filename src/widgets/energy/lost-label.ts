/**
 * Where <pbr-energy> puts its "lost: 1 − E" label: inside the shaded band (between the
 * highlighted curve and E = 1), clear of every drawn line (all curves, the E = 1 line, the
 * roughness marker), as far from the nearest one as the band allows. Pure geometry in the plot's
 * viewBox units (y grows downwards); no DOM.
 */

export type Point = readonly [number, number];
export type Polyline = readonly Point[];

export interface Rect {
  left: number;
  top: number;
  right: number;
  bottom: number;
}

export interface LostLabelInput {
  /** the label's width and height */
  size: { width: number; height: number };
  /** the highlighted curve (the band's lower edge), left to right */
  band: Polyline;
  /** y of E = 1 (the band's upper edge) */
  top: number;
  /** every drawn line the label must not touch (the band's curve included) */
  obstacles: readonly Polyline[];
  /** the plot's inner rectangle */
  plot: Rect;
}

/** Space kept between the label's box and any line (viewBox units, about 3 px on a desktop). */
export const LOST_LABEL_PAD = 3;
/** Candidate centres are tried on a coarse grid, then on a fine one around the best (viewBox units, [x, y]). */
const COARSE_STEP = [8, 4] as const;
const FINE_STEP = [2, 1] as const;
/** Clearance beyond this does not count (a label this far from every line is clear enough). */
const ENOUGH_CLEARANCE = 24;

/** The label's centre, or null when it fits nowhere in the band. */
export function placeLostLabel(input: LostLabelInput): Point | null {
  const halfW = input.size.width / 2 + LOST_LABEL_PAD;
  const halfH = input.size.height / 2 + LOST_LABEL_PAD;
  const { plot } = input;
  const segments = segmentTable(input.obstacles);
  const all = { left: plot.left + halfW, right: plot.right - halfW, top: Math.max(plot.top, input.top) + halfH, bottom: plot.bottom - halfH };
  const coarse = bestCentre(input, segments, all, COARSE_STEP, halfW, halfH);
  if (!coarse) return null;
  const [cx, cy] = coarse.at;
  const [sx, sy] = COARSE_STEP;
  const near = {
    left: Math.max(all.left, cx - sx),
    right: Math.min(all.right, cx + sx),
    top: Math.max(all.top, cy - sy),
    bottom: Math.min(all.bottom, cy + sy),
  };
  return (bestCentre(input, segments, near, FINE_STEP, halfW, halfH) ?? coarse).at;
}

/** The centre in `area` (on a grid of `step`) whose box is inside the band and farthest from every segment. */
function bestCentre(
  input: LostLabelInput,
  segments: Float64Array,
  area: Rect,
  [sx, sy]: readonly [number, number],
  halfW: number,
  halfH: number,
): { at: Point; clearance: number } | null {
  let best: { at: Point; clearance: number } | null = null;
  for (let x = area.left; x <= area.right; x += sx) {
    const bandBottom = yOnPolyline(input.band, x);
    if (bandBottom === null) continue;
    for (let y = area.top; y <= Math.min(area.bottom, bandBottom - halfH); y += sy) {
      const clearance = clearanceOf({ left: x - halfW, right: x + halfW, top: y - halfH, bottom: y + halfH }, segments);
      if (clearance > 0 && (!best || clearance > best.clearance)) best = { at: [x, y], clearance };
    }
  }
  return best;
}

type Segment = readonly [Point, Point];

/** Every segment of `lines` as [ax, ay, bx, by] runs of a flat array (the search's inner loop reads it). */
function segmentTable(lines: readonly Polyline[]): Float64Array {
  const n = lines.reduce((sum, l) => sum + Math.max(0, l.length - 1), 0);
  const out = new Float64Array(4 * n);
  let k = 0;
  for (const line of lines) {
    for (let i = 1; i < line.length; i++) {
      out.set([line[i - 1]![0], line[i - 1]![1], line[i]![0], line[i]![1]], k);
      k += 4;
    }
  }
  return out;
}

/** y of a polyline (x increasing) at x, or null outside its x range. */
export function yOnPolyline(line: Polyline, x: number): number | null {
  for (let i = 1; i < line.length; i++) {
    const [x0, y0] = line[i - 1]!;
    const [x1, y1] = line[i]!;
    if (x >= x0 && x <= x1) return x1 === x0 ? Math.max(y0, y1) : y0 + ((x - x0) * (y1 - y0)) / (x1 - x0);
  }
  return null;
}

/** Distance from the box to the nearest segment, capped at ENOUGH_CLEARANCE; 0 if one touches it. */
function clearanceOf(box: Rect, segments: Float64Array): number {
  let min = ENOUGH_CLEARANCE;
  for (let k = 0; k < segments.length; k += 4) {
    const ax = segments[k]!;
    const ay = segments[k + 1]!;
    const bx = segments[k + 2]!;
    const by = segments[k + 3]!;
    // Cheap reject: the segment's bounding box is farther than the best so far.
    if (Math.max(ax, bx) < box.left - min || Math.min(ax, bx) > box.right + min) continue;
    if (Math.max(ay, by) < box.top - min || Math.min(ay, by) > box.bottom + min) continue;
    min = Math.min(
      min,
      segmentToRect(
        [
          [ax, ay],
          [bx, by],
        ],
        box,
      ),
    );
    if (min === 0) return 0;
  }
  return min;
}

/** Distance between a segment and a rectangle (0 when they touch). */
export function segmentToRect([[ax, ay], [bx, by]]: Segment, r: Rect): number {
  if (insideRect(ax, ay, r) || insideRect(bx, by, r)) return 0;
  const { left: l, top: t, right: rr, bottom: b } = r;
  if (
    crosses(ax, ay, bx, by, l, t, rr, t) ||
    crosses(ax, ay, bx, by, rr, t, rr, b) ||
    crosses(ax, ay, bx, by, rr, b, l, b) ||
    crosses(ax, ay, bx, by, l, b, l, t)
  )
    return 0;
  return Math.min(
    pointToRect(ax, ay, r),
    pointToRect(bx, by, r),
    pointToSegment(l, t, ax, ay, bx, by),
    pointToSegment(rr, t, ax, ay, bx, by),
    pointToSegment(rr, b, ax, ay, bx, by),
    pointToSegment(l, b, ax, ay, bx, by),
  );
}

function insideRect(x: number, y: number, r: Rect): boolean {
  return x >= r.left && x <= r.right && y >= r.top && y <= r.bottom;
}

function pointToRect(x: number, y: number, r: Rect): number {
  return Math.hypot(Math.max(r.left - x, 0, x - r.right), Math.max(r.top - y, 0, y - r.bottom));
}

function pointToSegment(px: number, py: number, ax: number, ay: number, bx: number, by: number): number {
  const dx = bx - ax;
  const dy = by - ay;
  const len2 = dx * dx + dy * dy;
  const t = len2 === 0 ? 0 : Math.max(0, Math.min(1, ((px - ax) * dx + (py - ay) * dy) / len2));
  return Math.hypot(px - (ax + t * dx), py - (ay + t * dy));
}

/** z of the cross product (a - o) x (b - o). */
function cross(ox: number, oy: number, ax: number, ay: number, bx: number, by: number): number {
  return (ax - ox) * (by - oy) - (ay - oy) * (bx - ox);
}

/** Whether segments ab and cd cross or touch. */
function crosses(ax: number, ay: number, bx: number, by: number, cx: number, cy: number, dx: number, dy: number): boolean {
  const d1 = cross(cx, cy, dx, dy, ax, ay);
  const d2 = cross(cx, cy, dx, dy, bx, by);
  const d3 = cross(ax, ay, bx, by, cx, cy);
  const d4 = cross(ax, ay, bx, by, dx, dy);
  return d1 * d2 <= 0 && d3 * d4 <= 0;
}
