/**
 * The lobe as a 3D surface, for the 3D view of <pbr-lobe>: for each direction l of a hemisphere
 * grid (`sampleHemisphere`, from the TS reference through `lobeAt`) the vertex r(value) * l, and
 * the value itself for colouring. Pure (no DOM, no three.js): the view uploads these arrays.
 *
 * Frame as in lobe.ts: n = +z, the plane of incidence is the x-z plane, v on the x < 0 side.
 * Grid: `rows` polar angles theta_i = 90 deg * i / (rows - 1) (row 0 is the pole, every vertex
 * of it is n) by `cols` azimuths phi_j = 360 deg * j / cols; the seam j = cols -> 0 is closed by
 * the index buffer. Columns 0 and cols / 2 (cols even) lie in the plane of incidence.
 */
import type { Vec3 } from '../brdf';
import { mirrorDirection, sampleHemisphere, viewDirection, type LobeParams, type LobeValue, type LobePart } from './lobe';
import { radialAxis, type RadialScaleKind } from './polar';

/** Default grid: 2 deg in polar angle, 3.75 deg in azimuth (the grid lobe.ts proposes). */
export const LOBE3D_ROWS = 46;
export const LOBE3D_COLS = 96;

export interface LobeMesh {
  rows: number;
  cols: number;
  /** unit direction of each vertex, row-major (rows x cols) */
  directions: Vec3[];
  /** the lobe at each direction (diffuse, specular, total), from `lobeAt` */
  values: LobeValue[];
  /** which part sets the radius and colour */
  part: LobePart;
  /** xyz per vertex: radius(value) * direction, radius in [0, 1] */
  positions: Float32Array;
  /** the colour coordinate per vertex in [0, 1]: the same normalised radius */
  levels: Float32Array;
  /** triangles (two per grid cell), closing the azimuthal seam */
  indices: Uint32Array;
  /** value that maps to radius 1 (the axis maximum: nice linear max, or the log top) */
  axisMax: number;
  /** the vertex of largest value */
  peak: { index: number; direction: Vec3; value: number };
  /** n, v and the mirror direction of v, unit */
  normal: Vec3;
  view: Vec3;
  mirror: Vec3;
}

/**
 * Sample the lobe over the hemisphere and build the surface. The radius uses the same axis as
 * the 2D plot (`radialAxis` of src/plots/polar.ts, radius 1): linear from 0 to the nice maximum,
 * or log over LOG_DECADES decades, so both views read alike.
 */
export function buildLobeMesh(
  params: LobeParams,
  scale: RadialScaleKind = 'linear',
  part: LobePart = 'total',
  rows = LOBE3D_ROWS,
  cols = LOBE3D_COLS,
): LobeMesh {
  const { l: directions, values } = sampleHemisphere(params, rows, cols);
  let peakIndex = 0;
  for (let i = 1; i < values.length; i++) if (values[i]![part] > values[peakIndex]![part]) peakIndex = i;
  const peakValue = values[peakIndex]![part];
  const axis = radialAxis(scale, peakValue, 1);
  const positions = new Float32Array(directions.length * 3);
  const levels = new Float32Array(directions.length);
  for (let i = 0; i < directions.length; i++) {
    const r = axis.toRadius(values[i]![part]);
    const d = directions[i]!;
    positions[3 * i] = r * d[0];
    positions[3 * i + 1] = r * d[1];
    positions[3 * i + 2] = r * d[2];
    levels[i] = Math.min(1, Math.max(0, r));
  }
  const v = viewDirection(params.thetaV);
  return {
    rows,
    cols,
    directions,
    values,
    part,
    positions,
    levels,
    indices: gridIndices(rows, cols),
    axisMax: axis.domain[1],
    peak: { index: peakIndex, direction: directions[peakIndex]!, value: peakValue },
    normal: [0, 0, 1],
    view: v,
    mirror: mirrorDirection(v),
  };
}

/** Two triangles per cell (i, j), (i + 1, j + 1), counter-clockwise seen from outside. */
export function gridIndices(rows: number, cols: number): Uint32Array {
  const out = new Uint32Array((rows - 1) * cols * 6);
  let k = 0;
  for (let i = 0; i < rows - 1; i++) {
    for (let j = 0; j < cols; j++) {
      const a = i * cols + j;
      const b = i * cols + ((j + 1) % cols);
      const c = (i + 1) * cols + j;
      const d = (i + 1) * cols + ((j + 1) % cols);
      out.set([a, c, d, a, d, b], k);
      k += 6;
    }
  }
  return out;
}

/**
 * Signed angle of a direction from n within the plane of incidence, positive on the mirror side
 * (x > 0), as the 2D plot measures it; NaN when the direction is out of that plane by more than
 * `tolerance` in y.
 */
export function signedIncidenceAngle(d: Vec3, tolerance = 1e-9): number {
  if (Math.abs(d[1]) > tolerance) return Number.NaN;
  return Math.atan2(d[0], d[2]);
}
