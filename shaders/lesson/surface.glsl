// The lessons' surface switches, Filament style: the implementations first (the procedural normal
// map of material/normalMap.glsl; the baked-lighting mistake below), then the dispatch that
// picks one by its define: NORMAL_MAP (lesson 10, "Normal mapping": none, the tangent-space
// mapping, or the tangent-space normal used as a world-space one) and MISTAKE_BAKED_LIGHTING
// (lesson 11). The defaults (NORMAL_MAP_NONE, 0) are the reference: the geometric normal and the
// material's own albedo.
#include "material/normalMap.glsl"

#ifndef MISTAKE_BAKED_LIGHTING
#error "variant defines missing: build with variantDefines() (src/gl/material/variants.ts)"
#endif

// #region bakedLighting
// The "lighting baked into the albedo" mistake of lesson 11: the albedo is taken from a photo of
// the bumpy material lit from the upper left, so the bumps' shading is painted into the colour.
// Flat parts keep the true albedo (the photo's light is scaled so that n = +z reads 1), lit bump
// sides are brighter, shadowed sides fall to the photo's ambient; none of it follows the
// renderer's lights, and the surface itself stays flat.
const vec3 BAKED_LIGHT_DIRECTION = vec3(-0.48, 0.6, 0.64); // unit, tangent space
const float BAKED_AMBIENT = 0.3;

float bakedLighting(vec2 uv, vec2 cells) {
  float lit = max(dot(bumpNormal(uv, cells), BAKED_LIGHT_DIRECTION), 0.0) / BAKED_LIGHT_DIRECTION.z;
  return BAKED_AMBIENT + (1.0 - BAKED_AMBIENT) * lit;
}
// #endregion bakedLighting

// #region dispatch
// The shading normal of NORMAL_MAP for a geometric normal N at world position p.
vec3 shadingNormal(vec3 N, vec3 p, vec2 uv, vec2 cells) {
#if NORMAL_MAP == NORMAL_MAP_TANGENT
  return normalize(cotangentFrame(N, p, uv) * bumpNormal(uv, cells));
#elif NORMAL_MAP == NORMAL_MAP_WRONG_SPACE
  // Mistake: the tangent-space normal used as if it were in world space.
  return normalize(bumpNormal(uv, cells));
#else
  return N;
#endif
}

// The albedo the BRDF sees: the material's, or with MISTAKE_BAKED_LIGHTING its "photo".
vec3 lessonAlbedo(vec3 albedo, vec2 uv, vec2 cells) {
#if MISTAKE_BAKED_LIGHTING
  return albedo * bakedLighting(uv, cells);
#else
  return albedo;
#endif
}
// #endregion dispatch
