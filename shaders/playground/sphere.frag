// The playground's sphere (src/gl/playground/view.ts): the reference BRDF's evaluation
// (brdf/evaluateBrdf.glsl, evaluateTerms) under one directional light, with whatever terms the
// reader's text replaces (src/gl/playground/compose.ts builds the file set). Writes LINEAR
// radiance to a float target, not display values: the composite pass
// (playground/composite.frag) tone-maps it and marks NaN, infinite and negative pixels, which
// a tone-mapped 8-bit picture would hide. Alpha: 1 + n.v on the surface, so the composite's
// energy-gain overlay knows the pixel's n.v (the background stays 0; > 0.5 is the surface).
//   L_out = f_r(v, l) E (n.l),  E = light colour x intensity (irradiance at normal incidence).
#define BRDF_ENERGY_LOSS_UNIFORM
#include "brdf/evaluateBrdf.glsl"
#include "playground/loopCap.glsl"

uniform vec3 cameraPosition;
uniform vec3 uAlbedo;
uniform float uMetallic;
uniform float uRoughness;
uniform vec3 uLightDirection; // towards the light, world space
uniform vec3 uLightIrradiance; // colour x intensity

in vec3 vWorldPosition;
in vec3 vWorldNormal;
in vec2 vUv;

layout(location = 0) out highp vec4 outColor;

void main() {
  Material m = Material(uAlbedo, uMetallic, uRoughness);
  vec3 n = normalize(vWorldNormal);
  vec3 v = normalize(cameraPosition - vWorldPosition);
  BrdfTerms t = evaluateTerms(m, n, v, uLightDirection);
  vec3 radiance = t.valid ? (t.diffuse + t.specular) * uLightIrradiance * t.NdotL : vec3(0.0);
  outColor = vec4(radiance, 1.0 + clamp(dot(n, v), 0.0, 1.0));
}
