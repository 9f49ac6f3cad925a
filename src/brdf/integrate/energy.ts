import type { GeometryModel } from '../models';
import { ENERGY_LUT_SIZE, ENERGY_U_WARP, MIN_ROUGHNESS } from '../constants';
import { alphaFromRoughness } from '../roughness';
import { nodeAxis } from './lutCoords';
import { splitSumQuadrature } from './splitSum';
import { ENERGY_TABLES } from '../data/energyTables';
import { bytesOfBase64, bytesToWords, rowSums, wordValues } from '../data/unorm16';

/**
 * The directional-albedo table E(n.v, roughness) (F = 1, single scattering) used by the
 * Kulla-Conty energy compensation, and the exact average of its interpolant.
 *
 * Axis for n.v: u = mu (1 + w) / (mu + w), w = ENERGY_U_WARP alpha, alpha = alphaFromRoughness
 * (maps [0, 1] onto [0, 1]). At low roughness E changes on the scale mu ~ alpha (G1 falls off
 * only at extreme grazing), far finer than any uniform grid; in u that transition spans a good
 * part of the axis, and for mu >> alpha, 1 - E ~ alpha / mu ~ 1 - u, so E is close to linear in u.
 * Axis for roughness: y = (r - r_min) / (1 - r_min), r_min = MIN_ROUGHNESS. Nodes at
 * u_i = i / (N - 1), y_j = j / (N - 1), and E bilinear in (u, y) between them (the GLSL twin,
 * shaders/brdf/integrate/energy.glsl, interpolates the same nodes by hand with texelFetch).
 *
 * E and E_avg are defined by this table, not by per-call integrals, so the GLSL twin (which reads
 * the same table) computes the same numbers; and E_avg is the exact integral of the interpolated
 * E (closed form per segment), so the compensated lobe integrates to exactly 1 - E_table(v).
 */
export interface EnergyTable {
  readonly size: number;
  readonly geometry: GeometryModel;
  /** E[j * size + i]: column i at u_i = i / (size - 1), row j at energyRowRoughness(j) */
  readonly E: Float64Array;
}

const tables = new Map<string, EnergyTable>();

/**
 * The energy table for a geometry model, cached. The default size is read from
 * src/brdf/data/energyTables.ts (unorm16 words, 7.6e-6 at most from the quadrature:
 * tests/unit/brdf/energyData.test.ts holds it to buildEnergyTable; `npm run gen:tables`
 * rewrites it), since building it takes seconds.
 */
export function energyTable(geometry: GeometryModel, size = ENERGY_LUT_SIZE): EnergyTable {
  const key = `${geometry}/${size}`;
  let table = tables.get(key);
  if (!table) {
    table = precomputedTable(geometry, size) ?? buildEnergyTable(geometry, size);
    tables.set(key, table);
  }
  return table;
}

/** The shipped tables' words decoded once, all geometry models (ENERGY_TABLES.models order). */
let shippedValues: Float64Array | null = null;

function precomputedTable(geometry: GeometryModel, size: number): EnergyTable | null {
  const data = ENERGY_TABLES;
  const index = data.models.indexOf(geometry);
  // A table generated for other axes is stale: build instead of reading wrong numbers.
  if (data.size !== size || data.uWarp !== ENERGY_U_WARP || data.minRoughness !== MIN_ROUGHNESS || index < 0) return null;
  shippedValues ??= wordValues(rowSums(bytesToWords(bytesOfBase64(data.unorm16)), size));
  const n = size * size;
  return { size, geometry, E: shippedValues.slice(index * n, (index + 1) * n) };
}

