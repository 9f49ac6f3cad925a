/**
 * Seeded BRDF inputs for the GPU specs. Every number is rounded to fp32 (Math.fround) before it
 * goes to either side, so the TS reference and the shader evaluate exactly the same input and a
 * difference is the shader's arithmetic, not the upload.
 */
import type { Material, ResolvedModel, Vec3 } from '../../src/brdf/index';
// Not from src/brdf/index: Node-side spec code imports only modules without data files.
import { mulberry32 } from '../../src/brdf/integrate/random';
import type { ProbeInput } from './probe';

export type Category = 'generic' | 'grazing' | 'near-peak' | 'edges';

export interface LabelledInput extends ProbeInput {
  category: Category;
}

const f = Math.fround;
const f3 = (a: Vec3): Vec3 => [f(a[0]), f(a[1]), f(a[2])];
const dot = (a: Vec3, b: Vec3) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
const cross = (a: Vec3, b: Vec3): Vec3 => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
const scale = (a: Vec3, s: number): Vec3 => [a[0] * s, a[1] * s, a[2] * s];
const unit = (a: Vec3): Vec3 => scale(a, 1 / Math.hypot(a[0], a[1], a[2]));

/** An orthonormal tangent pair of the unit vector n. */
function frame(n: Vec3): [Vec3, Vec3] {
  const t = unit(cross(Math.abs(n[0]) < 0.9 ? [1, 0, 0] : [0, 1, 0], n));
  return [t, cross(n, t)];
}

/** The direction at polar angle theta (from axis) and azimuth phi around a unit axis. */
function around(axis: Vec3, theta: number, phi: number): Vec3 {
  const [t, b] = frame(axis);
  const s = Math.sin(theta);
  return unit([
    Math.cos(theta) * axis[0] + s * (Math.cos(phi) * t[0] + Math.sin(phi) * b[0]),
    Math.cos(theta) * axis[1] + s * (Math.cos(phi) * t[1] + Math.sin(phi) * b[1]),
    Math.cos(theta) * axis[2] + s * (Math.cos(phi) * t[2] + Math.sin(phi) * b[2]),
  ]);
}

export function makeRng(seed: number) {
  const next = mulberry32(seed);
  return {
    next,
    range: (lo: number, hi: number) => lo + (hi - lo) * next(),
    pick: <T>(xs: readonly T[]): T => xs[Math.floor(next() * xs.length)]!,
    unitVector: (): Vec3 => {
      const z = 2 * next() - 1;
      const phi = 2 * Math.PI * next();
      const s = Math.sqrt(1 - z * z);
      return [s * Math.cos(phi), s * Math.sin(phi), z];
    },
  };
}
type Rng = ReturnType<typeof makeRng>;

const METALLIC = [0, 0.5, 1] as const;

function material(rng: Rng, roughness: number): Material {
  return { albedo: f3([rng.next(), rng.next(), rng.next()]), metallic: rng.pick(METALLIC), roughness: f(roughness) };
}

/** Directions need not be unit length for evaluateBrdf: scale some, as callers may. */
function unnormalised(rng: Rng, a: Vec3): Vec3 {
  return f3(rng.next() < 0.25 ? scale(a, rng.range(0.5, 2)) : a);
}

/** n anywhere on the sphere, v and l in its hemisphere at cosines drawn from [cosMin, 1]. */
function directions(rng: Rng, cosV: [number, number], cosL: [number, number]) {
  const n = rng.unitVector();
  const v = around(n, Math.acos(rng.range(cosV[0], cosV[1])), rng.range(0, 2 * Math.PI));
  const l = around(n, Math.acos(rng.range(cosL[0], cosL[1])), rng.range(0, 2 * Math.PI));
  return { n, v, l };
}

/**
 * Lowest n.v, n.l drawn. Closer to the horizon, fp32 rounding of the directions decides on
 * which side of it an input lies (the stress grid tests that region: finite, >= 0, zero below).
 */
export const MIN_PARITY_COSINE = 1e-3;

/**
 * Angle of h from n in the near-peak category, degrees. Below ~0.1 degree the fp32 rounding of
 * the directions themselves (about 1e-7 rad in h) moves |n x h|^2, and with it D at alpha = 1e-4,
 * by more than 1e-3: the limit of fp32 inputs, not of the formulation (the lead's fp32 emulation
 * of the same code shows it too). The textbook 1 - (n.h)^2 form fails here by percents.
 */
export const NEAR_PEAK_DEGREES: [number, number] = [0.1, 0.5];

/**
 * Smallest v.h in the near-peak category. h comes from v + l, whose length is 2 v.h: for nearly
 * opposite v and l the fp32 rounding of v and l (1e-7) turns into 1e-7 / (2 v.h) rad of h,
 * amplified 4x in D ~ |n x h|^-4 off the peak. 0.3 keeps that amplification below 2 so the
 * category measures D's own formulation; small v.h at moderate roughness is in 'generic'.
 */
export const NEAR_PEAK_MIN_VDOTH = 0.3;

export function generateInputs(seed: number, count: number): LabelledInput[] {
  const rng = makeRng(seed);
  const out: LabelledInput[] = [];
  const push = (category: Category, m: Material, d: { n: Vec3; v: Vec3; l: Vec3 }) =>
    out.push({ category, material: m, n: unnormalised(rng, d.n), v: unnormalised(rng, d.v), l: unnormalised(rng, d.l) });
  while (out.length < count) {
    switch (out.length % 4) {
      case 0: // anywhere above the horizon, any roughness
        push('generic', material(rng, rng.next()), directions(rng, [0.02, 1], [0.02, 1]));
        break;
      case 1: // one or both directions grazing
        push(
          'grazing',
          material(rng, rng.next()),
          rng.next() < 0.5 ? directions(rng, [MIN_PARITY_COSINE, 0.05], [0.02, 1]) : directions(rng, [MIN_PARITY_COSINE, 0.05], [MIN_PARITY_COSINE, 0.05]),
        );
        break;
      case 2: {
        // low roughness with h a fraction of a degree from n: where 1 - (n.h)^2 cancels in fp32
        const n = rng.unitVector();
        const theta = (rng.range(NEAR_PEAK_DEGREES[0], NEAR_PEAK_DEGREES[1]) * Math.PI) / 180;
        const h = around(n, theta, rng.range(0, 2 * Math.PI));
        const v = around(h, Math.acos(rng.range(NEAR_PEAK_MIN_VDOTH, 1)), rng.range(0, 2 * Math.PI));
        const l = unit(scale(h, 2 * dot(v, h)).map((x, i) => x - v[i]!) as unknown as Vec3);
        if (dot(n, v) < 0.02 || dot(n, l) < 0.02) continue;
        push('near-peak', material(rng, rng.pick([0, 0.005, 0.01, 0.02, 0.045, 0.089, 0.15])), { n, v, l });
        break;
      }
      default: {
        // exact edge values: roughness 0 / 1, metallic 0 / 1, albedo channels 0 / 1, v = n
        const m: Material = { albedo: [rng.pick([0, 1]), rng.pick([0, 0.5, 1]), rng.pick([0, 1])], metallic: rng.pick([0, 1]), roughness: rng.pick([0, 1]) };
        const d = directions(rng, [0.02, 1], [0.02, 1]);
        push('edges', m, rng.next() < 0.3 ? { ...d, v: d.n } : d);
      }
    }
  }
  return out;
}

/** A model's short name in test titles and reports: geometry/fresnel/diffuse[/ms]. */
export const modelLabel = (m: ResolvedModel): string => `${m.geometry}/${m.fresnel}/${m.diffuse}${m.multiScatter ? '/ms' : ''}`;
