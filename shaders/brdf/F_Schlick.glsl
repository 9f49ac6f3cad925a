// Schlick's Fresnel approximation. Twin of src/brdf/F_Schlick.ts.
// Schlick 1994, "An Inexpensive BRDF Model for Physically-based Rendering", eq. 15:
// F = F0 + (F90 - F0) (1 - cos)^5. GLSL has no default arguments: the two-argument overloads
// are the TS default F90 = 1; the vec3 overloads apply the one-channel formula per channel.

// #region F_Schlick
float F_Schlick(float VdotH, float F0, float F90) {
  float x = 1.0 - VdotH;
  float x2 = x * x;
  return F0 + (F90 - F0) * (x2 * x2 * x);
}

float F_Schlick(float VdotH, float F0) {
  return F_Schlick(VdotH, F0, 1.0);
}

vec3 F_Schlick(float VdotH, vec3 F0) {
  float x = 1.0 - VdotH;
  float x2 = x * x;
  return F0 + (1.0 - F0) * (x2 * x2 * x);
}
// #endregion F_Schlick

// Hemispherical cosine-weighted average of Schlick's F with F90 = 1: (1 + 20 F0) / 21, per channel.
vec3 F_avg_Schlick(vec3 F0) {
  return F0 + (1.0 - F0) / 21.0;
}
