import type { Model } from '../models';
import type { Vec3 } from '../vec3';
import { dot } from '../vec3';
import {
  DOMINANT_DIRECTION_BRACKET,
  DOMINANT_DIRECTION_MIN_VIEW_ANGLE,
  DOMINANT_DIRECTION_ORDER,
  DOMINANT_DIRECTION_SCAN,
  DOMINANT_DIRECTION_STEPS,
  TABLE_MIN_NDOTV,
} from '../constants';
import { D_GGX } from '../D_GGX';
import { alphaFromRoughness } from '../roughness';
import { clippedRulePoints } from './splitSum';
import { goldenSectionMax } from './goldenSection';

/**
 * Where the split sum should read its prefiltered map. The prefilter convolves the environment
 * with the lobe of a surface seen head-on, K_d(l) ~ D(h) / 4 (d.l)+, h = normalize(d + l)
 * (shaders/ibl/prefilter.glsl); the true lobe w(l) = f(v, l) (n.l) / E(v) leans toward the normal
 * and is cut by the horizon as the view grazes. Engines read along mix(R, n, t) with a fixed
 * t: Filament and three.js t = alpha^2 (Filament, getSpecularDominantDirection), Frostbite a fit
 * in roughness alone (Lagarde and de Rousiers 2014, "Moving Frostbite to PBR", sec. 4.9.3).
 *
 * Here t is the one that brings K_d closest to w in L2, per n.v and roughness: by
 * Cauchy-Schwarz, |integral L (w - K_d)| <= |L| |w - K_d|, so it is the direction with the
 * smallest worst-case error over environments of a given L2 norm. |K_d|^2 does not depend on d
 * (the kernel only turns), so minimising |w - K_d|^2 is maximising the correlation
 *   C(t) = integral K_d(t)(l) w(l) dl,
 * estimated with splitSumClipped's rule at DOMINANT_DIRECTION_ORDER (the points l_k and weights
 * of the true lobe, F = 1) and maximised over t by a scan of [0, searchBracket], then
 * golden-section search around its best point (maximiseScanThenGolden). t grows from ~0 for a
 * smooth surface to 1 at roughness 1, and with the view angle at a given roughness
 * (tests/unit/brdf/exact.test.ts). Twin of dominantDirectionMix in
 * shaders/brdf/integrate/dominantDirection.glsl.
 */
export function dominantDirectionMix(NdotV: number, roughness: number, model?: Model): number {
  const mu = Math.min(Math.cos(DOMINANT_DIRECTION_MIN_VIEW_ANGLE), Math.max(NdotV, TABLE_MIN_NDOTV));
  const alpha = alphaFromRoughness(roughness);
  const lobe = trueLobePoints(mu, alpha, model);
  const C = (t: number) => kernelCorrelation(mu, alpha, t, lobe);
  return maximiseScanThenGolden(C, searchBracket(mu, lobe));
}

/**
 * The upper end of the search for t: DOMINANT_DIRECTION_BRACKET times the t that points at the
 * lobe's centroid (its mean direction, sum_k w_k l_k). The L2 optimum lies between the mirror
 * (t = 0) and the centroid (the kernel, symmetric about d, must also cover the lobe's near side),
 * and scaling the scan to it keeps a narrow lobe's peak resolved: at low roughness the peak in t
 * is far narrower than the steps of a scan of [0, 1], which would land on bumps that far-out
 * points of the lobe put in C's tail.
 */
export function searchBracket(mu: number, lobe: readonly (readonly [Vec3, number])[]): number {
  let mx = 0;
  let mz = 0;
  for (const [l, w] of lobe) {
    mx += w * l[0];
    mz += w * l[2];
  }
  // normalize(mix(R, n, t)) parallel to (mx, mz), R = (-sin, 0, n.v): t = a / (a + mx).
  const a = -Math.sqrt(1 - mu * mu) * mz - mu * mx;
  const tCentroid = a + mx !== 0 ? a / (a + mx) : 0;
  return Math.min(1, Math.max(0, DOMINANT_DIRECTION_BRACKET * tCentroid));
}

/** (l, weight) of splitSumClipped's rule for the lobe of v = (sin, 0, n.v), F = 1, visible points only. */
export function trueLobePoints(mu: number, alpha: number, model?: Model): [Vec3, number][] {
  const points: [Vec3, number][] = [];
  for (const p of clippedRulePoints(mu, alpha, DOMINANT_DIRECTION_ORDER, model)) if (p.w > 0) points.push([p.l, p.w]);
  return points;
}

/**
 * C(t) up to a constant factor: sum_k w_k D(h_k) (d.l_k)+, d = normalize(mix(R, n, t)),
 * R = (-sin, 0, n.v), h_k = normalize(d + l_k). sin^2(d, h) = |d - l|^2 / 4 is taken from the
 * difference: 1 - cos would cancel to nothing in fp32 (the GLSL twin) at roughness 0.01.
 */
export function kernelCorrelation(mu: number, alpha: number, t: number, lobe: readonly (readonly [Vec3, number])[]): number {
  const dx = -Math.sqrt(1 - mu * mu) * (1 - t);
  const dz = mu * (1 - t) + t;
  const len = Math.hypot(dx, dz);
  const d: Vec3 = [dx / len, 0, dz / len];
  let c = 0;
  for (const [l, w] of lobe) {
    const dl = dot(d, l);
    if (dl <= 0) continue;
    const ex = d[0] - l[0],
      ey = -l[1],
      ez = d[2] - l[2];
    const sin2 = (ex * ex + ey * ey + ez * ez) / 4;
    c += w * D_GGX(Math.sqrt(1 - sin2), sin2, alpha) * dl;
  }
  return c;
}

/**
 * argmax of f on [0, hi]: the best of DOMINANT_DIRECTION_SCAN + 1 equally spaced points, then
 * golden-section search on the two intervals around it.
 */
export function maximiseScanThenGolden(f: (x: number) => number, hi: number): number {
  const n = DOMINANT_DIRECTION_SCAN;
  let best = 0;
  let fBest = -Infinity;
  for (let k = 0; k <= n; k++) {
    const fk = f((hi * k) / n);
    if (fk > fBest) [best, fBest] = [k, fk];
  }
  return goldenSectionMax(f, (hi * Math.max(0, best - 1)) / n, (hi * Math.min(n, best + 1)) / n, DOMINANT_DIRECTION_STEPS);
}
