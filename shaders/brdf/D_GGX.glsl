// GGX / Trowbridge-Reitz normal distribution function. Twin of src/brdf/D_GGX.ts.
// Walter, Marschner, Li, Torrance 2007, "Microfacet Models for Refraction through Rough
// Surfaces", eq. 33: D = a^2 / (pi ((n.h)^2 (a^2 - 1) + 1)^2).
// Lagrange form (Filament, shaders/src/brdf.fs, D_GGX): with NxH2 = |n x h|^2 (from a cross
// product, not 1 - (n.h)^2, which cancels near the peak), the denominator is
// NxH2 + (n.h)^2 a^2 and D = (a / (NxH2 + (n.h a)^2))^2 / pi.
#include "brdf/precision.glsl"

// #region D_GGX
float D_GGX(float NdotH, float NxH2, float alpha) {
  if (NdotH <= 0.0) return 0.0;
  float a = NdotH * alpha;
  float k = alpha / (NxH2 + a * a);
  return saturateMediump(k * k * INV_PI);
}
// #endregion D_GGX
