/**
 * Energy curves for <pbr-energy>: the directional albedo E(mu) of a white metal's specular lobe
 * (F = 1) against mu = n.v, and its cosine-weighted average E_avg against roughness, per geometry
 * model, with and without Kulla-Conty multiple-scattering compensation. Every value is the
 * reference's `directionalAlbedo` / `averageAlbedo`; this module only chooses where to sample and
 * memoises (the E_avg curves cost ~1e5 BRDF integrals).
 */
import { directionalAlbedo, averageAlbedo, GEOMETRY_MODELS, type GeometryModel } from '../brdf';

export interface EnergyPoint {
  /** mu = n.v for E(mu) curves; roughness for E_avg curves */
  x: number;
  y: number;
}

export interface EnergyCurveKey {
  geometry: GeometryModel;
  multiScatter: boolean;
}

export const ENERGY_GEOMETRIES: readonly GeometryModel[] = GEOMETRY_MODELS;

/** Nodes 0, 1/(n-1), ..., 1. */
export function unitNodes(count: number): number[] {
  return Array.from({ length: count }, (_, i) => i / (count - 1));
}

/** E(mu) for one model at one roughness (the reference value, F = 1). */
export function albedoAt(mu: number, roughness: number, key: EnergyCurveKey): number {
  return directionalAlbedo(mu, roughness, { geometry: key.geometry, multiScatter: key.multiScatter });
}

/** E_avg(roughness) for one model (the reference value, F = 1). */
export function averageAt(roughness: number, key: EnergyCurveKey): number {
  return averageAlbedo(roughness, { geometry: key.geometry, multiScatter: key.multiScatter });
}

/**
 * E(mu) sampled at `count` nodes over mu in [0, 1]. The reference is zero at mu = 0 (the BRDF is
 * not defined there) while its limit is finite, so the first node is evaluated at `muMin` instead,
 * and the curve is drawn from there.
 */
export function albedoCurve(roughness: number, key: EnergyCurveKey, count = 65, muMin = 1 / 256): EnergyPoint[] {
  return unitNodes(count).map((t) => {
    const mu = Math.max(t, muMin);
    return { x: mu, y: albedoAt(mu, roughness, key) };
  });
}

const averageCache = new Map<string, EnergyPoint[]>();

/** E_avg(roughness) at `count` roughness nodes over [0, 1], memoised per model and count. */
export function averageCurve(key: EnergyCurveKey, count = 33): EnergyPoint[] {
  const id = `${key.geometry}/${key.multiScatter}/${count}`;
  let curve = averageCache.get(id);
  if (!curve) {
    curve = unitNodes(count).map((r) => ({ x: r, y: averageAt(r, key) }));
    averageCache.set(id, curve);
  }
  return curve;
}

/** Linear interpolation of a curve with increasing x (clamped at the ends): the hover read-out between nodes. */
export function interpolateCurve(curve: readonly EnergyPoint[], x: number): number {
  const first = curve[0]!;
  const last = curve[curve.length - 1]!;
  if (x <= first.x) return first.y;
  if (x >= last.x) return last.y;
  let i = 1;
  while (curve[i]!.x < x) i++;
  const a = curve[i - 1]!;
  const b = curve[i]!;
  return a.y + ((b.y - a.y) * (x - a.x)) / (b.x - a.x);
}

/** Every model the energy plot draws: each geometry, single scattering and compensated. */
export function energyKeys(): EnergyCurveKey[] {
  return ENERGY_GEOMETRIES.flatMap((geometry) => [
    { geometry, multiScatter: false },
    { geometry, multiScatter: true },
  ]);
}

/**
 * The headline numbers of the energy lesson, at one roughness for one model, all from the
 * reference: E facing the viewer (mu = 1; 1 - ln 2 at roughness 1 for every Smith G, see the
 * split-sum notes of Karis 2013) and the cosine-weighted average E_avg, with what is lost (1 - E).
 */
export interface EnergyHeadline {
  geometry: GeometryModel;
  multiScatter: boolean;
  roughness: number;
  facing: number;
  average: number;
  lostFacing: number;
  lostAverage: number;
}

export function energyHeadline(roughness: number, key: EnergyCurveKey): EnergyHeadline {
  const facing = albedoAt(1, roughness, key);
  const average = averageAt(roughness, key);
  return { ...key, roughness, facing, average, lostFacing: 1 - facing, lostAverage: 1 - average };
}

const averageInFlight = new Map<string, Promise<EnergyPoint[]>>();

/**
 * `averageCurve` computed a node at a time, calling `pause` between nodes so a page stays
 * responsive (each node is ~50 directional-albedo integrals). One computation per curve and page:
 * concurrent callers share it, and it fills `averageCurve`'s cache.
 */
export function averageCurveAsync(key: EnergyCurveKey, count: number, pause: () => Promise<void>): Promise<EnergyPoint[]> {
  const id = `${key.geometry}/${key.multiScatter}/${count}`;
  const cached = averageCache.get(id);
  if (cached) return Promise.resolve(cached);
  let running = averageInFlight.get(id);
  if (!running) {
    running = (async () => {
      const curve: EnergyPoint[] = [];
      for (const r of unitNodes(count)) {
        curve.push({ x: r, y: averageAt(r, key) });
        await pause();
      }
      averageCache.set(id, curve);
      averageInFlight.delete(id);
      return curve;
    })();
    averageInFlight.set(id, running);
  }
  return running;
}

/** The node of a curve nearest to x (for a cursor that snaps to plotted points). */
export function nearestNode(curve: readonly EnergyPoint[], x: number): number {
  let best = 0;
  for (let i = 1; i < curve.length; i++) if (Math.abs(curve[i]!.x - x) < Math.abs(curve[best]!.x - x)) best = i;
  return best;
}
