// The geometry model's G and V, chosen by BRDF_GEOMETRY. Twin of src/brdf/geometry.ts
// (G_BY_MODEL, V_BY_MODEL). Every model is compiled in; the define picks one.
#include "brdf/G_SchlickGGX.glsl"
#include "brdf/G_SmithSeparable.glsl"
#include "brdf/V_SmithGGXCorrelated.glsl"

#ifndef BRDF_GEOMETRY
#error "BRDF_GEOMETRY is not defined: build with variantDefines() (src/gl/material/variants.ts)"
#endif

// #region G_byModel
float G_byModel(float NdotV, float NdotL, float alpha) {
#if BRDF_GEOMETRY == GEOMETRY_SCHLICK_GGX
  return G_SchlickGGX(NdotV, NdotL, alpha);
#elif BRDF_GEOMETRY == GEOMETRY_SMITH_SEPARABLE
  return G_SmithSeparable(NdotV, NdotL, alpha);
#else
  return G_SmithHeightCorrelated(NdotV, NdotL, alpha);
#endif
}

float V_byModel(float NdotV, float NdotL, float alpha) {
#if BRDF_GEOMETRY == GEOMETRY_SCHLICK_GGX
  return V_SchlickGGX(NdotV, NdotL, alpha);
#elif BRDF_GEOMETRY == GEOMETRY_SMITH_SEPARABLE
  return V_SmithSeparable(NdotV, NdotL, alpha);
#else
  return V_SmithGGXCorrelated(NdotV, NdotL, alpha);
#endif
}
// #endregion G_byModel
