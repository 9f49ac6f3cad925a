// Kulla and Conty 2017, "Revisiting Physically Based Shading at Imageworks" (SIGGRAPH course
// notes), sec. "Multiple scattering". Twin of src/brdf/multiScatter.ts.
//   f_ms = (1 - E(v)) (1 - E(l)) / (pi (1 - E_avg)),  F_ms = F_avg^2 E_avg / (1 - F_avg (1 - E_avg)).
// Precision: at low roughness 1 - E is tiny, below what an fp32 E can resolve near 1 (its
// spacing there is 6e-8), so f_ms takes the losses 1 - E(v), 1 - E(l), 1 - E_avg, which the
// energy texture stores separately (from float64), as its TS twin takes them.
#include "brdf/F_Schlick.glsl"

// #region f_ms_KullaConty
float f_ms_KullaConty(float lossV, float lossL, float lossAvg) {
  return lossAvg > 0.0 ? lossV * lossL * INV_PI / lossAvg : 0.0;
}

// F_avg is Schlick's hemispherical average for both Fresnel models (as in TS).
vec3 F_ms_KullaConty(vec3 F0, float Eavg) {
  vec3 Favg = F_avg_Schlick(F0);
  return Favg * Favg * Eavg / (1.0 - Favg * (1.0 - Eavg));
}
// #endregion f_ms_KullaConty
