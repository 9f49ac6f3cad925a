// The furnace's ground truth: L_out(v) = integral over the hemisphere of f_r(v, l) L_env (n.l) dl
// for a uniform environment L_env = uRadiance, by Monte Carlo over the shader's own BRDF
// (evaluateTerms of shaders/brdf/evaluateBrdf.glsl, the function every material shader calls).
// Progressive: each draw adds uSampleCount samples (indices uFirstSample ...) to the running sum
// of the previous target (RGBA32F, ping-pong); rgb = sum of radiance estimates, a = n.v.
//
// Estimator: the BRDF is a sum of lobes, each integrated with its own importance sampler
// (unbiased, as the integral of a sum is the sum of the integrals):
// - single-scattering specular D V F: GGX visible normals (Heitz 2018, "Sampling the GGX
//   Distribution of Visible Normals", JCGT 7(4), eq. 3: pdf of h = G1(v) max(0, v.h) D(h) / n.v;
//   times the reflection Jacobian 1 / (4 v.h) of Walter et al. 2007, "Microfacet Models for
//   Refraction through Rough Surfaces", eq. 14: pdf of l = G1(v) D(h) / (4 n.v));
// - diffuse and the Kulla-Conty multiple-scattering lobe (both smooth): cosine-weighted
//   directions (pdf n.l / pi).
// Even loop steps draw the specular sample of point i, odd steps the cosine sample of the same
// point, so one evaluateTerms call serves both (one inlined copy of the BRDF). The cosine steps
// are skipped where both of their lobes are zero by definition (metallic = 1, no multi-scatter).
//
// Multiple scattering (FURNACE_MULTI_SCATTER): evaluateTerms is built single-scattering and the
// Kulla-Conty lobe is added in the cosine steps by evaluateBrdf.glsl's multiScatterLobeAt, the
// function its multiScatterLobe calls (the same energy-table lookups and f_ms / F_ms functions,
// same arguments), with its loop-invariant parts, 1 - E_avg (an integral over the table per call),
// F_ms and 1 - E(n.v), computed once per pixel instead of once per sample (evaluateTerms with
// BRDF_MULTI_SCATTER would integrate 1 - E_avg at every sample).
// Nothing here reads a table of the fast path: the two renders share only the BRDF (and, with
// compensation, the energy table that defines the Kulla-Conty lobe itself).
#include "brdf/evaluateBrdf.glsl"
#include "brdf/integrate/samplers.glsl"
#include "furnace/sequence.glsl"
#include "furnace/sphere.glsl"
#include "brdf/integrate/basis.glsl"

uniform highp sampler2D uPrevious; // the running sum so far
uniform bool uKeepPrevious;        // false for the first batch (uPrevious is then not read)
uniform int uFirstSample;
uniform int uSampleCount;
uniform float uRadiance;
uniform vec3 uAlbedo;              // linear RGB
uniform float uRoughness[FURNACE_MAX_COLUMNS];
uniform float uMetallic[FURNACE_MAX_ROWS];
uniform int uRows;
uniform int uColumns;
#if FURNACE_MULTI_SCATTER
uniform highp sampler2D uEnergyTable; // src/gl/material/energyTexture.ts, as evaluateBrdf.glsl reads it
#endif
uniform int uCell;                 // pixels per cell side (odd)

layout(location = 0) out highp vec4 outSum;

// One loop step: the radiance estimate of one specular (visible-normal) or cosine-weighted sample.
// lossV = 1 - E(n.v), lossAvg = 1 - E_avg and Fms: the per-pixel constants of the Kulla-Conty
// lobe (unused without it).
vec3 sampleStep(Material m, vec3 n, vec3 v, mat3 toWorld, vec3 vLocal, float G1v, float alpha, float lossV, float lossAvg, vec3 Fms, vec2 u, bool specularStep) {
  vec3 lLocal;
  float pdf;
  if (specularStep) {
    vec3 h = sampleGGX_VNDF(vLocal, u, alpha);
    float VdotH = dot(vLocal, h);
    lLocal = 2.0 * VdotH * h - vLocal;
    pdf = VdotH > 0.0 ? G1v * D_GGX(h.z, h.x * h.x + h.y * h.y, alpha) / (4.0 * vLocal.z) : 0.0;
  } else {
    lLocal = sampleCosineHemisphere(u);
    pdf = lLocal.z * INV_PI;
  }
  if (!(lLocal.z > 0.0) || !(pdf > 0.0)) return vec3(0.0);
  BrdfTerms t = evaluateTerms(m, n, v, toWorld * lLocal);
  if (!t.valid) return vec3(0.0);
  vec3 lobe = specularStep ? t.specular : t.diffuse;
#if FURNACE_MULTI_SCATTER
  if (!specularStep) lobe += multiScatterLobeAt(uEnergyTable, lossV, lossAvg, Fms, t.NdotL, clamp(m.roughness, 0.0, 1.0));
#endif
  return lobe * (t.NdotL / pdf);
}

void main() {
  ivec2 p = ivec2(gl_FragCoord.xy);
  vec3 previous = uKeepPrevious ? texelFetch(uPrevious, p, 0).rgb : vec3(0.0);
  FurnacePixel s = furnacePixel(p, uCell, uRows);
  if (!s.inside) {
    // The environment itself: every sample sees uRadiance.
    outSum = vec4(previous + uRadiance * float(uSampleCount), 0.0);
    return;
  }
  float roughness = uRoughness[s.column];
  float metallic = uMetallic[s.row];
  Material m = Material(uAlbedo, metallic, roughness);
  float alpha = alphaFromRoughness(clamp(roughness, 0.0, 1.0));
  vec3 n = s.n;
  vec3 v = vec3(0.0, 0.0, 1.0);
  mat3 toWorld = orthonormalBasis(n);
  vec3 vLocal = v * toWorld; // transpose(toWorld) * v
  float G1v = G1_Smith(vLocal.z, alpha);
#if BRDF_MULTI_SCATTER
#error "build the truth single-scattering (BRDF_MULTI_SCATTER 0) and set FURNACE_MULTI_SCATTER"
#endif
#if FURNACE_MULTI_SCATTER
  bool cosineLobes = true;
  float lossAvg = lookupEnergyLost(uEnergyTable, clamp(roughness, 0.0, 1.0)); // 1 - E_avg
  vec3 Fms = F_ms_KullaConty(specularF0(m), 1.0 - lossAvg);
  // 1 - E(n.v), n.v as evaluateTerms forms it (n and v are the same for every sample).
  float lossV = lookupEnergyAndLoss(uEnergyTable, dot(normalize(n), normalize(v)), clamp(roughness, 0.0, 1.0)).y;
#else
  bool cosineLobes = metallic < 1.0;
  float lossV = 0.0;
  float lossAvg = 0.0;
  vec3 Fms = vec3(0.0);
#endif
  uvec2 keys = furnaceScrambleKeys(p, uColumns * uCell);
  vec3 sum = vec3(0.0);
  for (int k = 0; k < 2 * uSampleCount; k++) {
    bool specularStep = (k & 1) == 0;
    if (specularStep || cosineLobes) sum += sampleStep(m, n, v, toWorld, vLocal, G1v, alpha, lossV, lossAvg, Fms, furnacePoint(uint(uFirstSample + (k >> 1)), keys), specularStep);
  }
  outSum = vec4(previous + uRadiance * sum, s.NdotV);
}
