// The BRDF as a lesson shows it: the reference's steps (brdf/evaluateBrdf.glsl) with the lesson's
// mistakes (mistakes.glsl) and term switches (terms.glsl), and SHADING, the reference
// (Cook-Torrance) or the legacy Blinn-Phong highlight (lessons 2 and 8). With every define at its
// default (DEFAULT_VARIANT, src/gl/material/variants.ts) lessonShade is evaluateTerms exactly:
// the GPU probe tests the site's BRDF through this entry (tests/gpu/parity.spec.ts,
// tests/gpu/switches.spec.ts).
#include "brdf/BlinnPhong.glsl"
#include "lesson/mistakes.glsl"
#include "lesson/terms.glsl"

// #region evaluateLessonTerms
// evaluateTerms, step by step, with each step the lesson's dispatch picks.
BrdfTerms evaluateLessonTerms(Material m, vec3 nIn, vec3 vIn, vec3 lIn) {
  BrdfTerms t = brdfDirections(nIn, vIn, lIn);
  if (!t.valid) return t;
  float roughness = clamp(m.roughness, 0.0, 1.0);
  microfacetTerms(t, lessonAlpha(roughness), lessonSpecularF0(m));
  t.F = lessonFresnel(t.VdotH, t.F0);
  vec3 diffuseF = lessonTerms(t);
  brdfLobes(t, m, diffuseF, roughness);
  lessonLobes(t);
  return t;
}
// #endregion evaluateLessonTerms

// #region shading
// The legacy model's lobes (evaluateBlinnPhong: Lambert plus k_s (n.h)^s, no Fresnel, no masking)
// in place of the reference's, the terms (a debug view's D, G, F) kept; the lobe switches apply.
BrdfTerms shadeBlinnPhong(Material m, vec3 n, vec3 v, vec3 l) {
  BrdfTerms t = evaluateLessonTerms(m, n, v, l);
  BrdfValue legacy = evaluateBlinnPhong(m, n, v, l);
  t.diffuse = legacy.diffuse;
  t.specular = legacy.specular;
  lessonLobes(t);
  return t;
}

BrdfTerms lessonShade(Material m, vec3 n, vec3 v, vec3 l) {
#if SHADING == SHADING_BLINN_PHONG
  return shadeBlinnPhong(m, n, v, l);
#else
  return evaluateLessonTerms(m, n, v, l);
#endif
}
// #endregion shading
