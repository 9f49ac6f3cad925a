// The BRDF f_r(v, l) of the metal-roughness model, without the cosine: the reference every
// shader evaluates. Twin of evaluateBrdf / evaluateTerms / specularF0 in
// src/brdf/evaluateBrdf.ts, term for term (glTF 2.0 appendix B for the metal-roughness mix):
//   alpha = alphaFromRoughness(roughness), F0 = mix(0.04, albedo, metallic),
//   specular = D V F (+ the Kulla-Conty lobe with BRDF_MULTI_SCATTER),
//   diffuse = (1 - F)(1 - metallic) albedo / pi (Lambert) or (1 - metallic) albedo Fd_Burley,
//   zero when n.v <= 0, n.l <= 0 or |v + l|^2 <= HALF_VECTOR_MIN_LENGTH_SQ.
// This file computes exactly what the TS reference computes (tests/gpu/parity.spec.ts).
//
// Model defines (src/gl/material/variants.ts): BRDF_GEOMETRY, BRDF_FRESNEL, BRDF_DIFFUSE,
// BRDF_MULTI_SCATTER. The lessons' term switches and mistakes are not here: they are dispatch
// functions in shaders/lesson/, which put evaluateTerms' steps (brdfDirections, microfacetTerms,
// fresnel, brdfLobes) together with their own choices.
#include "brdf/precision.glsl"
#include "brdf/roughness.glsl"
#include "brdf/D_GGX.glsl"
#include "brdf/geometry.glsl"
#include "brdf/F_Schlick.glsl"
#include "brdf/F_Dielectric.glsl"
#include "brdf/Fd_Lambert.glsl"
#include "brdf/Fd_Burley.glsl"
#include "brdf/multiScatter.glsl"
#include "brdf/integrate/energy.glsl"

#if !defined(BRDF_FRESNEL) || !defined(BRDF_DIFFUSE) || !defined(BRDF_MULTI_SCATTER)
#error "variant defines missing: build with variantDefines() (src/gl/material/variants.ts)"
#endif

#if BRDF_MULTI_SCATTER
// The energy table of BRDF_GEOMETRY (src/gl/material/energyTexture.ts); set by programs.ts / the probe.
uniform highp sampler2D uEnergyTable;
#endif

// #region types
struct Material {
  vec3 albedo;     // linear RGB
  float metallic;  // [0, 1]
  float roughness; // perceptual, [0, 1]; alpha = roughness^2
};

struct BrdfValue {
  vec3 diffuse;
  vec3 specular;
};

// Every intermediate of one evaluation (what a debug view or a pixel pick shows).
struct BrdfTerms {
  bool valid;       // false where f_r is zero by definition (the TS evaluateTerms returns null)
  vec3 n, v, l, h;
  float NdotV, NdotL, NdotH, VdotH, alpha;
  float LdotH, NxH2; // l.h (for Fd_Burley) and |n x h|^2 (for D_GGX)
  vec3 F0;
  float D, G, V;    // V = G / (4 n.v n.l)
  vec3 F;
  vec3 multiScatter;
  vec3 diffuse;
  vec3 specular;
};
// #endregion types

// #region specularF0
// mix(0.04, albedo, metallic) written as a (1 - t) + b t, exact at both ends like the TS mix.
vec3 specularF0(Material m) {
  float metallic = clamp(m.metallic, 0.0, 1.0);
  return DIELECTRIC_F0 * (1.0 - metallic) + m.albedo * metallic;
}
// #endregion specularF0

// #region fresnel
vec3 fresnel(float VdotH, vec3 F0) {
#if BRDF_FRESNEL == FRESNEL_EXACT
  return vec3(F_Dielectric(VdotH, etaFromF0(F0.r)), F_Dielectric(VdotH, etaFromF0(F0.g)), F_Dielectric(VdotH, etaFromF0(F0.b)));
#else
  return F_Schlick(VdotH, F0);
#endif
}
// #endregion fresnel

// #region multiScatterLobe
// The Kulla-Conty lobe f_ms F_ms at one n.l from its per-(n.v, roughness) parts: lossV = 1 - E(n.v)
// and lossAvg = 1 - E_avg from the energy table `table`, Fms = F_ms_KullaConty(F0, 1 - lossAvg).
// With multiScatterLobe, twin of multiScatterLobe in src/brdf/evaluateBrdf.ts (which forms the
// losses 1 - E from the table's E in float64 where this reads the stored losses, see
// brdf/multiScatter.glsl). Outside
// #if BRDF_MULTI_SCATTER: entries that build the BRDF single-scattering and add the lobe
// themselves, with lossV, lossAvg and Fms hoisted out of their sample loops, call it too
// (shaders/furnace/truth.frag, shaders/ibl/groundTruth.frag).
vec3 multiScatterLobeAt(highp sampler2D table, float lossV, float lossAvg, vec3 Fms, float NdotL, float roughness) {
  float lossL = lookupEnergyAndLoss(table, NdotL, roughness).y;
  return f_ms_KullaConty(lossV, lossL, lossAvg) * Fms;
}

