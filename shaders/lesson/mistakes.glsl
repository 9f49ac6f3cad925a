// The lessons' BRDF mistakes (lesson 11, "Common mistakes"), Filament style
// (shaders/src/surface_brdf.fs): each wrong formula written out first, beside the reference it
// replaces (brdf/evaluateBrdf.glsl, brdf/roughness.glsl), then a dispatch block that picks one by
// its define. MISTAKE_* = 0 (the default variant) picks the reference.
#include "brdf/evaluateBrdf.glsl"

#ifndef MISTAKE_LINEAR_ROUGHNESS
#error "variant defines missing: build with variantDefines() (src/gl/material/variants.ts)"
#endif

// #region mistakes
// Mistake: the perceptual roughness fed to D and G as if it were alpha.
float alphaLinearRoughness(float roughness) {
  return max(roughness, MIN_ROUGHNESS_FOR_PRECISION);
}

// Mistake: dielectrics given F0 = 0 (no specular at all) instead of 0.04.
vec3 specularF0ZeroDielectric(Material m) {
  float metallic = clamp(m.metallic, 0.0, 1.0);
  return m.albedo * metallic;
}

// Mistake: reflectance without its angle dependence, F = F0 everywhere.
vec3 fresnelConstant(float VdotH, vec3 F0) {
  return F0;
}
// #endregion mistakes

// #region dispatch
float lessonAlpha(float roughness) {
#if MISTAKE_LINEAR_ROUGHNESS
  return alphaLinearRoughness(roughness);
#else
  return alphaFromRoughness(roughness);
#endif
}

vec3 lessonSpecularF0(Material m) {
#if MISTAKE_ZERO_F0
  return specularF0ZeroDielectric(m);
#else
  return specularF0(m);
#endif
}

vec3 lessonFresnel(float VdotH, vec3 F0) {
#if MISTAKE_NO_FRESNEL
  return fresnelConstant(VdotH, F0);
#else
  return fresnel(VdotH, F0);
#endif
}
// #endregion dispatch