/** The warped n.v coordinate of the table, u = mu (1 + w) / (mu + w), w = ENERGY_U_WARP alpha. */
export function energyU(NdotV: number, alpha: number): number {
  const mu = Math.min(1, Math.max(0, NdotV));
  const w = alpha * ENERGY_U_WARP;
  return (mu * (1 + w)) / (mu + w);
}
/** Inverse of energyU: mu = w u / (1 + w - u). */
export function energyMu(u: number, alpha: number): number {
  const w = alpha * ENERGY_U_WARP;
  return (w * u) / (1 + w - u);
}
/** Roughness of table row j: MIN_ROUGHNESS to 1 in equal steps (both ends are nodes). */
export function energyRowRoughness(j: number, size: number): number {
  return MIN_ROUGHNESS + ((1 - MIN_ROUGHNESS) * j) / (size - 1);
}
/** The row coordinate in [0, 1] of a roughness (inverse of energyRowRoughness, clamped). */
export function energyY(roughness: number): number {
  return (Math.min(1, Math.max(MIN_ROUGHNESS, roughness)) - MIN_ROUGHNESS) / (1 - MIN_ROUGHNESS);
}

/** Compute the table by quadrature (seconds): E at every node. */
export function buildEnergyTable(geometry: GeometryModel, size = ENERGY_LUT_SIZE): EnergyTable {
  const E = new Float64Array(size * size);
  for (let j = 0; j < size; j++) {
    const r = energyRowRoughness(j, size);
    const alpha = alphaFromRoughness(r);
    for (let i = 0; i < size; i++) {
      const s = splitSumQuadrature(energyMu(i / (size - 1), alpha), r, { geometry });
      E[j * size + i] = s.scale + s.bias;
    }
  }
  return { size, geometry, E };
}

/** Row j0 and j1 blended at the roughness: the column values of E along u at that roughness. */
function blendedRow(table: EnergyTable, roughness: number): Float64Array {
  const n = table.size;
  const [j0, j1, fy] = nodeAxis(energyY(roughness), n);
  const row = new Float64Array(n);
  for (let i = 0; i < n; i++) row[i] = table.E[j0 * n + i]! * (1 - fy) + table.E[j1 * n + i]! * fy;
  return row;
}

/** E at (n.v, roughness): bilinear in (u, roughness) between nodes. */
export function lookupEnergy(table: EnergyTable, NdotV: number, roughness: number): number {
  const n = table.size;
  const alpha = alphaFromRoughness(roughness);
  const [i0, i1, fx] = nodeAxis(energyU(NdotV, alpha), n);
  const [j0, j1, fy] = nodeAxis(energyY(roughness), n);
  const e = table.E;
  const top = e[j0 * n + i0]! * (1 - fx) + e[j0 * n + i1]! * fx;
  const bottom = e[j1 * n + i0]! * (1 - fx) + e[j1 * n + i1]! * fx;
  return top * (1 - fy) + bottom * fy;
}

/**
 * 1 - E_avg at a roughness, E_avg = 2 integral_0^1 E_table(mu) mu dmu, computed from (1 - E)
 * directly (no cancellation when E_avg -> 1). On segment i, 1 - E is linear in u:
 * c + s u with u = (1 + w)(1 - w / (mu + w)), so (1 - E) mu = P mu + Q mu / (mu + w) with
 * P = c + s (1 + w), Q = -s w (1 + w); and integral mu / (mu + w) = mu - w ln(mu + w).
 */
export function lookupEnergyLost(table: EnergyTable, roughness: number): number {
  const n = table.size;
  const alpha = alphaFromRoughness(roughness);
  const w = alpha * ENERGY_U_WARP;
  const row = blendedRow(table, roughness);
  let sum = 0;
  for (let i = 0; i + 1 < n; i++) {
    const u0 = i / (n - 1);
    const u1 = (i + 1) / (n - 1);
    const l0 = 1 - row[i]!;
    const l1 = 1 - row[i + 1]!;
    const s = (l1 - l0) / (u1 - u0);
    const c = l0 - s * u0;
    const P = c + s * (1 + w);
    const Q = -s * w * (1 + w);
    const m0 = energyMu(u0, alpha);
    const m1 = energyMu(u1, alpha);
    sum += (P * (m1 * m1 - m0 * m0)) / 2 + Q * (m1 - m0 - w * Math.log((m1 + w) / (m0 + w)));
  }
  return 2 * sum;
}
