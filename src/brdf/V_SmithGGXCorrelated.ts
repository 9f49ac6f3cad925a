import { Lambda_GGX } from './Lambda_GGX';

/**
 * Height-correlated Smith masking-shadowing G(v, l) = 1 / (1 + Lambda(v) + Lambda(l)).
 * Heitz 2014, "Understanding the Masking-Shadowing Function in Microfacet-Based BRDFs", eq. 99.
 */
export function G_SmithHeightCorrelated(NdotV: number, NdotL: number, alpha: number): number {
  return 1 / (1 + Lambda_GGX(NdotV, alpha) + Lambda_GGX(NdotL, alpha));
}

/**
 * Height-correlated Smith visibility V = G / (4 n.v n.l) in its stable form
 * (Heitz 2014 eq. 99 rearranged; Lagarde and de Rousiers 2014, "Moving Frostbite to PBR", eq. 3;
 * Filament V_SmithGGXCorrelated):
 * V = 0.5 / (n.l sqrt(n.v^2 (1 - a^2) + a^2) + n.v sqrt(n.l^2 (1 - a^2) + a^2)).
 */
export function V_SmithGGXCorrelated(NdotV: number, NdotL: number, alpha: number): number {
  const a2 = alpha * alpha;
  const lambdaV = NdotL * Math.sqrt(NdotV * NdotV * (1 - a2) + a2);
  const lambdaL = NdotV * Math.sqrt(NdotL * NdotL * (1 - a2) + a2);
  return 0.5 / (lambdaV + lambdaL);
}
