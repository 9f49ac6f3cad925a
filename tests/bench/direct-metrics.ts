/**
 * The pure parts of the direct-lighting benchmark (tests/bench/direct.bench.spec.ts), tested in
 * tests/unit/bench/direct.test.ts: the variants it measures, the reference radiance, the error
 * of an image against it, the median of repeated timings and the Pareto front of time against
 * error. No DOM, no GL, nothing Vite-only (the Playwright side imports it); the pixels' rays
 * are in direct-pixels.ts.
 */
import type { Material, Model, ResolvedModel, Vec3 } from '../../src/brdf/index';
import { DEFAULT_MODEL, evaluateBrdf, Fd_Lambert } from '../../src/brdf/index';
import { dot, normalize } from '../../src/brdf/vec3';
import type { DirectionalLight } from '../../src/gl/material/programs';
import { makeVariant, rowValues, type MaterialVariant } from '../../src/gl/material/variants';
import type { SurfaceHit } from '../../src/gl/material/view';
import { VARIANT_TABLE, type VariantParamName } from '../../src/state/material';

/**
 * The exact model every image is held against: height-correlated Smith (Heitz 2014), the exact
 * dielectric Fresnel, the reference's own diffuse (DEFAULT_MODEL's, Lambert with the 1 - F
 * weight) and Kulla-Conty multiple-scattering compensation.
 */
export const REFERENCE_MODEL: ResolvedModel = Object.freeze({
  geometry: 'smith-height-correlated',
  fresnel: 'exact',
  diffuse: DEFAULT_MODEL.diffuse,
  multiScatter: true,
});

/** The variant rows that change what a lit sphere shows (the model switches and the precision); every other row stays at its default. */
export const BENCH_ROWS = ['geometry', 'fresnel', 'diffuse', 'multiScatter', 'precision'] as const satisfies readonly VariantParamName[];

/** Every combination of BENCH_ROWS' values, in table order (the first is DEFAULT_VARIANT when each row's first value is its default). */
export function benchVariants(): MaterialVariant[] {
  let partials: Partial<MaterialVariant>[] = [{}];
  for (const name of BENCH_ROWS) partials = partials.flatMap((p) => rowValues(VARIANT_TABLE[name]).map((value) => ({ ...p, [name]: value })));
  return partials.map((p) => makeVariant(p));
}

/** A short name: 'smith-height-correlated, exact F, burley, MS, mediump'. */
export function variantLabel(v: MaterialVariant): string {
  return [v.geometry, `${v.fresnel} F`, v.diffuse, ...(v.multiScatter ? ['MS'] : []), v.precision].join(', ');
}

/**
 * The mesh is a 96 x 64 SphereGeometry inscribed in the unit sphere: its silhouette lies at most
 * 1 - cos(pi / 64) cos(pi / 96) = 1.7e-3 inside the analytic one. A pixel counts only when its
 * four corners hit a sphere of radius 1 - SILHOUETTE_MARGIN, so it is covered by the mesh too.
 */
export const SILHOUETTE_MARGIN = 5e-3;

/** A BRDF f_r(n, v, l) (per steradian, no cosine), linear RGB. */
export type Brdf = (n: Vec3, v: Vec3, l: Vec3) => Vec3;

/** The reference: both lobes of evaluateBrdf under `model` (REFERENCE_MODEL unless told). */
export function referenceBrdf(material: Material, model: Model = REFERENCE_MODEL): Brdf {
  return (n, v, l) => {
    const f = evaluateBrdf(material, n, v, l, model);
    return [f.diffuse[0] + f.specular[0], f.diffuse[1] + f.specular[1], f.diffuse[2] + f.specular[2]];
  };
}

/** Lambert alone, albedo / pi (Lambert 1760; Fd_Lambert), no Fresnel weight: three.js's MeshLambertMaterial. */
export function lambertBrdf(albedo: Vec3): Brdf {
  const fd = Fd_Lambert();
  return () => [albedo[0] * fd, albedo[1] * fd, albedo[2] * fd];
}

/**
 * Outgoing radiance at each hit, float64 (3 values a pixel): L = sum_i f_r(n, v, l_i) E_i (n.l_i),
 * E_i = colour x intensity, as shaders/material.frag sums it (src/gl/material/programs.ts).
 */
export function radiance(hits: readonly SurfaceHit[], lights: readonly DirectionalLight[], brdf: Brdf): Float64Array {
  const out = new Float64Array(3 * hits.length);
  hits.forEach((hit, k) => {
    const sum = [0, 0, 0];
    for (const light of lights) {
      const l = normalize(light.direction)!;
      const NdotL = dot(hit.n, l);
      if (!(NdotL > 0)) continue;
      const f = brdf(hit.n, hit.v, l);
      for (let c = 0; c < 3; c++) sum[c]! += f[c]! * light.color[c]! * light.intensity * NdotL;
    }
    out.set(sum, 3 * k);
  });
  return out;
}

export interface ErrorStats {
  /** counted pixels */
  pixels: number;
  /** sqrt of the mean of (x - ref)^2 over the pixels and R, G, B */
  rmse: number;
  /** max |x - ref| over the pixels and R, G, B */
  max: number;
  /** rmse / the mean of the reference */
  relativeRmse: number;
}

/**
 * Error of an RGBA image (`image`, 4 values a pixel) against the reference radiance (`reference`,
 * 3 values per counted pixel, in the order of `index`). `decode` maps a stored value to radiance.
 */
export function errorStats(
  image: ArrayLike<number>,
  reference: ArrayLike<number>,
  index: ArrayLike<number>,
  decode: (x: number) => number = (x) => x,
): ErrorStats {
  let sq = 0;
  let max = 0;
  let sum = 0;
  for (let k = 0; k < index.length; k++)
    for (let c = 0; c < 3; c++) {
      const r = reference[3 * k + c]!;
      const d = decode(image[4 * index[k]! + c]!) - r;
      sq += d * d;
      max = Math.max(max, Math.abs(d));
      sum += r;
    }
  const n = 3 * index.length;
  const rmse = Math.sqrt(sq / n);
  return { pixels: index.length, rmse, max, relativeRmse: rmse / (sum / n) };
}

export function median(xs: readonly number[]): number {
  const s = [...xs].sort((a, b) => a - b);
  const m = s.length >> 1;
  return s.length % 2 ? s[m]! : (s[m - 1]! + s[m]!) / 2;
}

/**
 * Indices of the points no other point beats in both run time and error (lower is better), in
 * order of increasing time. A point is dominated when another is no worse in both and better
 * in one; equal points are all kept.
 */
export function paretoFront(points: readonly { time: number; error: number }[]): number[] {
  const dominated = (a: { time: number; error: number }) =>
    points.some((b) => b.time <= a.time && b.error <= a.error && (b.time < a.time || b.error < a.error));
  return points
    .map((p, i) => ({ p, i }))
    .filter(({ p }) => !dominated(p))
    .sort((a, b) => a.p.time - b.p.time || a.p.error - b.p.error)
    .map(({ i }) => i);
}
