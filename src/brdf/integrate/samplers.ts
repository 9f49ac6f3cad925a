import type { Vec3 } from '../vec3';
import { cross, dot, normalize } from '../vec3';
import { PI, INV_PI } from '../constants';
import { D_GGX } from '../D_GGX';
import { G1_Smith } from '../G1_Smith';

/**
 * Direction samplers on the hemisphere around n = +z, each with its pdf (per solid angle).
 * `u` is a point in [0, 1)^2 (Hammersley or random). sampleCosineHemisphere, sampleGGX_NDF and
 * sampleGGX_VNDF are twins of shaders/brdf/integrate/samplers.glsl.
 */
export type Sample2 = readonly [number, number];

/** Uniform over the hemisphere: z = u1, pdf = 1 / (2 pi) (Pharr et al., pbrt 4th ed., sec. A.5.2). */
export function sampleUniformHemisphere(u: Sample2): Vec3 {
  const z = u[0];
  const r = Math.sqrt(Math.max(0, 1 - z * z));
  const phi = 2 * PI * u[1];
  return [r * Math.cos(phi), r * Math.sin(phi), z];
}
export function pdfUniformHemisphere(): number {
  return 1 / (2 * PI);
}

/** Cosine-weighted (Malley's method): pdf = cos(theta) / pi (pbrt 4th ed., sec. A.5.3). */
export function sampleCosineHemisphere(u: Sample2): Vec3 {
  const r = Math.sqrt(u[0]);
  const phi = 2 * PI * u[1];
  return [r * Math.cos(phi), r * Math.sin(phi), Math.sqrt(Math.max(0, 1 - u[0]))];
}
export function pdfCosineHemisphere(w: Vec3): number {
  return Math.max(0, w[2]) * INV_PI;
}

/**
 * GGX NDF sampling of the half vector: cos^2 theta = (1 - u1) / (1 + (a^2 - 1) u1).
 * Walter et al. 2007, "Microfacet Models for Refraction through Rough Surfaces", eq. 35-36;
 * pdf of h = D(h) (n.h).
 */
export function sampleGGX_NDF(u: Sample2, alpha: number): Vec3 {
  const a2 = alpha * alpha;
  const cos2 = (1 - u[0]) / (1 + (a2 - 1) * u[0]);
  const cosTheta = Math.sqrt(cos2);
  const sinTheta = Math.sqrt(Math.max(0, 1 - cos2));
  const phi = 2 * PI * u[1];
  return [sinTheta * Math.cos(phi), sinTheta * Math.sin(phi), cosTheta];
}
export function pdfGGX_NDF(h: Vec3, alpha: number): number {
  return D_GGX(h[2], h[0] * h[0] + h[1] * h[1], alpha) * Math.max(0, h[2]);
}

/**
 * GGX visible-normal sampling. Heitz 2018, "Sampling the GGX Distribution of Visible Normals",
 * JCGT 7(4), listing 1 (isotropic alpha). v is the view direction in the local frame (n = +z).
 * pdf of h = G1(v) max(0, v.h) D(h) / (n.v) (ibid., eq. 3).
 */
export function sampleGGX_VNDF(v: Vec3, u: Sample2, alpha: number): Vec3 {
  const vh = normalize([alpha * v[0], alpha * v[1], v[2]]) ?? [0, 0, 1];
  const lensq = vh[0] * vh[0] + vh[1] * vh[1];
  // v parallel to n: any tangent will do (the frame is otherwise undefined).
  const t1: Vec3 = lensq > 0 ? [-vh[1] / Math.sqrt(lensq), vh[0] / Math.sqrt(lensq), 0] : [1, 0, 0];
  const t2 = cross(vh, t1);
  const r = Math.sqrt(u[0]);
  const phi = 2 * PI * u[1];
  const p1 = r * Math.cos(phi);
  const s = 0.5 * (1 + vh[2]);
  const p2 = (1 - s) * Math.sqrt(Math.max(0, 1 - p1 * p1)) + s * r * Math.sin(phi);
  const p3 = Math.sqrt(Math.max(0, 1 - p1 * p1 - p2 * p2));
  const nh: Vec3 = [p1 * t1[0] + p2 * t2[0] + p3 * vh[0], p1 * t1[1] + p2 * t2[1] + p3 * vh[1], p1 * t1[2] + p2 * t2[2] + p3 * vh[2]];
  return normalize([alpha * nh[0], alpha * nh[1], Math.max(0, nh[2])]) ?? [0, 0, 1];
}
export function pdfGGX_VNDF(v: Vec3, h: Vec3, alpha: number): number {
  if (v[2] <= 0) return 0;
  const D = D_GGX(h[2], h[0] * h[0] + h[1] * h[1], alpha);
  return (G1_Smith(v[2], alpha) * Math.max(0, dot(v, h)) * D) / v[2];
}
