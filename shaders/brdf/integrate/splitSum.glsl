// Split-sum environment BRDF, Monte Carlo (what a GPU LUT generator does). Twin of
// splitSumMonteCarlo, alphaFromRoughness, tableNdotV, tableRoughness in src/brdf/integrate/splitSum.ts.
// Karis 2013, "Real Shading in Unreal Engine 4", eq. 8 and the IntegrateBRDF listing:
// integral f_spec cos = F0 scale + bias, scale = int (1 - Fc) f/F cos, bias = int Fc f/F cos,
// Fc = (1 - v.h)^5. NDF sampling weight G (v.h) / (n.v n.h) (Karis 2013); VNDF sampling weight
// G / G1(v) (Heitz 2018, "Sampling the GGX Distribution of Visible Normals", sec. 4), with G1
// the exact Smith term in the visible-normal pdf, whatever G the model uses.
// The strategy is SPLIT_SUM_STRATEGY (STRATEGY_NDF or STRATEGY_VNDF), the geometry BRDF_GEOMETRY.
#include "brdf/precision.glsl"
#include "brdf/G1_Smith.glsl"
#include "brdf/geometry.glsl"
#include "brdf/integrate/hammersley.glsl"
#include "brdf/integrate/samplers.glsl"

#define STRATEGY_NDF 0
#define STRATEGY_VNDF 1

// #region alphaFromRoughness
// alpha = max(roughness, MIN_ROUGHNESS)^2: the one place roughness becomes alpha
// (MIN_ROUGHNESS_MEDIUMP in mediump, see precision.glsl).
float alphaFromRoughness(float roughness) {
  float r = max(roughness, MIN_ROUGHNESS_FOR_PRECISION);
  return r * r;
}
// #endregion alphaFromRoughness

// The n.v of table column i and the roughness of row j: generated at the edges, i / (size - 1).
float tableNdotV(int i, int size) {
  return max(float(i) / float(size - 1), TABLE_MIN_NDOTV);
}
float tableRoughness(int j, int size) {
  return max(float(j) / float(size - 1), MIN_ROUGHNESS);
}

#ifdef SPLIT_SUM_STRATEGY
// #region splitSumMonteCarlo
vec2 splitSumMonteCarlo(float NdotV, float roughness, int samples) {
  float mu = min(1.0, max(NdotV, TABLE_MIN_NDOTV));
  float alpha = alphaFromRoughness(roughness);
  vec3 v = vec3(sqrt(1.0 - mu * mu), 0.0, mu);
  float G1v = G1_Smith(mu, alpha);
  float scale = 0.0;
  float bias = 0.0;
  for (int i = 0; i < samples; i++) {
    vec2 u = hammersley(i, samples);
#if SPLIT_SUM_STRATEGY == STRATEGY_NDF
    vec3 h = sampleGGX_NDF(u, alpha);
#else
    vec3 h = sampleGGX_VNDF(v, u, alpha);
#endif
    float VdotH = dot(v, h);
    vec3 l = 2.0 * VdotH * h - v;
    float NdotL = l.z;
    if (NdotL <= 0.0 || VdotH <= 0.0) continue;
    float g = G_byModel(mu, NdotL, alpha);
#if SPLIT_SUM_STRATEGY == STRATEGY_NDF
    float w = g * VdotH / (mu * h.z);
#else
    float w = g / G1v;
#endif
    float x = 1.0 - VdotH;
    float Fc = x * x * x * x * x;
    scale += (1.0 - Fc) * w;
    bias += Fc * w;
  }
  return vec2(scale, bias) / float(samples);
}
// #endregion splitSumMonteCarlo
#endif
