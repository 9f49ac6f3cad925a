/**
 * The quadrature rules of the playground's checks (src/gl/playground/checks.ts): fixed node sets
 * whose integrand values the GPU evaluates in one batch (the reader's D or BRDF at each node),
 * summed here in float64. Deterministic, so a check gives the same number every run.
 *
 * Frame: n = +z, v in the xz-plane, v = (sin theta_v, 0, cos theta_v).
 * Accuracy (tests/unit/playground/checks-quadrature.test.ts, against the exact 1 of a
 * normalised GGX and against the TS reference splitSum), for roughness 0.1..1 and n.v 0.1..1:
 * NDF_QUADRATURE_ERROR_BOUND for the NDF and weak-furnace rules, ALBEDO_QUADRATURE_ERROR_BOUND
 * for the albedo rule (measured: 2e-9, 1.1e-7 and 1.1e-5). The check tolerances build on these.
 */
import { gaussLegendre } from '../../brdf/integrate/gaussLegendre';
import { PI } from '../../brdf/constants';
import type { Vec3 } from '../../brdf/vec3';

/** Largest error of the NDF and weak-furnace rules on a GGX D (measured 1.1e-7, the weak furnace near its kink; see the unit test). */
export const NDF_QUADRATURE_ERROR_BOUND = 1e-6;
/** Largest error of the albedo rule on the reference BRDF (measured 1.1e-5, see the unit test). */
export const ALBEDO_QUADRATURE_ERROR_BOUND = 2e-5;
/**
 * How far above 1 a measured albedo may be and still count as conserving energy: 50x
 * ALBEDO_QUADRATURE_ERROR_BOUND, with fp32 evaluation's ~1e-6 (the reasoning is in checks.ts).
 * The white-furnace check and the playground's energy-gain overlay both use it.
 */
export const FURNACE_TOLERANCE = 1e-3;

/** One node of a 1D rule: abscissa and weight. */
export interface Node1D {
  x: number;
  w: number;
}

/** Gauss-Legendre of `order` points on each panel [edges[k], edges[k + 1]] (edges ascending). */
export function panelRule(edges: readonly number[], order: number): Node1D[] {
  const { nodes, weights } = gaussLegendre(order);
  const out: Node1D[] = [];
  for (let k = 0; k + 1 < edges.length; k++) {
    const a = edges[k]!;
    const b = edges[k + 1]!;
    if (!(b > a)) continue;
    const half = (b - a) / 2;
    for (let i = 0; i < order; i++) out.push({ x: a + half * (1 + nodes[i]!), w: half * weights[i]! });
  }
  return out;
}

// ---------------------------------------------------------------------------------------------
// NDF rules: 1D in mu = n.h (an isotropic D depends on theta_h alone)

const NDF_ORDER = 16;
/** Panels in u = 1 - mu at decades 1e-10 .. 1: a GGX lobe of any width sits inside some decade. */
const NDF_DECADES = 10;

/**
 * Nodes in mu = n.h on [0, 1], panels geometric in 1 - mu (decades), plus breakpoints where an
 * integrand has a kink. A GGX D is rational in u = 1 - mu with its pole at u ~ -alpha^2 / 2: on a
 * decade [u, 10 u] the pole lies at least 1.2 half-widths from the panel's centre, so 16 Gauss
 * points converge like 1.9^-32 ~ 1e-9 at worst (Trefethen 2008, "Is Gauss quadrature better than
 * Clenshaw-Curtis?", thm. 4.5), and much faster on the decade that holds the lobe.
 */
export function ndfRule(breakpoints: readonly number[] = []): Node1D[] {
  const edges = [0, 1];
  for (let k = 1; k <= NDF_DECADES; k++) edges.push(1 - 10 ** -k);
  for (const b of breakpoints) if (b > 0 && b < 1) edges.push(b);
  edges.sort((a, b) => a - b);
  return panelRule(edges, NDF_ORDER);
}

/** |n x h|^2 = 1 - mu^2 written without cancellation near mu = 1. */
export function sinSquared(mu: number): number {
  return (1 - mu) * (1 + mu);
}

/**
 * The projected-area normalisation of an NDF: integral D(h) (n.h) dω_h = 2 pi integral_0^1 D(mu) mu dmu
 * (Walter et al. 2007, eq. 4). Returns the weight of D at each node of `rule`.
 */
export function ndfNormalisationWeights(rule: readonly Node1D[]): number[] {
  return rule.map(({ x, w }) => 2 * PI * x * w);
}

