/**
 * Smith masking function for GGX, G1 = 1 / (1 + Lambda).
 * Heitz 2014, "Understanding the Masking-Shadowing Function in Microfacet-Based BRDFs", eq. 43
 * with Lambda from eq. 72; closed form 2 mu / (mu + sqrt(a^2 + (1 - a^2) mu^2)).
 *
 * @param NdotX cosine of the direction with the normal, >= 0
 * @param alpha GGX width, roughness^2
 */
export function G1_Smith(NdotX: number, alpha: number): number {
  const a2 = alpha * alpha;
  return (2 * NdotX) / (NdotX + Math.sqrt(a2 + (1 - a2) * NdotX * NdotX));
}
