// The split-sum sphere (or floor): every pixel of the analytic scene shaded by splitSumShade
// (splitSumShade.glsl) from the precomputed environment. Writes linear radiance, alpha = 1 where the
// surface is hit and 0 elsewhere (the mask every comparison uses).
#include "ibl/splitSumShade.glsl"
#include "ibl/scene.glsl"
#include "ibl/sh9.glsl"

uniform vec3 uAlbedo;
uniform float uMetallic;
uniform float uRoughness;
uniform bool uMultiScatter;
uniform bool uDominantDirection;
uniform highp samplerCube uPrefiltered;
uniform highp samplerCube uIrradianceCube;
uniform bool uIrradianceFromSH;
uniform vec3 uSH[9];
uniform highp sampler2D uDfgLut;
uniform float uDfgLutSize;
uniform highp sampler2D uIblEnergyTable;
uniform float uEnergyLossAvg;
uniform highp sampler2D uDiffuseFresnel;

layout(location = 0) out highp vec4 outColor;

void main() {
  SurfaceHit s = traceScene(gl_FragCoord.xy);
  if (!s.hit) {
    outColor = vec4(0.0);
    return;
  }
  Material m = Material(uAlbedo, uMetallic, uRoughness);
  float roughness = clamp(uRoughness, 0.0, 1.0);
  // Filament's guard (shaders/src/common_lighting.fs): n.v clamped away from 0 at silhouettes.
  float NdotV = max(dot(s.n, s.v), TABLE_MIN_NDOTV);
  vec3 R = reflect(-s.v, s.n);
  vec3 dfg = dfgLookup(uDfgLut, uDfgLutSize, NdotV, roughness);
  if (uDominantDirection) R = specularDominantDirection(s.n, R, dfg.z);
  IblLighting L;
  L.prefiltered = textureLod(uPrefiltered, R, roughnessToLod(roughness)).rgb;
  L.irradiance = uIrradianceFromSH ? max(shIrradiance(uSH, s.n), 0.0) : texture(uIrradianceCube, s.n).rgb;
  L.dfg = dfg.xy;
  L.energyLossV = lookupEnergyAndLoss(uIblEnergyTable, NdotV, roughness).y;
  L.energyLossAvg = uEnergyLossAvg;
  L.diffuseFresnel = diffuseFresnelLookup(uDiffuseFresnel, NdotV);
  outColor = vec4(splitSumShade(m, L, uMultiScatter), 1.0);
}