#if BRDF_MULTI_SCATTER
// 1 - E_avg depends on the roughness alone. An entry whose roughness is one uniform per draw
// (material.frag) defines BRDF_ENERGY_LOSS_UNIFORM and gets it as uEnergyLossAvg, set once per
// draw from the TS reference (programs.ts), instead of every pixel and light running the
// (ENERGY_LUT_SIZE - 1)-segment integral; entries with a roughness per pixel (the probe)
// integrate here.
#ifdef BRDF_ENERGY_LOSS_UNIFORM
uniform float uEnergyLossAvg;
float energyLossAvg(float roughness) { return uEnergyLossAvg; }
#else
float energyLossAvg(float roughness) { return lookupEnergyLost(uEnergyTable, roughness); }
#endif

vec3 multiScatterLobe(vec3 F0, float NdotV, float NdotL, float roughness) {
  float lost = energyLossAvg(roughness); // 1 - E_avg
  float lossV = lookupEnergyAndLoss(uEnergyTable, NdotV, roughness).y;
  return multiScatterLobeAt(uEnergyTable, lossV, lost, F_ms_KullaConty(F0, 1.0 - lost), NdotL, roughness);
}
#endif
// #endregion multiScatterLobe

// #region diffuseLobe
vec3 diffuseLobe(Material m, vec3 F, float metallic, float NdotV, float NdotL, float LdotH, float roughness) {
  float c = 1.0 - metallic;
#if BRDF_DIFFUSE == DIFFUSE_BURLEY
  return m.albedo * (Fd_Burley(NdotV, NdotL, LdotH, roughness) * c);
#else
  return (1.0 - F) * m.albedo * (Fd_Lambert() * c);
#endif
}
// #endregion diffuseLobe

// #region evaluateTerms
// The directions of one configuration and their cosines; valid = false, with every term zero,
// where f_r is zero by definition (the TS evaluateTerms returns null).
BrdfTerms brdfDirections(vec3 nIn, vec3 vIn, vec3 lIn) {
  BrdfTerms t;
  t.valid = false;
  t.diffuse = vec3(0.0);
  t.specular = vec3(0.0);
  t.multiScatter = vec3(0.0);
  t.F = vec3(0.0);
  t.D = 0.0;
  t.G = 0.0;
  t.V = 0.0;
  // Zero-length directions are not directions (TS normalize returns null).
  if (!(dot(nIn, nIn) > 0.0) || !(dot(vIn, vIn) > 0.0) || !(dot(lIn, lIn) > 0.0)) return t;
  t.n = normalize(nIn);
  t.v = normalize(vIn);
  t.l = normalize(lIn);
  t.NdotV = dot(t.n, t.v);
  t.NdotL = dot(t.n, t.l);
  if (!(t.NdotV > 0.0) || !(t.NdotL > 0.0)) return t;
  vec3 vl = t.v + t.l;
  float vl2 = dot(vl, vl);
  if (vl2 <= HALF_VECTOR_MIN_LENGTH_SQ) return t;
  t.valid = true;
  t.h = vl * inversesqrt(vl2);
  t.NdotH = dot(t.n, t.h);
  t.VdotH = clamp(dot(t.v, t.h), 0.0, 1.0);
  t.LdotH = clamp(dot(t.l, t.h), 0.0, 1.0);
  vec3 nxh = cross(t.n, t.h);
  t.NxH2 = dot(nxh, nxh);
  return t;
}

// D, G and V at the width alpha, with F0 kept for fresnel() and the Kulla-Conty lobe.
void microfacetTerms(inout BrdfTerms t, float alpha, vec3 F0) {
  t.alpha = alpha;
  t.F0 = F0;
  t.D = D_GGX(t.NdotH, t.NxH2, t.alpha);
  t.G = G_byModel(t.NdotV, t.NdotL, t.alpha);
  t.V = V_byModel(t.NdotV, t.NdotL, t.alpha);
}

// The lobes from the terms: specular D V F (+ the Kulla-Conty lobe), diffuse with the weight
// 1 - diffuseF (Lambert; diffuseF is the configuration's F).
void brdfLobes(inout BrdfTerms t, Material m, vec3 diffuseF, float roughness) {
#if BRDF_MULTI_SCATTER
  t.multiScatter = multiScatterLobe(t.F0, t.NdotV, t.NdotL, roughness);
#endif
  float DV = saturateMediump(t.D * t.V);
  t.specular = DV * t.F + t.multiScatter;
  t.diffuse = diffuseLobe(m, diffuseF, clamp(m.metallic, 0.0, 1.0), t.NdotV, t.NdotL, t.LdotH, roughness);
}

BrdfTerms evaluateTerms(Material m, vec3 nIn, vec3 vIn, vec3 lIn) {
  BrdfTerms t = brdfDirections(nIn, vIn, lIn);
  if (!t.valid) return t;
  float roughness = clamp(m.roughness, 0.0, 1.0);
  microfacetTerms(t, alphaFromRoughness(roughness), specularF0(m));
  t.F = fresnel(t.VdotH, t.F0);
  brdfLobes(t, m, t.F, roughness);
  return t;
}
// #endregion evaluateTerms

// #region evaluateBrdf
BrdfValue evaluateBrdf(Material m, vec3 n, vec3 v, vec3 l) {
  BrdfTerms t = evaluateTerms(m, n, v, l);
  return BrdfValue(t.diffuse, t.specular);
}
// #endregion evaluateBrdf
