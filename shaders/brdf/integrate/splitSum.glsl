// Split-sum environment BRDF, as a GPU LUT generator computes it. Twin of splitSumMonteCarlo,
// splitSumClipped, visibleRayEnd and clippedRulePoints in src/brdf/integrate/splitSum.ts.
// Karis 2013, "Real Shading in Unreal Engine 4", eq. 8 and the IntegrateBRDF listing:
// integral f_spec cos = F0 scale + bias, scale = int (1 - Fc) f/F cos, bias = int Fc f/F cos,
// Fc = (1 - v.h)^5. NDF sampling weight G (v.h) / (n.v n.h) (Karis 2013); VNDF sampling weight
// G / G1(v) (Heitz 2018, "Sampling the GGX Distribution of Visible Normals", sec. 4), with G1
// the exact Smith term in the visible-normal pdf, whatever G the model uses.
// The strategy is SPLIT_SUM_STRATEGY (STRATEGY_NDF, STRATEGY_VNDF: Hammersley points;
// STRATEGY_VNDF_CLIPPED: the horizon-clipped product rule), the geometry BRDF_GEOMETRY.
#include "brdf/precision.glsl"
#include "brdf/roughness.glsl"
#include "brdf/G1_Smith.glsl"
#include "brdf/geometry.glsl"
#include "brdf/integrate/hammersley.glsl"
#include "brdf/integrate/samplers.glsl"

#define STRATEGY_NDF 0
#define STRATEGY_VNDF 1
#define STRATEGY_VNDF_CLIPPED 2

// The end of the visible part of the ray u2 = const of the visible-normal disk: where
// l = reflect(v, h(u1, u2)) crosses the horizon, by bisection (twin of visibleRayEnd in
// src/brdf/integrate/splitSum.ts).
float reflectedNdotL(vec3 v, float u1, float u2, float alpha) {
  vec3 h = sampleGGX_VNDF(v, vec2(u1, u2), alpha);
  return 2.0 * dot(v, h) * h.z - v.z;
}

float visibleRayEnd(vec3 v, float u2, float alpha) {
  if (reflectedNdotL(v, 1.0, u2, alpha) > 0.0) return 1.0;
  float lo = 0.0;
  float hi = 1.0;
  for (int k = 0; k < SPLIT_SUM_HORIZON_STEPS; k++) {
    float mid = 0.5 * (lo + hi);
    if (reflectedNdotL(v, mid, u2, alpha) > 0.0) lo = mid;
    else hi = mid;
  }
  return 0.5 * (lo + hi);
}

// One point of the clipped rule (twin of clippedRulePoints): node x in [0, 1] with Gauss weight
// wx on the ray u2 of the visible-normal disk, whose visible part ends at u1Max. w is the point's
// share of the F = 1 integral, u1Max wx G / G1(v); 0 below the horizon.
struct ClippedPoint {
  vec3 l;
  float VdotH;
  float w;
};

ClippedPoint clippedRulePoint(vec3 v, float alpha, float G1v, float u2, float u1Max, float x, float wx) {
  vec3 h = sampleGGX_VNDF(v, vec2(u1Max * x, u2), alpha);
  float VdotH = dot(v, h);
  vec3 l = 2.0 * VdotH * h - v;
  bool visible = l.z > 0.0 && VdotH > 0.0;
  return ClippedPoint(l, VdotH, visible ? u1Max * wx * G_byModel(v.z, l.z, alpha) / G1v : 0.0);
}

#ifdef SPLIT_SUM_STRATEGY
// sum += w (1 - Fc, Fc), Fc = (1 - v.h)^5: one sample's share of scale and bias.
vec2 fresnelSplit(float VdotH, float w) {
  float x = 1.0 - VdotH;
  float Fc = x * x * x * x * x;
  return vec2(1.0 - Fc, Fc) * w;
}

#if SPLIT_SUM_STRATEGY == STRATEGY_VNDF_CLIPPED
// #region splitSumClipped
// Twin of splitSumClipped (src/brdf/integrate/splitSum.ts): VNDF as a product rule clipped at
// the horizon. Along each of SPLIT_SUM_ORDER rays u2 = (j + 0.5) / order the visible part
// u1 in [0, u1max) is found by bisection and integrated by Gauss-Legendre; nodes and weights on
// [0, 1] are generated defines (SPLIT_SUM_GL_NODES, SPLIT_SUM_GL_WEIGHTS, from the TS rule).
const float kGaussNodes[SPLIT_SUM_ORDER] = SPLIT_SUM_GL_NODES;
const float kGaussWeights[SPLIT_SUM_ORDER] = SPLIT_SUM_GL_WEIGHTS;

vec2 splitSumClipped(float NdotV, float roughness) {
  float mu = min(1.0, max(NdotV, TABLE_MIN_NDOTV));
  float alpha = alphaFromRoughness(roughness);
  vec3 v = vec3(sqrt(1.0 - mu * mu), 0.0, mu);
  float G1v = G1_Smith(mu, alpha);
  vec2 sum = vec2(0.0);
  for (int j = 0; j < SPLIT_SUM_ORDER; j++) {
    float u2 = (float(j) + 0.5) / float(SPLIT_SUM_ORDER);
    float u1Max = visibleRayEnd(v, u2, alpha);
    for (int i = 0; i < SPLIT_SUM_ORDER; i++) {
      ClippedPoint p = clippedRulePoint(v, alpha, G1v, u2, u1Max, kGaussNodes[i], kGaussWeights[i]);
      if (p.w > 0.0) sum += fresnelSplit(p.VdotH, p.w);
    }
  }
  return sum / float(SPLIT_SUM_ORDER);
}
// #endregion splitSumClipped
#else
// #region splitSumMonteCarlo
vec2 splitSumMonteCarlo(float NdotV, float roughness, int samples) {
  float mu = min(1.0, max(NdotV, TABLE_MIN_NDOTV));
  float alpha = alphaFromRoughness(roughness);
  vec3 v = vec3(sqrt(1.0 - mu * mu), 0.0, mu);
  float G1v = G1_Smith(mu, alpha);
  vec2 sum = vec2(0.0);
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
    sum += fresnelSplit(VdotH, w);
  }
  return sum / float(samples);
}
// #endregion splitSumMonteCarlo
#endif
#endif
