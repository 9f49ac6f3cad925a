// The classic, unnormalised Blinn-Phong highlight (n.h)^s and the legacy Blinn-Phong "BRDF".
// Twin of src/brdf/BlinnPhong.ts. Blinn 1977, "Models of Light Reflection for Computer
// Synthesized Pictures", eq. 2. Used as a specular "BRDF" it is not normalised: its reflected
// energy depends on s and can exceed 1 (lesson 2 measures it).
#include "brdf/evaluateBrdf.glsl"
#include "brdf/roughness.glsl"

// #region shininessFromRoughness
// The exponent of the highlight (n.h)^s (BlinnPhong below): s = 2 / alpha^2 - 2 (Walter et al.
// 2007, "Microfacet Models for Refraction through Rough Surfaces", sec. 5.2, the Phong-Beckmann
// correspondence), clamped at 0; alpha from alphaFromRoughness, floored like every alpha.
float shininessFromRoughness(float roughness) {
  float alpha = alphaFromRoughness(roughness);
  return max(0.0, 2.0 / (alpha * alpha) - 2.0);
}
// #endregion shininessFromRoughness

// #region evaluateBlinnPhong
// k_s: a white highlight on dielectrics (as fixed-function lighting had it), the albedo on
// metals: mix(1, albedo, metallic).
vec3 blinnPhongSpecularColor(Material m) {
  float t = clamp(m.metallic, 0.0, 1.0);
  return 1.0 - t + m.albedo * t;
}

// (n.h)^s evaluated as exp(s ln n.h) with ln n.h = ln(1 - |n x h|^2) / 2 (NxH2 from a cross
// product, as D_GGX takes it), as its TS twin BlinnPhong(NdotH, NxH2, s): pow(n.h, s) would
// multiply fp32's rounding of n.h (6e-8) by s, and s = 2 / r^4 is 2e8 at roughness 0.01.
// ln(1 - x) for x < 0.02 by its series -(x + x^2/2 + x^3/3 + x^4/4) (next term below 4e-8 of it).
// Beyond 45 degrees (x > 1/2) 1 - x would cancel instead, and pow(n.h, s) is the accurate form.
float BlinnPhong(float NdotH, float NxH2, float shininess) {
  if (NdotH <= 0.0) return 0.0;
  float x = NxH2;
  if (x > 0.5) return pow(NdotH, shininess);
  float lnCos2 = x < 0.02 ? -x * (1.0 + x * (1.0 / 2.0 + x * (1.0 / 3.0 + x * (1.0 / 4.0)))) : log(1.0 - x);
  return exp(0.5 * shininess * lnCos2);
}

// Lambert diffuse (1 - metallic) albedo / pi plus k_s (n.h)^s, s = shininessFromRoughness;
// no Fresnel, no masking; zero below the horizon. In mediump the roughness floor is
// MIN_ROUGHNESS_MEDIUMP (s = 2 / 0.01^4 would overflow a half).
BrdfValue evaluateBlinnPhong(Material m, vec3 nIn, vec3 vIn, vec3 lIn) {
  BrdfValue zero = BrdfValue(vec3(0.0), vec3(0.0));
  if (!(dot(nIn, nIn) > 0.0) || !(dot(vIn, vIn) > 0.0) || !(dot(lIn, lIn) > 0.0)) return zero;
  vec3 n = normalize(nIn);
  vec3 v = normalize(vIn);
  vec3 l = normalize(lIn);
  if (!(dot(n, v) > 0.0) || !(dot(n, l) > 0.0)) return zero;
  vec3 vl = v + l;
  if (!(dot(vl, vl) > 0.0)) return zero;
  vec3 h = normalize(vl);
  vec3 nxh = cross(n, h);
  float highlight = BlinnPhong(dot(n, h), dot(nxh, nxh), shininessFromRoughness(max(m.roughness, MIN_ROUGHNESS_FOR_PRECISION)));
  float fd = Fd_Lambert() * (1.0 - clamp(m.metallic, 0.0, 1.0));
  return BrdfValue(m.albedo * fd, blinnPhongSpecularColor(m) * highlight);
}
// #endregion evaluateBlinnPhong
