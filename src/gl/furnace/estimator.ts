/**
 * TS twin of the furnace's ground-truth estimator (shaders/furnace/truth.frag with
 * furnace/sequence.glsl): the same points, scramble, frame, samplers and weights, in float64,
 * over the TS reference BRDF; its building blocks are the TS twins of the shaders' own
 * (src/brdf/integrate/random.ts, basis.ts, samplers.ts, hammersley.ts). Used to choose sample
 * counts, to test the estimator against the quadrature reference in Node
 * (tests/unit/gl/furnace/estimator.test.ts) and to compare GPU pixels with
 * (tests/e2e/furnace-widget.spec.ts). Pure: no DOM.
 *
 * L_out(v) = integral f_r(v, l) L_env (n.l) dl, split by lobe:
 * - single-scattering specular, GGX visible-normal samples (Heitz 2018, "Sampling the GGX
 *   Distribution of Visible Normals", JCGT 7(4), eq. 3; with the reflection Jacobian
 *   1 / (4 v.h), Walter et al. 2007, eq. 14: pdf of l = G1(v) D(h) / (4 n.v));
 * - diffuse + Kulla-Conty multiple scattering, cosine-weighted samples (pdf n.l / pi).
 */
import type { Material, Model, Vec3 } from '../../brdf/index';
import {
  D_GGX,
  G1_Smith,
  INV_PI,
  alphaFromRoughness,
  evaluateTerms,
  radicalInverseBase2,
  resolveModel,
  sampleCosineHemisphere,
  sampleGGX_VNDF,
} from '../../brdf/index';
import { orthonormalBasis } from '../../brdf/integrate/basis';
import { pcgHash, sobol2Bits } from '../../brdf/integrate/random';

const TWO_32 = 4294967296;

/**
 * Radiance of the white furnace's environment, in every direction and channel: the furnace
 * widget's (src/gl/furnace/view.ts) and the IBL's 'furnace' environment (src/gl/ibl/environments.ts).
 */
export const FURNACE_RADIANCE = 1;

/** Bits kept of the Sobol' coordinate: float() of a 24-bit integer is exact, and u < 1. */
export const SOBOL_BITS = 24;
const SOBOL_SCALE = 2 ** SOBOL_BITS;

/** The two scramble keys of target pixel (x, y) in a target `width` pixels wide. */
export function furnaceScrambleKeys(x: number, y: number, width: number): [number, number] {
  const k1 = pcgHash(y * width + x);
  return [k1, pcgHash(k1)];
}

/**
 * Point i in [0, 1)^2, digit-scrambled by the keys (Kollig and Keller 2002, sec. 2.3):
 * radicalInverse(i ^ k) is van der Corput XOR reverse(k); Sobol' keeps 24 bits.
 * The GPU rounds the van der Corput coordinate to fp32 (as shaders/brdf/integrate/hammersley.glsl
 * does); the twin does too.
 */
export function furnacePoint(i: number, keys: readonly [number, number]): [number, number] {
  const u1 = Math.fround(radicalInverseBase2((i ^ keys[0]) >>> 0) * TWO_32) / TWO_32;
  const u2 = ((sobol2Bits(i) ^ keys[1]) >>> (32 - SOBOL_BITS)) / SOBOL_SCALE;
  return [u1, u2];
}

const toWorld = (basis: [Vec3, Vec3, Vec3], l: Vec3): Vec3 => [
  basis[0][0] * l[0] + basis[1][0] * l[1] + basis[2][0] * l[2],
  basis[0][1] * l[0] + basis[1][1] * l[1] + basis[2][1] * l[2],
  basis[0][2] * l[0] + basis[1][2] * l[1] + basis[2][2] * l[2],
];
const toLocal = (basis: [Vec3, Vec3, Vec3], w: Vec3): Vec3 => basis.map((e) => e[0] * w[0] + e[1] * w[1] + e[2] * w[2]) as unknown as Vec3;

export interface PixelEstimate {
  /** Sum of the sample pairs' radiance estimates (divide by `samples` for the mean). */
  sum: Vec3;
  samples: number;
}

/**
 * The ground-truth sum at one pixel for sample indices [first, first + count): normal n,
 * view v, environment radiance `radiance`, the scramble keys of the pixel.
 */
export function estimatePixel(
  m: Material,
  n: Vec3,
  v: Vec3,
  keys: readonly [number, number],
  first: number,
  count: number,
  modelIn?: Model,
  radiance = 1,
): PixelEstimate {
  const model = resolveModel(modelIn);
  const roughness = Math.min(1, Math.max(0, m.roughness));
  const alpha = alphaFromRoughness(roughness);
  const basis = orthonormalBasis(n);
  const vLocal = toLocal(basis, v);
  const G1v = G1_Smith(vLocal[2], alpha);
  const cosineLobes = model.multiScatter || m.metallic < 1;
  const sum = [0, 0, 0];
  for (let k = 0; k < count; k++) {
    const u = furnacePoint(first + k, keys);
    // Specular step: a visible normal, reflected.
    const h = sampleGGX_VNDF(vLocal, u, alpha);
    const VdotH = vLocal[0] * h[0] + vLocal[1] * h[1] + vLocal[2] * h[2];
    const l1: Vec3 = [2 * VdotH * h[0] - vLocal[0], 2 * VdotH * h[1] - vLocal[1], 2 * VdotH * h[2] - vLocal[2]];
    const pdf1 = VdotH > 0 ? (G1v * D_GGX(h[2], h[0] * h[0] + h[1] * h[1], alpha)) / (4 * vLocal[2]) : 0;
    if (l1[2] > 0 && pdf1 > 0) {
      const t = evaluateTerms(m, n, v, toWorld(basis, l1), model);
      if (t) for (let c = 0; c < 3; c++) sum[c]! += ((t.specular[c]! - t.multiScatter[c]!) * t.NdotL) / pdf1;
    }
    if (!cosineLobes) continue;
    // Cosine step: diffuse and multiple scattering.
    const l2 = sampleCosineHemisphere(u);
    const pdf2 = l2[2] * INV_PI;
    if (l2[2] > 0 && pdf2 > 0) {
      const t = evaluateTerms(m, n, v, toWorld(basis, l2), model);
      if (t) for (let c = 0; c < 3; c++) sum[c]! += ((t.diffuse[c]! + t.multiScatter[c]!) * t.NdotL) / pdf2;
    }
  }
  return { sum: [sum[0]! * radiance, sum[1]! * radiance, sum[2]! * radiance], samples: count };
}
