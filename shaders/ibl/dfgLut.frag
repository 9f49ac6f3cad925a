// The split-sum DFG LUT (Karis 2013, "Real Shading in Unreal Engine 4"): texel (i, j) holds
// (scale, bias) at n.v = i / (N - 1), roughness = j / (N - 1), the node layout of the TS tables
// (splitSumTable, energyTable), so sampling it at u (N - 1) / N + 0.5 / N reaches both edges.
// Defines: DFG_LUT_SIZE (N), SPLIT_SUM_SAMPLES, SPLIT_SUM_STRATEGY (STRATEGY_NDF | STRATEGY_VNDF),
// BRDF_GEOMETRY (a LUT must match the shader's G).
#include "brdf/integrate/splitSum.glsl"

layout(location = 0) out highp vec4 outScaleBias;

void main() {
  ivec2 p = ivec2(gl_FragCoord.xy);
  float NdotV = tableNdotV(p.x, DFG_LUT_SIZE);
  float roughness = tableRoughness(p.y, DFG_LUT_SIZE);
  outScaleBias = vec4(splitSumMonteCarlo(NdotV, roughness, SPLIT_SUM_SAMPLES), 0.0, 1.0);
}
