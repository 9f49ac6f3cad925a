/**
 * The energy-gain overlay's lookup (what the composite does per pixel, in TS for the read-back's
 * count) and its constants. The table itself is computed by ./energy-table.ts, loaded on demand.
 *
 * The table holds the directional albedo of the reader's BRDF,
 *
 *   E(v) = integral f_r(v, l) (n.l) dω_l     (the white furnace, Heitz 2014 sec. 5),
 *
 * of the largest channel, at the material sliders' albedo, metallic and roughness, over n.v: for
 * fixed sliders E depends on n.v alone. The composite (shaders/playground/composite.frag) looks
 * up the pixel's n.v and marks the pixel where E exceeds ENERGY_GAIN_LIMIT.
 *
 * Nodes: u = sqrt(n.v) evenly spaced, so they crowd toward grazing where E changes fastest.
 * Between nodes the lookup interpolates linearly: a BRDF whose nodes all stay at or below the
 * limit is never marked between them (an interpolation of values <= L is <= L).
 */
import { FURNACE_TOLERANCE } from './check-quadrature';

/** Table entries; node k sits at n.v = (k / (ENERGY_TABLE_SIZE - 1))^2. */
export const ENERGY_TABLE_SIZE = 17;
/**
 * The smallest n.v the rule is evaluated at: the first nodes (n.v = 0 and 0.0039) take the
 * albedo at 0.005, where the view direction still has a hemisphere of light directions in front.
 */
export const ENERGY_TABLE_MIN_NDOTV = 0.005;
/**
 * Marked above this albedo: 1 + FURNACE_TOLERANCE (1e-3), the checks' white-furnace margin, 50x
 * what the measurement itself can err by: the rule is exact to 1e-14 on a white Lambert at every
 * node (tests/unit/playground/energy-table.test.ts) and to 2e-5 on the reference
 * (ALBEDO_QUADRATURE_ERROR_BOUND), and fp32 evaluation of f adds ~1e-6. So a white Lambert
 * (E = 1 exactly) is never marked, and a BRDF that creates energy by a factor is.
 */
export const ENERGY_GAIN_LIMIT = 1 + FURNACE_TOLERANCE;

/** n.v of table node k. */
export function energyTableNdotV(k: number): number {
  const u = k / (ENERGY_TABLE_SIZE - 1);
  return u * u;
}

/** E at a pixel's n.v from a table: the composite's lookup (playground/composite.frag energyAt), in TS. */
export function energyAt(table: ArrayLike<number>, NdotV: number): number {
  const x = Math.sqrt(Math.min(1, Math.max(0, NdotV))) * (ENERGY_TABLE_SIZE - 1);
  const i = Math.min(Math.floor(x), ENERGY_TABLE_SIZE - 2);
  const t = x - i;
  return table[i]! * (1 - t) + table[i + 1]! * t;
}

/** Whether a pixel at n.v reflects more than arrives, by a table. */
export function gainsEnergy(table: ArrayLike<number>, NdotV: number): boolean {
  return energyAt(table, NdotV) > ENERGY_GAIN_LIMIT;
}
