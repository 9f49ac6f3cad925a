/**
 * The inputs the playground's checks evaluate (a fixed grid, so a check says the same thing every
 * run), and the TS reference as a ProbeEvaluator: the values the GPU's are compared with, and a
 * stand-in for the GPU in the unit tests of the check logic.
 *
 * Frame: n = +z, v = (sin theta_v, 0, n.v), l at azimuth phi from v's plane.
 */
import type { Material, Vec3 } from '../../brdf/index';
import { D_GGX, evaluateBrdf, F_Schlick, G_SchlickGGX, V_SchlickGGX, alphaFromRoughness } from '../../brdf/index';
import { sinSquared } from './check-quadrature';
import type { BrdfSample, BrdfSampleValue, ProbeEvaluator, TermArgs, TermValues } from './probe';

export const NORMAL: Vec3 = [0, 0, 1];

/** n.v and n.l of the grid: grazing (1e-3) to normal, denser toward grazing where terms change fastest. */
export const GRID_COSINES = [1e-3, 0.05, 0.15, 0.3, 0.5, 0.7, 0.85, 1];
/** Azimuths of l from v's half-plane: 0 puts l on v's side (back toward the viewer), pi on the mirror side. */
export const GRID_AZIMUTHS = [0, Math.PI / 3, (2 * Math.PI) / 3, Math.PI];
/**
 * Perceptual roughness of the grid. From 0.2: below it a term written in the textbook form
 * (1 - (n.h)^2 from n.h) loses more than 1e-4 of its value to fp32 near the peak (6e-8 / alpha^2),
 * which is the fp32 format's fault, not the reader's.
 */
export const GRID_ROUGHNESS = [0.2, 0.35, 0.5, 0.7, 0.85, 1];
/** F0 and F90 of the term grid: dielectric, metal-like, and F90 below 1 (the three-argument overload). */
export const GRID_F0 = [0.04, 0.5, 0.95];
export const GRID_F90 = [1, 0.5];
/** Materials of the BRDF grid: white and coloured, dielectric, half and full metal. */
export const GRID_MATERIALS: readonly Omit<Material, 'roughness'>[] = [
  { albedo: [1, 1, 1], metallic: 0 },
  { albedo: [0.9, 0.6, 0.2], metallic: 0 },
  { albedo: [0.8, 0.8, 0.8], metallic: 0.5 },
  { albedo: [1, 1, 1], metallic: 1 },
  { albedo: [0.95, 0.64, 0.54], metallic: 1 },
];

/** A direction with cosine `cosTheta` to n at azimuth phi. */
export function direction(cosTheta: number, phi: number): Vec3 {
  const s = Math.sqrt(sinSquared(cosTheta));
  return [s * Math.cos(phi), s * Math.sin(phi), cosTheta];
}

/** One configuration of the grid, labelled for messages and plots. */
export interface GridPoint {
  NdotV: number;
  NdotL: number;
  phi: number;
  roughness: number;
  v: Vec3;
  l: Vec3;
}

export function gridPoints(): GridPoint[] {
  const out: GridPoint[] = [];
  for (const roughness of GRID_ROUGHNESS)
    for (const NdotV of GRID_COSINES)
      for (const NdotL of GRID_COSINES)
        for (const phi of GRID_AZIMUTHS) out.push({ NdotV, NdotL, phi, roughness, v: direction(NdotV, 0), l: direction(NdotL, phi) });
  return out;
}

/** The scalar arguments of the terms at one configuration (float64, from the directions). */
export function termArgsAt(p: Pick<GridPoint, 'v' | 'l' | 'roughness'>, F0: number, F90: number): TermArgs {
  const [vx, vy, vz] = p.v;
  const [lx, ly, lz] = p.l;
  const hx = vx + lx;
  const hy = vy + ly;
  const hz = vz + lz;
  const len = Math.hypot(hx, hy, hz);
  const NdotH = hz / len;
  const NxH2 = (hx * hx + hy * hy) / (len * len);
  return { NdotV: vz, NdotL: lz, NdotH, NxH2, VdotH: (vx * hx + vy * hy + vz * hz) / len, alpha: alphaFromRoughness(p.roughness), F0, F90 };
}

/** Term inputs: every grid point, F0 and F90 cycling through their lists. */
export function termGrid(): { point: GridPoint; args: TermArgs }[] {
  return gridPoints().map((point, k) => ({
    point,
    args: termArgsAt(point, GRID_F0[k % GRID_F0.length]!, GRID_F90[Math.floor(k / GRID_F0.length) % GRID_F90.length]!),
  }));
}

/** BRDF inputs: every grid point, the materials cycling through GRID_MATERIALS. */
export function brdfGrid(): { point: GridPoint; sample: BrdfSample }[] {
  return gridPoints().map((point, k) => {
    const m = GRID_MATERIALS[k % GRID_MATERIALS.length]!;
    return { point, sample: { material: { ...m, roughness: point.roughness }, n: NORMAL, v: point.v, l: point.l } };
  });
}

/** The TS reference's terms (src/brdf) at TermArgs. */
export function referenceTerms(x: TermArgs): TermValues {
  return {
    D_GGX: D_GGX(x.NdotH, x.NxH2, x.alpha),
    F_Schlick: F_Schlick(x.VdotH, x.F0, x.F90),
    F_SchlickRGB: F_Schlick(x.VdotH, x.F0, 1),
    G_SchlickGGX: G_SchlickGGX(x.NdotV, x.NdotL, x.alpha),
    V_SchlickGGX: V_SchlickGGX(x.NdotV, x.NdotL, x.alpha),
  };
}

/** The TS reference's BRDF (default model, as the probe's default variant) at one sample. */
export function referenceBrdf(s: BrdfSample): BrdfSampleValue {
  const f = evaluateBrdf(s.material, s.n, s.v, s.l);
  const valid = s.v[2] > 0 && s.l[2] > 0;
  return { valid, diffuse: f.diffuse, specular: f.specular };
}

/** The TS reference as an evaluator, with optional changes (the unit tests' "readers"). */
export function referenceEvaluator(
  change: { terms?: (x: TermArgs, ref: TermValues) => TermValues; brdf?: (s: BrdfSample, ref: BrdfSampleValue) => BrdfSampleValue } = {},
): ProbeEvaluator {
  return {
    terms: async (args) => args.map((x) => (change.terms ? change.terms(x, referenceTerms(x)) : referenceTerms(x))),
    brdf: async (samples) => samples.map((s) => (change.brdf ? change.brdf(s, referenceBrdf(s)) : referenceBrdf(s))),
  };
}
