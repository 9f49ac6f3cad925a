// Material surface for <pbr-material>: direct lighting by up to MATERIAL_MAX_LIGHTS directional
// lights through evaluateBrdf (the twin of the TS reference), then exposure, tone mapping and
// sRGB encoding (this shader writes display values to the canvas).
//   L_out = sum_i f_r(v, l_i) E_i (n.l_i),  E_i = light colour x intensity (irradiance at normal
//   incidence), so a white Lambertian surface facing a light of intensity pi reads 1.
// Debug views (DEBUG_VIEW) show one term alone, through the same exposure and tone mapping:
//   D, G, F: the term's value for light 0 (no light colour, no cosine; black where light 0 is
//   below the horizon); diffuse, specular: that lobe's lit contribution summed over the lights.
// SHADING_BLINN_PHONG shades with evaluateBlinnPhong (the legacy model: k_s (n.h)^s over a
// Lambert diffuse, no Fresnel, no masking; twin of src/brdf/BlinnPhong.ts).
// Roughness is a uniform here: 1 - E_avg comes in as uEnergyLossAvg (evaluateBrdf.glsl).
#define BRDF_ENERGY_LOSS_UNIFORM
#include "brdf/BlinnPhong.glsl"
#include "color/toneMapping.glsl"
#include "material/normalMap.glsl"

uniform vec3 cameraPosition;
uniform vec3 uAlbedo;
uniform float uMetallic;
uniform float uRoughness;
uniform int uLightCount;
uniform vec3 uLightDirection[MATERIAL_MAX_LIGHTS];  // towards the light, world space
uniform vec3 uLightIrradiance[MATERIAL_MAX_LIGHTS]; // colour x intensity
uniform float uExposure;                            // EV: the image is scaled by 2^EV
uniform int uToneMapping;                           // TONE_MAPPING_NONE | _REINHARD | _ACES

in vec3 vWorldPosition;
in vec3 vWorldNormal;
in vec2 vUv;

layout(location = 0) out highp vec4 outColor;

#if SURFACE == SURFACE_PLANE
const vec2 BUMP_CELLS = vec2(8.0, 8.0);
#else
const vec2 BUMP_CELLS = vec2(24.0, 12.0); // SphereGeometry uv: u around (2 pi), v pole to pole (pi)
#endif

BrdfTerms shade(Material m, vec3 n, vec3 v, vec3 l) {
  BrdfTerms t = evaluateTerms(m, n, v, l);
#if SHADING == SHADING_BLINN_PHONG
  BrdfValue legacy = evaluateBlinnPhong(m, n, v, l);
  t.diffuse = legacy.diffuse;
  t.specular = legacy.specular;
#if !BRDF_TERM_SPECULAR
  t.specular = vec3(0.0);
#endif
#if !BRDF_TERM_DIFFUSE
  t.diffuse = vec3(0.0);
#endif
#endif
  return t;
}

void main() {
  Material m = Material(uAlbedo, uMetallic, uRoughness);
#if MISTAKE_BAKED_LIGHTING
  m.albedo *= bakedLighting(vUv, BUMP_CELLS);
#endif
  vec3 geometric = normalize(vWorldNormal);
  vec3 n = shadingNormal(geometric, vWorldPosition, vUv, BUMP_CELLS);
  vec3 v = normalize(cameraPosition - vWorldPosition);

  vec3 diffuse = vec3(0.0);
  vec3 specular = vec3(0.0);
  vec3 firstTerm = vec3(0.0);
  for (int i = 0; i < MATERIAL_MAX_LIGHTS; i++) {
    if (i >= uLightCount) break;
    BrdfTerms t = shade(m, n, v, uLightDirection[i]);
    if (i == 0 && t.valid) {
#if DEBUG_VIEW == DEBUG_D
      firstTerm = vec3(t.D);
#elif DEBUG_VIEW == DEBUG_G
      firstTerm = vec3(t.G);
#elif DEBUG_VIEW == DEBUG_F
      firstTerm = t.F;
#endif
    }
    if (!t.valid) continue;
    vec3 E = uLightIrradiance[i] * t.NdotL;
    diffuse += t.diffuse * E;
    specular += t.specular * E;
  }

#if DEBUG_VIEW == DEBUG_D || DEBUG_VIEW == DEBUG_G || DEBUG_VIEW == DEBUG_F
  vec3 radiance = firstTerm;
#elif DEBUG_VIEW == DEBUG_DIFFUSE
  vec3 radiance = diffuse;
#elif DEBUG_VIEW == DEBUG_SPECULAR
  vec3 radiance = specular;
#else
  vec3 radiance = diffuse + specular;
#endif
  vec3 exposed = radiance * exp2(uExposure);
  outColor = vec4(encodeSRGB(toneMap(exposed, uToneMapping)), 1.0);
}
