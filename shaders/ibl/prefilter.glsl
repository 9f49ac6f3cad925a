// The specular half of the split sum (Karis 2013, "Real Shading in Unreal Engine 4", eq. 8, and
// the PrefilterEnvMap listing): the environment convolved with the GGX lobe around a direction R,
// assuming n = v = R (the reflection vector stands for the normal and the view), weighted by n.l:
//   P(R) = sum_k L(l_k) (n.l_k) / sum_k (n.l_k),  l_k = reflect(-R, h_k),  h_k ~ GGX.
// h is drawn by GGX half-vector sampling (Walter et al. 2007) or visible-normal sampling
// (Heitz 2018). At v = n the two have the same density, D(h) (n.h), so they differ only in how
// a point set is warped onto it. With filtered importance sampling (fisLod, common.glsl) each
// sample reads the source mip whose texels cover the solid angle 1 / (N p) the sample stands for;
// p(l) = D(h) (n.h) / (4 v.h) = D(h) / 4 at v = n.
#include "brdf/D_GGX.glsl"
#include "brdf/integrate/hammersley.glsl"
#include "brdf/integrate/samplers.glsl"
#include "brdf/roughness.glsl"
#include "ibl/common.glsl"

// #region prefilterGGX
vec3 prefilterGGX(highp samplerCube env, float sourceSize, vec3 R, float roughness, int samples, bool vndf, bool fis) {
  float alpha = alphaFromRoughness(roughness);
  vec3 sum = vec3(0.0);
  float weight = 0.0;
  for (int i = 0; i < samples; i++) {
    vec2 u = hammersley(i, samples);
    vec3 hLocal = vndf ? sampleGGX_VNDF(vec3(0.0, 0.0, 1.0), u, alpha) : sampleGGX_NDF(u, alpha);
    float NdotH = hLocal.z;
    vec3 h = toWorld(hLocal, R);
    vec3 l = 2.0 * NdotH * h - R; // reflect(-v, h) with v = n = R, so v.h = n.h
    float NdotL = dot(R, l);
    if (NdotL <= 0.0) continue;
    float lod = 0.0;
    if (fis) {
      float pdf = D_GGX(NdotH, dot(hLocal.xy, hLocal.xy), alpha) * 0.25;
      lod = fisLod(pdf, float(samples), sourceSize);
    }
    sum += textureLod(env, l, lod).rgb * NdotL;
    weight += NdotL;
  }
  return weight > 0.0 ? sum / weight : textureLod(env, R, 0.0).rgb;
}
// #endregion prefilterGGX
