import { G1_Smith } from './G1_Smith';

/**
 * Separable Smith masking-shadowing G(v, l) = G1(v) G1(l).
 * Heitz 2014, "Understanding the Masking-Shadowing Function in Microfacet-Based BRDFs", eq. 98.
 */
export function G_SmithSeparable(NdotV: number, NdotL: number, alpha: number): number {
  return G1_Smith(NdotV, alpha) * G1_Smith(NdotL, alpha);
}

/**
 * Visibility V = G / (4 n.v n.l) for separable Smith, cosines cancelled analytically:
 * G1(mu) / (2 mu) = 1 / (mu + sqrt(a^2 + (1 - a^2) mu^2)), so
 * V = 1 / ((n.v + sqrt(a^2 + (1 - a^2) n.v^2)) (n.l + sqrt(a^2 + (1 - a^2) n.l^2))).
 */
export function V_SmithSeparable(NdotV: number, NdotL: number, alpha: number): number {
  const a2 = alpha * alpha;
  const gv = NdotV + Math.sqrt(a2 + (1 - a2) * NdotV * NdotV);
  const gl = NdotL + Math.sqrt(a2 + (1 - a2) * NdotL * NdotL);
  return 1 / (gv * gl);
}
