/**
 * Smith's auxiliary function for GGX.
 * Heitz 2014, "Understanding the Masking-Shadowing Function in Microfacet-Based BRDFs", eq. 72:
 * Lambda(w) = (-1 + sqrt(1 + a^2 tan^2 theta)) / 2, written with mu = cos theta as
 * (sqrt(a^2 + (1 - a^2) mu^2) / mu - 1) / 2, which needs no tangent.
 *
 * @param NdotX cosine of the direction with the normal, > 0
 * @param alpha GGX width, roughness^2
 */
export function Lambda_GGX(NdotX: number, alpha: number): number {
  const a2 = alpha * alpha;
  return (Math.sqrt(a2 + (1 - a2) * NdotX * NdotX) / NdotX - 1) / 2;
}
