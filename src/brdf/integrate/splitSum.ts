import type { Model } from '../models';
import { resolveModel } from '../models';
import type { Vec3 } from '../vec3';
import { dot, reflect } from '../vec3';
import { PI, SPLIT_SUM_HORIZON_STEPS, TABLE_MIN_NDOTV } from '../constants';
import { G_BY_MODEL } from '../geometry';
import { G1_Smith } from '../G1_Smith';
import { alphaFromRoughness } from '../roughness';
import { gaussLegendre } from './gaussLegendre';
import { hammersley } from './hammersley';
import { tableNdotV, tableRoughness } from './lutCoords';
import { sampleGGX_NDF, sampleGGX_VNDF } from './samplers';

/**
 * The split-sum environment BRDF (Karis 2013, "Real Shading in Unreal Engine 4", eq. 8 and the
 * IntegrateBRDF listing): with Schlick's F and F90 = 1,
 *   integral f_spec cos dl = F0 * scale + bias,
 *   scale = integral (1 - Fc) f/F cos dl,  bias = integral Fc f/F cos dl,  Fc = (1 - v.h)^5.
 * scale + bias is the directional albedo with F = 1. The Fresnel split is Schlick's by
 * definition; the model only chooses G (D is always GGX).
 */
export interface SplitSum {
  scale: number;
  bias: number;
}

const PANEL_NODES = 16;
const PHI_NODES = 16;

/**
 * Deterministic quadrature over the GGX half-vector distribution.
 * Substituting t = sin^2 / (sin^2 + a^2 cos^2) for theta_h turns D(h) (n.h) dω_h into
 * dt dφ / (2π) (the NDF sampling map, Walter et al. 2007 eq. 35), so the integrand becomes
 * G (v.h) / (n.v n.h), smooth even at alpha = 1e-4. For each φ the horizon n.l = 0 is found in
 * closed form, tan 2θ = -n.v / (sin θ_v cos φ), so no integrand is cut by a kink; t is split into
 * panels geometric in 1 - t (where θ leaves the lobe), φ into panels around π/2 (where the
 * horizon moves fastest at grazing). Symmetric in φ: [0, π] doubled.
 */
export function splitSumQuadrature(NdotV: number, roughness: number, model?: Model): SplitSum {
  const G = G_BY_MODEL[resolveModel(model).geometry];
  const mu = Math.min(1, Math.max(NdotV, TABLE_MIN_NDOTV));
  const alpha = alphaFromRoughness(roughness);
  const a2 = alpha * alpha;
  const sinV = Math.sqrt(Math.max(0, 1 - mu * mu));
  let scale = 0;
  let bias = 0;
  for (const [phi, wPhi] of phiNodes(mu)) {
    const cosPhi = Math.cos(phi);
    const thetaMax = (PI - Math.atan2(mu, sinV * cosPhi)) / 2;
    const s2 = Math.sin(thetaMax) ** 2;
    const tMax = s2 / (s2 + a2 * (1 - s2));
    for (const [t, wT] of tNodes(tMax)) {
      const cos2 = (1 - t) / (1 + (a2 - 1) * t);
      const cosH = Math.sqrt(cos2);
      const sinH = Math.sqrt(Math.max(0, 1 - cos2));
      const VdotH = sinV * sinH * cosPhi + mu * cosH;
      const NdotL = 2 * VdotH * cosH - mu;
      if (NdotL <= 0 || VdotH <= 0) continue;
      const w = (wPhi * wT * G(mu, NdotL, alpha) * VdotH) / (mu * cosH);
      const x = 1 - VdotH;
      const Fc = x * x * x * x * x;
      scale += (1 - Fc) * w;
      bias += Fc * w;
    }
  }
  // (1 / 2π) dt dφ, doubled for the mirrored half of φ.
  return { scale: scale / PI, bias: bias / PI };
}

function* tNodes(tMax: number): Generator<[number, number]> {
  // Panels at 1 - t = 1, 0.1, 0.01, ... down to 1 - tMax.
  const uMin = 1 - tMax;
  const edges = [0];
  for (let u = 0.1; u > uMin && u > 1e-14; u /= 10) edges.push(1 - u);
  edges.push(tMax);
  yield* panelNodes(edges, PANEL_NODES);
}

