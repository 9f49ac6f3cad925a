/**
 * Shared test helpers: seeded directions, an independent path tracer's GGX, and an independent
 * integrator. Nothing here calls src/ (only its types): the oracles are written from the papers'
 * equations in a different form from the reference (tan^2 theta instead of cosines, Clenshaw-Curtis
 * instead of Gauss-Legendre, the horizon in closed form instead of by bisection), so a test that
 * compares src/brdf with them is not the code testing itself.
 */
import type { Vec3 } from '../../../src/brdf/index';

export const WHITE_METAL = { albedo: [1, 1, 1] as Vec3, metallic: 1 };
export const N: Vec3 = [0, 0, 1];

/** A direction at polar angle with cos = mu, azimuth phi, around +z. */
export function dir(mu: number, phi: number): Vec3 {
  const s = Math.sqrt(Math.max(0, 1 - mu * mu));
  return [s * Math.cos(phi), s * Math.sin(phi), mu];
}

/** Seeded random unit vector in the upper hemisphere, with cosines spread to grazing. */
export function randomUpper(rand: () => number, minMu = 1e-4): Vec3 {
  const mu = minMu + (1 - minMu) * rand() ** 2;
  return dir(mu, 2 * Math.PI * rand());
}

export function relErr(a: number, b: number): number {
  return Math.abs(a - b) / Math.max(Math.abs(b), 1e-300);
}

/**
 * A seeded generator of numbers in [0, 1): Marsaglia's xorshift32 (Marsaglia 2003, "Xorshift
 * RNGs", J. Stat. Softw. 8(14), the (13, 17, 5) triple), its state mixed from the seed first so
 * that small seeds do not start in a run of small numbers.
 */
export function seeded(seed: number): () => number {
  let x = (Math.imul(seed ^ 0x9e3779b9, 0x85ebca6b) ^ 0xc2b2ae35) >>> 0 || 1;
  return () => {
    x ^= x << 13;
    x ^= x >>> 17;
    x ^= x << 5;
    x >>>= 0;
    return x / 4294967296;
  };
}

/**
 * Independent GGX with exact separable Smith, written as a path tracer writes it (pbrt-v4,
 * TrowbridgeReitzDistribution: D from tan^2 theta, Lambda from tan^2 theta), not sharing any code
 * or formulation with src/brdf.
 */
export function pathTracerGGX(wo: Vec3, wi: Vec3, alpha: number): number {
  const cosO = wo[2];
  const cosI = wi[2];
  if (cosO <= 0 || cosI <= 0) return 0;
  let wh: Vec3 = [wo[0] + wi[0], wo[1] + wi[1], wo[2] + wi[2]];
  const len = Math.hypot(...wh);
  wh = [wh[0] / len, wh[1] / len, wh[2] / len];
  const cos2h = wh[2] * wh[2];
  const tan2h = (1 - cos2h) / cos2h;
  const e = tan2h / (alpha * alpha);
  const D = 1 / (Math.PI * alpha * alpha * cos2h * cos2h * (1 + e) * (1 + e));
  const lambda = (w: Vec3) => {
    const c2 = w[2] * w[2];
    const t2 = (1 - c2) / c2;
    return (Math.sqrt(1 + alpha * alpha * t2) - 1) / 2;
  };
  const G1 = (w: Vec3) => 1 / (1 + lambda(w));
  return (D * G1(wo) * G1(wi)) / (4 * cosO * cosI);
}

const CC_ORDER = 32;
const ccCache = new Map<number, { nodes: number[]; weights: number[] }>();

/**
 * The (n + 1)-point Clenshaw-Curtis rule on [-1, 1] (Clenshaw and Curtis 1960): nodes
 * cos(k pi / n), weights as in Trefethen 2000, "Spectral Methods in MATLAB", program clencurt.
 * For an analytic integrand it converges about as fast as Gauss-Legendre with as many points
 * (Trefethen 2008, "Is Gauss Quadrature Better than Clenshaw-Curtis?", SIAM Review 50(1)).
 */
