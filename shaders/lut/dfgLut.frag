// The split-sum DFG LUT (Karis 2013, "Real Shading in Unreal Engine 4"): texel (i, j) holds
// (scale, bias) and the fitted dominant-direction mix t (dominantDirection.glsl) at the nodes of
// brdf/integrate/lutCoords.glsl (tableNdotV, tableRoughness), which dfgLookup reads back.
// Defines (dfgLutDefines, src/gl/lut/defines.ts): DFG_LUT_SIZE (N), SPLIT_SUM_SAMPLES,
// SPLIT_SUM_STRATEGY (STRATEGY_NDF | STRATEGY_VNDF | STRATEGY_VNDF_CLIPPED, the last with
// SPLIT_SUM_ORDER and its Gauss-Legendre rule), DFG_LUT_DOMINANT_DIRECTION with the dominant
// direction's rule (else the third channel is 0), BRDF_GEOMETRY (a LUT must match the shader's G).
#include "brdf/integrate/splitSum.glsl"
#include "brdf/integrate/lutCoords.glsl"
#include "brdf/D_GGX.glsl"
#include "brdf/integrate/dominantDirection.glsl"

layout(location = 0) out highp vec4 outLut; // (scale, bias, dominant-direction mix t, 1)

void main() {
  ivec2 p = ivec2(gl_FragCoord.xy);
  float NdotV = tableNdotV(p.x, DFG_LUT_SIZE);
  float roughness = tableRoughness(p.y, DFG_LUT_SIZE);
#if SPLIT_SUM_STRATEGY == STRATEGY_VNDF_CLIPPED
  vec2 scaleBias = splitSumClipped(NdotV, roughness);
#else
  vec2 scaleBias = splitSumMonteCarlo(NdotV, roughness, SPLIT_SUM_SAMPLES);
#endif
#ifdef DFG_LUT_DOMINANT_DIRECTION
  outLut = vec4(scaleBias, dominantDirectionMix(NdotV, roughness), 1.0);
#else
  outLut = vec4(scaleBias, 0.0, 1.0);
#endif
}