function* phiNodes(mu: number): Generator<[number, number]> {
  const mid = PI / 2;
  const edges = new Set<number>([0, mid, PI]);
  for (let d = Math.max(mu, 1e-3); d < mid; d *= 4) {
    edges.add(mid - d);
    edges.add(mid + d);
  }
  yield* panelNodes(
    [...edges].sort((a, b) => a - b),
    PHI_NODES,
  );
}

function* panelNodes(edges: readonly number[], n: number): Generator<[number, number]> {
  const { nodes, weights } = gaussLegendre(n);
  for (let k = 0; k + 1 < edges.length; k++) {
    const a = edges[k]!;
    const b = edges[k + 1]!;
    if (!(b > a)) continue;
    const half = (b - a) / 2;
    for (let i = 0; i < n; i++) yield [a + half * (1 + nodes[i]!), half * weights[i]!];
  }
}

export type SamplingStrategy = 'ndf' | 'vndf' | 'vndf-clipped';

/**
 * Monte Carlo estimate with n Hammersley samples (what a GPU LUT generator does).
 * NDF sampling: weight G (v.h) / (n.v n.h) (Karis 2013, IntegrateBRDF).
 * VNDF sampling: weight G / G1(v) (Heitz 2018, sec. 4; G1 the exact Smith term that the
 * visible-normal pdf contains, whatever G the model uses).
 * 'vndf-clipped' is not Monte Carlo: it is splitSumClipped with the same number of evaluations.
 */
export function splitSumMonteCarlo(NdotV: number, roughness: number, samples: number, strategy: SamplingStrategy, model?: Model): SplitSum {
  if (strategy === 'vndf-clipped') return splitSumClipped(NdotV, roughness, samples, model);
  const geometry = resolveModel(model).geometry;
  const G = G_BY_MODEL[geometry];
  const mu = Math.min(1, Math.max(NdotV, TABLE_MIN_NDOTV));
  const alpha = alphaFromRoughness(roughness);
  const v: Vec3 = [Math.sqrt(1 - mu * mu), 0, mu];
  const G1v = G1_Smith(mu, alpha);
  const sum: SplitSum = { scale: 0, bias: 0 };
  for (let i = 0; i < samples; i++) {
    const u = hammersley(i, samples);
    const h = strategy === 'ndf' ? sampleGGX_NDF(u, alpha) : sampleGGX_VNDF(v, u, alpha);
    const l = reflect(v, h);
    const NdotL = l[2];
    const VdotH = dot(v, h);
    if (NdotL <= 0 || VdotH <= 0) continue;
    const g = G(mu, NdotL, alpha);
    const w = strategy === 'ndf' ? (g * VdotH) / (mu * h[2]) : g / G1v;
    addFresnelSplit(sum, VdotH, w);
  }
  return { scale: sum.scale / samples, bias: sum.bias / samples };
}

/** sum += w (1 - Fc, Fc), Fc = (1 - v.h)^5: one sample's share of scale and bias. */
function addFresnelSplit(sum: SplitSum, VdotH: number, w: number): void {
  const x = 1 - VdotH;
  const Fc = x * x * x * x * x;
  sum.scale += (1 - Fc) * w;
  sum.bias += Fc * w;
}

/** Points per axis of splitSumClipped's product rule for a budget of `samples` evaluations. */
export function clippedOrder(samples: number): number {
  return Math.max(1, Math.round(Math.sqrt(samples)));
}

/**
 * The split sum as a product rule over the visible-normal disk, clipped at the horizon.
 * VNDF sampling (Heitz 2018) maps (u1, u2) in [0, 1]^2 to h with weight G / G1(v) <= 1, bounded
 * even at grazing n.v; what a point set handles badly is the kink where l = reflect(v, h) falls
 * below the horizon and the weight drops to 0. Along each ray u2 = const of the disk, n.l > 0
 * holds on one interval u1 in [0, u1max) (one crossing, visible at u1 = 0: checked across n.v and
 * roughness in tests/unit/brdf/exact.test.ts), so u1max is found by bisection
 * (SPLIT_SUM_HORIZON_STEPS) and the ray is integrated over [0, u1max) only, by Gauss-Legendre,
 * whose error falls fast on a smooth integrand. u2 takes equally spaced midpoints: the integrand
 * is periodic in u2, where the midpoint rule converges fast, faster than any power for a smooth
 * one (Trefethen and Weideman 2014, "The exponentially convergent trapezoidal rule", SIAM Review
 * 56(3)). samples = order^2 evaluations (clippedOrder). Its error against the quadrature, and
 * against Hammersley VNDF at the same cost, is measured by tests/unit/brdf/exact.test.ts (float64)
 * and tests/gpu/lut.spec.ts (the GLSL twin).
 */