export function clenshawCurtis(n = CC_ORDER): { nodes: number[]; weights: number[] } {
  const hit = ccCache.get(n);
  if (hit) return hit;
  const nodes: number[] = [];
  const weights: number[] = [];
  for (let k = 0; k <= n; k++) {
    const theta = (Math.PI * k) / n;
    nodes.push(Math.cos(theta));
    if (k === 0 || k === n) {
      weights.push(n % 2 === 0 ? 1 / (n * n - 1) : 1 / (n * n));
      continue;
    }
    let v = 1;
    for (let j = 1; 2 * j < n; j++) v -= (2 * Math.cos(2 * j * theta)) / (4 * j * j - 1);
    if (n % 2 === 0) v -= Math.cos(n * theta) / (n * n - 1);
    weights.push((2 * v) / n);
  }
  const rule = { nodes, weights };
  ccCache.set(n, rule);
  return rule;
}

/** Integral of f over [a, b] by the Clenshaw-Curtis rule. */
export function integrateCC(f: (x: number) => number, a: number, b: number, n = CC_ORDER): number {
  const { nodes, weights } = clenshawCurtis(n);
  const half = (b - a) / 2;
  let sum = 0;
  for (let k = 0; k < nodes.length; k++) sum += weights[k]! * f(a + half * (1 + nodes[k]!));
  return sum * half;
}

/** Composite Clenshaw-Curtis over panels [edges[k], edges[k + 1]]. */
export function integratePanelsCC(f: (x: number) => number, edges: readonly number[], n = CC_ORDER): number {
  let sum = 0;
  for (let k = 0; k + 1 < edges.length; k++) if (edges[k + 1]! > edges[k]!) sum += integrateCC(f, edges[k]!, edges[k + 1]!, n);
  return sum;
}

/** Panels for a polar angle in [0, max] clustered around 0 on the scale `width` (doubling from width / 8). */
export function clusteredEdges(width: number, max: number): number[] {
  const edges = [0];
  for (let x = width / 8; x < max; x *= 2) edges.push(x);
  edges.push(max);
  return edges;
}

/** The half vector at polar angle theta and azimuth phi around +z. */
function halfVector(theta: number, phi: number): Vec3 {
  const s = Math.sin(theta);
  return [s * Math.cos(phi), s * Math.sin(phi), Math.cos(theta)];
}

/**
 * Integral over the hemisphere of a function of a half vector h: integrand(h) dω_h, with theta
 * panels clustered on the GGX width and a periodic trapezoid in phi (spectrally accurate for
 * smooth periodic integrands).
 */
export function integrateHalfVectors(integrand: (h: Vec3) => number, alpha: number, phiSteps = 256): number {
  let sum = 0;
  for (let k = 0; k < phiSteps; k++) {
    const phi = (2 * Math.PI * (k + 0.5)) / phiSteps;
    sum += integratePanelsCC((theta) => integrand(halfVector(theta, phi)) * Math.sin(theta), clusteredEdges(alpha, Math.PI / 2));
  }
  return (sum * 2 * Math.PI) / phiSteps;
}

/**
 * Directional albedo integral_l f(v, l) (n.l) dω_l around n = +z, over half vectors:
 * l = 2 (v.h) h - v, dω_l = 4 (v.h) dω_h (Walter, Marschner, Li, Torrance 2007, "Microfacet
 * Models for Refraction through Rough Surfaces", eq. 14). With h at (theta, phi) and
 * p = v_x cos phi + v_y sin phi, n.l = p sin 2 theta + v_z cos 2 theta, which is positive exactly
 * for theta < atan2(v_z, -p) / 2 (and v.h > 0 there), so each phi is integrated up to that
 * closed-form horizon and no panel straddles the cut.
 */
export function albedoByHalfVectors(f: (v: Vec3, l: Vec3) => number, v: Vec3, alpha: number, phiSteps = 256): number {
  if (!(v[2] > 0)) return 0;
  let sum = 0;
  for (let k = 0; k < phiSteps; k++) {
    const phi = (2 * Math.PI * (k + 0.5)) / phiSteps;
    const p = v[0] * Math.cos(phi) + v[1] * Math.sin(phi);
    const horizon = Math.atan2(v[2], -p) / 2;
    sum += integratePanelsCC(
      (theta) => {
        const h = halfVector(theta, phi);
        const VdotH = v[0] * h[0] + v[1] * h[1] + v[2] * h[2];
        const l: Vec3 = [2 * VdotH * h[0] - v[0], 2 * VdotH * h[1] - v[1], 2 * VdotH * h[2] - v[2]];
        if (!(l[2] > 0) || !(VdotH > 0)) return 0;
        return f(v, l) * l[2] * 4 * VdotH * Math.sin(theta);
      },
      clusteredEdges(Math.max(alpha, 1e-6), horizon),
    );
  }
  return (sum * 2 * Math.PI) / phiSteps;
}
