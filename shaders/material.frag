// Material surface for <pbr-material>: direct lighting by up to MATERIAL_MAX_LIGHTS directional
// lights through the BRDF (lessonShade: the reference of brdf/evaluateBrdf.glsl, the twin of the
// TS reference, with the lesson's switches and mistakes of shaders/lesson/), then exposure, tone
// mapping and sRGB encoding (this shader writes display values to the canvas).
//   L_out = sum_i f_r(v, l_i) E_i (n.l_i),  E_i = light colour x intensity (irradiance at normal
//   incidence), so a white Lambertian surface facing a light of intensity pi reads 1.
// Debug views (DEBUG_VIEW, lesson/debugView.glsl) show one term alone; the normal map and the
// baked-lighting mistake come from lesson/surface.glsl.
// Roughness is a uniform here: 1 - E_avg comes in as uEnergyLossAvg (evaluateBrdf.glsl).
#define BRDF_ENERGY_LOSS_UNIFORM
#include "lesson/shading.glsl"
#include "lesson/surface.glsl"
#include "lesson/debugView.glsl"
#include "color/toneMapping.glsl"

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

void main() {
  Material m = Material(lessonAlbedo(uAlbedo, vUv, BUMP_CELLS), uMetallic, uRoughness);
  vec3 geometric = normalize(vWorldNormal);
  vec3 n = shadingNormal(geometric, vWorldPosition, vUv, BUMP_CELLS);
  vec3 v = normalize(cameraPosition - vWorldPosition);

  vec3 diffuse = vec3(0.0);
  vec3 specular = vec3(0.0);
  vec3 firstTerm = vec3(0.0);
  for (int i = 0; i < MATERIAL_MAX_LIGHTS; i++) {
    if (i >= uLightCount) break;
    BrdfTerms t = lessonShade(m, n, v, uLightDirection[i]);
    if (i == 0 && t.valid) firstTerm = debugTerm(t);
    if (!t.valid) continue;
    vec3 E = uLightIrradiance[i] * t.NdotL;
    diffuse += t.diffuse * E;
    specular += t.specular * E;
  }

  vec3 exposed = debugRadiance(diffuse, specular, firstTerm) * exp2(uExposure);
  outColor = vec4(encodeSRGB(toneMap(exposed, uToneMapping)), 1.0);
}
