import type { Vec3 } from '../vec3';
import { cross, dot, normalize } from '../vec3';
import { PI } from '../constants';
import { gaussLegendre } from './gaussLegendre';

/**
 * Directional reflectance R(v) = integral f_r(v, l) (n.l) dω_l of any BRDF, per channel: the
 * fraction of uniform white light a surface sends back toward v (1 = all of it; energy
 * conservation asks R <= 1). Deterministic quadrature over half vectors, dω_l = 4 (v.h) dω_h
 * (Walter et al. 2007, eq. 14), so a sharp specular lobe is resolved: theta_h on Gauss panels
 * that double from width / 8, phi by the periodic trapezoid rule, and for each phi the horizon
 * (n.l = 0) located by bisection so that no panel straddles the cut.
 *
 * @param brdf f_r(v, l) for a direction l to the light (same frame as n and v), per channel
 * @param width the lobe's angular scale in radians (alpha for GGX-like lobes)
 */
export function directionalReflectance(brdf: (l: Vec3) => Vec3, n: Vec3, v: Vec3, width: number, phiSteps = 128, nodes = 16): Vec3 {
  const frame = tangentFrame(n);
  const vLocal: Vec3 = [dot(v, frame[0]), dot(v, frame[1]), dot(v, frame[2])];
  if (!(vLocal[2] > 0)) return [0, 0, 0];
  const toWorld = (a: Vec3): Vec3 => [
    a[0] * frame[0][0] + a[1] * frame[1][0] + a[2] * frame[2][0],
    a[0] * frame[0][1] + a[1] * frame[1][1] + a[2] * frame[2][1],
    a[0] * frame[0][2] + a[1] * frame[1][2] + a[2] * frame[2][2],
  ];
  const reflect = (h: Vec3): Vec3 => {
    const k = 2 * dot(vLocal, h);
    return [k * h[0] - vLocal[0], k * h[1] - vLocal[1], k * h[2] - vLocal[2]];
  };
  const { nodes: x, weights: w } = gaussLegendre(nodes);
  const sum: [number, number, number] = [0, 0, 0];
  for (let k = 0; k < phiSteps; k++) {
    const phi = (2 * PI * (k + 0.5)) / phiSteps;
    const half = (theta: number): Vec3 => [Math.sin(theta) * Math.cos(phi), Math.sin(theta) * Math.sin(phi), Math.cos(theta)];
    const horizon = bisect((theta) => reflect(half(theta))[2], 0, PI / 2);
    for (const [a, b] of panels(width, horizon)) {
      const hw = (b - a) / 2;
      for (let i = 0; i < nodes; i++) {
        const theta = a + hw * (1 + x[i]!);
        const h = half(theta);
        const VdotH = dot(vLocal, h);
        const l = reflect(h);
        if (!(VdotH > 0) || !(l[2] > 0)) continue;
        const f = brdf(toWorld(l));
        const weight = hw * w[i]! * l[2] * 4 * VdotH * Math.sin(theta);
        sum[0] += f[0] * weight;
        sum[1] += f[1] * weight;
        sum[2] += f[2] * weight;
      }
    }
  }
  const scale = (2 * PI) / phiSteps;
  return [sum[0] * scale, sum[1] * scale, sum[2] * scale];
}

/** An orthonormal frame whose third axis is n (Frisvad-style choice of the first tangent). */
function tangentFrame(nIn: Vec3): [Vec3, Vec3, Vec3] {
  const n = normalize(nIn) ?? [0, 0, 1];
  const t = normalize(Math.abs(n[2]) < 0.9 ? cross([0, 0, 1], n) : cross([1, 0, 0], n)) ?? [1, 0, 0];
  return [t, cross(n, t), n];
}

/** Gauss panels on [0, max] that double from width / 8 (clustered where the lobe is). */
function panels(width: number, max: number): [number, number][] {
  const out: [number, number][] = [];
  let a = 0;
  for (let b = Math.max(width, 1e-6) / 8; b < max; b *= 2) {
    out.push([a, b]);
    a = b;
  }
  out.push([a, max]);
  return out;
}

/** The root of g on [a, b] where g(a) > 0 >= g(b), to machine precision. */
function bisect(g: (x: number) => number, a: number, b: number): number {
  for (let i = 0; i < 60; i++) {
    const m = (a + b) / 2;
    if (g(m) > 0) a = m;
    else b = m;
  }
  return a;
}
