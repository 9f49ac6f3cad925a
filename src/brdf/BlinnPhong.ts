/**
 * The classic, unnormalised Blinn-Phong highlight (n.h)^s, as legacy fixed-function lighting
 * used it: Blinn 1977, "Models of Light Reflection for Computer Synthesized Pictures", eq. 2
 * (the H-vector form of Phong 1975). Used as a specular "BRDF" it is not normalised: its
 * reflected energy depends on s and can exceed 1, which lesson 2 measures.
 */
export function BlinnPhong(NdotH: number, shininess: number): number {
  return NdotH > 0 ? Math.pow(NdotH, shininess) : 0;
}

/**
 * Blinn-Phong exponent that matches a microfacet width: s = 2 / alpha^2 - 2
 * (Walter, Marschner, Li, Torrance 2007, "Microfacet Models for Refraction through Rough
 * Surfaces", sec. 5.2, the Phong-Beckmann correspondence), clamped at 0.
 */
export function shininessFromRoughness(roughness: number): number {
  const alpha = roughness * roughness;
  return Math.max(0, 2 / (alpha * alpha) - 2);
}
