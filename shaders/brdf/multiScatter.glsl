// Kulla and Conty 2017, "Revisiting Physically Based Shading at Imageworks" (SIGGRAPH course
// notes), sec. "Multiple scattering". Twin of src/brdf/multiScatter.ts.
//   f_ms = (1 - E(v)) (1 - E(l)) / (pi (1 - E_avg)),  F_ms = F_avg^2 E_avg / (1 - F_avg (1 - E_avg)).
// Precision: at low roughness 1 - E is 1e-8 .. 1e-4, below what an fp32 E can resolve near 1
// (its spacing there is 6e-8), so evaluateBrdf feeds f_ms the losses 1 - E(v), 1 - E(l), which
// the energy texture stores separately (from float64): f_ms_KullaConty_loss. TS passes E(v),
// E(l) and the loss 1 - E_avg; f_ms_KullaConty(Ev, El, EavgLost) is that signature.
#include "brdf/F_Schlick.glsl"

// #region f_ms_KullaConty
float f_ms_KullaConty_loss(float lossV, float lossL, float lossAvg) {
  return lossAvg > 0.0 ? lossV * lossL * INV_PI / lossAvg : 0.0;
}

float f_ms_KullaConty(float Ev, float El, float EavgLost) {
  return f_ms_KullaConty_loss(1.0 - Ev, 1.0 - El, EavgLost);
}

// F_avg is Schlick's hemispherical average for both Fresnel models (as in TS).
vec3 F_ms_KullaConty(vec3 F0, float Eavg) {
  vec3 Favg = F_avg_Schlick(F0);
  return Favg * Favg * Eavg / (1.0 - Favg * (1.0 - Eavg));
}
// #endregion f_ms_KullaConty
