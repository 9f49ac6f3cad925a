// The furnace's fast path: what a real-time renderer computes for the same spheres in a uniform
// environment L_env = uRadiance, from tables instead of integrals.
// - Specular, single scattering: the split sum (Karis 2013, "Real Shading in Unreal Engine 4",
//   eq. 8): F0 scale + bias, (scale, bias) from the GPU-generated DFG LUT (src/gl/lut/dfgLut.ts).
//   The prefiltered environment of a uniform furnace is uRadiance itself.
// - Specular, multiple scattering (BRDF_MULTI_SCATTER): the Kulla-Conty lobe integrates with the
//   cosine to F_ms (1 - E(v)) exactly (Kulla and Conty 2017, "Revisiting Physically Based Shading
//   at Imageworks"), with E and E_avg from the same energy table as evaluateBrdf
//   (src/gl/material/energyTexture.ts) and F_ms from shaders/brdf/multiScatter.glsl.
// - Diffuse: c_diff (1 - E_spec) times the irradiance / pi, E_spec = F0 scale + bias (Filament,
//   shaders/src/light_indirect.fs, evaluateIBL: Fd = diffuseColor * irradiance * (1 - E)).
// Truth and fast path share only the BRDF's definition: the LUT comes from GGX sampling of the
// split-sum integrand, the energy table from TS quadrature; so the furnace tests both tables.
#include "brdf/evaluateBrdf.glsl"
#include "furnace/sphere.glsl"
#include "brdf/integrate/lutCoords.glsl"

uniform highp sampler2D uDfgLut;
uniform float uRadiance;
uniform vec3 uAlbedo;
uniform float uRoughness[FURNACE_MAX_COLUMNS];
uniform float uMetallic[FURNACE_MAX_ROWS];
uniform int uRows;
uniform int uCell;                 // pixels per cell side (odd)

layout(location = 0) out highp vec4 outRadiance;

void main() {
  FurnacePixel s = furnacePixel(ivec2(gl_FragCoord.xy), uCell, uRows);
  if (!s.inside) {
    outRadiance = vec4(vec3(uRadiance), 0.0);
    return;
  }
  float roughness = clamp(uRoughness[s.column], 0.0, 1.0);
  float metallic = clamp(uMetallic[s.row], 0.0, 1.0);
  Material m = Material(uAlbedo, metallic, roughness);
  vec3 F0 = specularF0(m);
  vec2 dfg = dfgLookup(uDfgLut, float(textureSize(uDfgLut, 0).x), s.NdotV, roughness).xy;
  vec3 single = F0 * dfg.x + dfg.y;
  vec3 L = single + (1.0 - metallic) * uAlbedo * (1.0 - single);
#if BRDF_MULTI_SCATTER
  float lossV = lookupEnergyAndLoss(uEnergyTable, s.NdotV, roughness).y; // 1 - E(v)
  float lossAvg = lookupEnergyLost(uEnergyTable, roughness);             // 1 - E_avg
  L += F_ms_KullaConty(F0, 1.0 - lossAvg) * lossV;
#endif
  outRadiance = vec4(L * uRadiance, s.NdotV);
}
