// Disney diffuse. Twin of src/brdf/Fd_Burley.ts.
// Burley 2012, "Physically-Based Shading at Disney", sec. 5.3: f_d = (1 / pi)
// (1 + (F_D90 - 1)(1 - n.l)^5)(1 + (F_D90 - 1)(1 - n.v)^5), F_D90 = 0.5 + 2 roughness (l.h)^2,
// with the perceptual roughness. It carries its own grazing retro-reflection: no (1 - F) factor.
#include "brdf/F_Schlick.glsl"

// #region Fd_Burley
float Fd_Burley(float NdotV, float NdotL, float LdotH, float roughness) {
  float F90 = 0.5 + 2.0 * roughness * LdotH * LdotH;
  return F_Schlick(NdotL, 1.0, F90) * F_Schlick(NdotV, 1.0, F90) * INV_PI;
}
// #endregion Fd_Burley