export function splitSumClipped(NdotV: number, roughness: number, samples: number, model?: Model): SplitSum {
  const mu = Math.min(1, Math.max(NdotV, TABLE_MIN_NDOTV));
  const order = clippedOrder(samples);
  const sum: SplitSum = { scale: 0, bias: 0 };
  for (const p of clippedRulePoints(mu, alphaFromRoughness(roughness), order, model)) {
    if (p.w > 0) addFresnelSplit(sum, p.VdotH, p.w);
  }
  return { scale: sum.scale / order, bias: sum.bias / order };
}

export interface ClippedPoint {
  /** l = reflect(v, h) */
  l: Vec3;
  VdotH: number;
  /** order x the point's share of the F = 1 integral: u1max w_i G / G1(v), w_i on [0, 1]; 0 below the horizon */
  w: number;
}

/**
 * The order^2 points of the clipped rule for the view v = (sin, 0, n.v): on each ray
 * u2 = (j + 0.5) / order of the visible-normal disk, Gauss-Legendre nodes on [0, u1max).
 * Weights sum to order x the directional albedo with F = 1.
 */
export function* clippedRulePoints(mu: number, alpha: number, order: number, model?: Model): Generator<ClippedPoint> {
  const G = G_BY_MODEL[resolveModel(model).geometry];
  const v: Vec3 = [Math.sqrt(1 - mu * mu), 0, mu];
  const G1v = G1_Smith(mu, alpha);
  const { nodes, weights } = gaussLegendre(order);
  for (let j = 0; j < order; j++) {
    const u2 = (j + 0.5) / order;
    const u1Max = visibleRayEnd(v, u2, alpha);
    for (let i = 0; i < order; i++) {
      const h = sampleGGX_VNDF(v, [(u1Max * (1 + nodes[i]!)) / 2, u2], alpha);
      const l = reflect(v, h);
      const VdotH = dot(v, h);
      const visible = l[2] > 0 && VdotH > 0;
      yield { l, VdotH, w: visible ? (u1Max * weights[i]! * G(mu, l[2], alpha)) / (2 * G1v) : 0 };
    }
  }
}

/** n.l of l = reflect(v, h(u1, u2)), h by VNDF sampling. */
function reflectedNdotL(v: Vec3, u1: number, u2: number, alpha: number): number {
  const h = sampleGGX_VNDF(v, [u1, u2], alpha);
  return 2 * dot(v, h) * h[2] - v[2];
}

/** The u1 at which the ray u2 = const of the visible-normal disk reflects v below the horizon (1 if it never does). */
export function visibleRayEnd(v: Vec3, u2: number, alpha: number): number {
  if (reflectedNdotL(v, 1, u2, alpha) > 0) return 1;
  let lo = 0;
  let hi = 1;
  for (let k = 0; k < SPLIT_SUM_HORIZON_STEPS; k++) {
    const mid = (lo + hi) / 2;
    if (reflectedNdotL(v, mid, u2, alpha) > 0) lo = mid;
    else hi = mid;
  }
  return (lo + hi) / 2;
}

export interface SplitSumTableOptions {
  /** Monte Carlo sample count (ignored by 'quadrature'). */
  samples?: number;
  strategy?: SamplingStrategy | 'quadrature';
  model?: Model;
}

/**
 * A size x size split-sum table, (scale, bias) interleaved, row j = roughness, column i = n.v,
 * generated at the nodes of lutCoords.ts (edges exact). Read it bilinearly between the nodes, as
 * dfgLookup (shaders/brdf/integrate/lutCoords.glsl) does.
 */
export function splitSumTable(size: number, options: SplitSumTableOptions = {}): Float64Array {
  const { samples = 1024, strategy = 'quadrature', model } = options;
  const out = new Float64Array(size * size * 2);
  for (let j = 0; j < size; j++) {
    for (let i = 0; i < size; i++) {
      const mu = tableNdotV(i, size);
      const r = tableRoughness(j, size);
      const s = strategy === 'quadrature' ? splitSumQuadrature(mu, r, model) : splitSumMonteCarlo(mu, r, samples, strategy, model);
      out[(j * size + i) * 2] = s.scale;
      out[(j * size + i) * 2 + 1] = s.bias;
    }
  }
  return out;
}
