// The lessons' term switches: BRDF_TERM_* = 0 replaces a term by its neutral factor (D, G, F -> 1,
// F also leaves the diffuse weight 1 - F = 1; the diffuse or specular lobe -> 0), so a lesson can
// show what each term contributes. Filament style: the neutral factors first, then the dispatch
// that applies the switches to the reference's terms (brdf/evaluateBrdf.glsl). Every switch
// defaults to 1, the reference.
#include "brdf/evaluateBrdf.glsl"

#ifndef BRDF_TERM_D
#error "variant defines missing: build with variantDefines() (src/gl/material/variants.ts)"
#endif

// #region neutralTerms
// G = 1 in V = G / (4 n.v n.l).
float V_neutral(float NdotV, float NdotL) {
  return 1.0 / (4.0 * NdotV * NdotL);
}
// #endregion neutralTerms

// #region dispatch
// D, G and F of t after the switches; returns the F that the diffuse weight 1 - F uses.
vec3 lessonTerms(inout BrdfTerms t) {
  vec3 diffuseF = t.F;
#if !BRDF_TERM_D
  t.D = 1.0;
#endif
#if !BRDF_TERM_G
  t.G = 1.0;
  t.V = V_neutral(t.NdotV, t.NdotL);
#endif
#if !BRDF_TERM_F
  t.F = vec3(1.0);
  diffuseF = vec3(0.0);
#endif
  return diffuseF;
}

// The lobes of t after the switches.
void lessonLobes(inout BrdfTerms t) {
#if !BRDF_TERM_SPECULAR
  t.specular = vec3(0.0);
#endif
#if !BRDF_TERM_DIFFUSE
  t.diffuse = vec3(0.0);
#endif
}
// #endregion dispatch