/**
 * The weak white furnace (Heitz 2014, "Understanding the Masking-Shadowing Function", eq. 18):
 * integral G1(v) max(0, v.h) D(h) dω_h / (n.v) = 1 for every v when D is normalised and G1 is
 * Smith's for that D. For an isotropic D the phi integral is closed-form: over the arc where
 * v.h > 0, phi in [-phiMax, phiMax], cos phiMax = -mu_v mu / (sin_v sin_h), it is
 * 2 (sin_v sin_h sin phiMax + mu_v mu phiMax). Its kink, where phiMax reaches pi
 * (mu = sin_v), is a breakpoint of the rule. Returns the rule and the weights without G1 / n.v.
 */
export function weakFurnaceRule(NdotV: number): { rule: Node1D[]; weights: number[] } {
  const sinV = Math.sqrt(sinSquared(NdotV));
  const rule = ndfRule([sinV]);
  const weights = rule.map(({ x: mu, w }) => {
    const sinH = Math.sqrt(sinSquared(mu));
    const c = sinV * sinH > 0 ? (-NdotV * mu) / (sinV * sinH) : -1;
    const phiMax = Math.acos(Math.min(1, Math.max(-1, c)));
    return w * 2 * (sinV * sinH * Math.sin(phiMax) + NdotV * mu * phiMax);
  });
  return { rule, weights };
}

// ---------------------------------------------------------------------------------------------
// The directional-albedo rule: 2D over half vectors

const ALBEDO_THETA_ORDER = 8;
const ALBEDO_PHI_ORDER = 8;
/** phi panels on [0, pi]; split where the horizon moves fastest (phi = pi / 2 at grazing). */
const ALBEDO_PHI_EDGES = [0, PI / 4, (3 * PI) / 8, PI / 2, (5 * PI) / 8, (3 * PI) / 4, PI];

/** One direction to the light and the weight of f(v, l) there. */
export interface AlbedoNode {
  l: Vec3;
  w: number;
}

/**
 * Directional albedo E(v) = integral f(v, l) (n.l) dω_l as a weighted sum of f at directions l.
 * Over half vectors, dω_l = 4 (v.h) dω_h (Walter et al. 2007, eq. 14), so a sharp specular lobe
 * around h = n is resolved by theta_h panels that double from width / 8. For each phi the
 * horizon n.l = 0 is at tan 2 theta = -n.v / (sin theta_v cos phi) (closed form, as in
 * src/brdf/integrate/splitSum.ts), so no panel straddles it and f (n.l) vanishes at the end of the
 * last one. phi on [0, pi], doubled: an isotropic BRDF is even in phi with v in the xz-plane.
 *
 * @param width the lobe's angular scale (alpha of a GGX lobe; the panels start at width / 8)
 */
export function albedoRule(NdotV: number, width: number): AlbedoNode[] {
  const mu = NdotV;
  const sinV = Math.sqrt(sinSquared(mu));
  const v: Vec3 = [sinV, 0, mu];
  const out: AlbedoNode[] = [];
  for (const { x: phi, w: wPhi } of panelRule(ALBEDO_PHI_EDGES, ALBEDO_PHI_ORDER)) {
    const cosPhi = Math.cos(phi);
    const sinPhi = Math.sin(phi);
    const thetaMax = (PI - Math.atan2(mu, sinV * cosPhi)) / 2;
    for (const { x: theta, w: wTheta } of panelRule(doublingEdges(width, thetaMax), ALBEDO_THETA_ORDER)) {
      const sinH = Math.sin(theta);
      const h: Vec3 = [sinH * cosPhi, sinH * sinPhi, Math.cos(theta)];
      const VdotH = v[0] * h[0] + v[2] * h[2];
      const l: Vec3 = [2 * VdotH * h[0] - v[0], 2 * VdotH * h[1], 2 * VdotH * h[2] - v[2]];
      if (!(l[2] > 0) || !(VdotH > 0)) continue;
      out.push({ l, w: 2 * wPhi * wTheta * sinH * 4 * VdotH * l[2] });
    }
  }
  return out;
}

/** The view direction of albedoRule for n.v = mu. */
export function viewDirection(NdotV: number): Vec3 {
  return [Math.sqrt(sinSquared(NdotV)), 0, NdotV];
}

/** Panel edges on [0, max] that double from width / 8. */
function doublingEdges(width: number, max: number): number[] {
  const edges = [0];
  for (let b = Math.max(width, 1e-4) / 8; b < max; b *= 2) edges.push(b);
  edges.push(max);
  return edges;
}

/** Sum of values[k] * weights[k] in float64. */
export function weightedSum(values: ArrayLike<number>, weights: ArrayLike<number>): number {
  let s = 0;
  for (let k = 0; k < weights.length; k++) s += values[k]! * weights[k]!;
  return s;
}
