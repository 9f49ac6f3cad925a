/** Shared test helpers: seeded directions, an independent path tracer's GGX, and integrators. */
import type { Vec3 } from '../../src/brdf/index';
import { directionalReflectance, gaussLegendre, mulberry32 } from '../../src/brdf/index';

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

export function seeded(seed: number): () => number {
  return mulberry32(seed);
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

/** Composite Gauss over panels: sum of f at nodes times weights. */
export function gaussPanels(f: (x: number) => number, edges: number[], n = 24): number {
  const { nodes, weights } = gaussLegendre(n);
  let sum = 0;
  for (let k = 0; k + 1 < edges.length; k++) {
    const a = edges[k]!, b = edges[k + 1]!;
    const half = (b - a) / 2;
    for (let i = 0; i < n; i++) sum += half * weights[i]! * f(a + half * (1 + nodes[i]!));
  }
  return sum;
}

/** Panels for a polar angle in [0, max] clustered around 0 on the scale `width`. */
export function clusteredEdges(width: number, max: number): number[] {
  const edges = [0];
  for (let x = width / 8; x < max; x *= 2) edges.push(x);
  edges.push(max);
  return edges;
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
    sum += gaussPanels((theta) => integrand(dir(Math.cos(theta), phi)) * Math.sin(theta), clusteredEdges(alpha, Math.PI / 2));
  }
  return (sum * 2 * Math.PI) / phiSteps;
}

/**
 * Specular albedo by brute-force integration of a BRDF over l (src/brdf's directionalReflectance:
 * half vectors, horizon by bisection), a different method from the split-sum quadrature.
 */
export function albedoByHalfVectors(f: (v: Vec3, l: Vec3) => number, v: Vec3, alpha: number, phiSteps = 256): number {
  return directionalReflectance((l) => [f(v, l), 0, 0], N, v, alpha, phiSteps, 24)[0];
}
