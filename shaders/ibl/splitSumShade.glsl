// The split-sum image-based lighting of one surface point (Karis 2013, "Real Shading in Unreal
// Engine 4", eq. 8): the lighting integral of the specular lobe splits into the prefiltered
// environment P (prefilter.glsl) times the environment BRDF F0 A + F90 B (the DFG LUT,
// shaders/lut/dfgLut.frag, read by dfgLookup), with A = scale and B = bias:
//   integral L f_spec cos dl  ~  P(R, r) (F0 A(n.v, r) + F90 B(n.v, r)),   F90 = 1.
// Multiple scattering (Kulla and Conty 2017, sec. "Multiple scattering"): the Kulla-Conty lobe
// f_ms = F_ms (1 - E(v)) (1 - E(l)) / (pi (1 - E_avg)) integrates over a uniform environment to
// F_ms (1 - E(v)) L; under any environment we use the irradiance for its broad, cosine-like lobe:
//   integral L f_ms cos dl  ~  F_ms (1 - E(v)) E(n) / pi.
// Diffuse (Lambert with the (1 - F) weight of src/brdf/evaluateBrdf.ts): with Schlick's F,
// 1 - F = (1 - F0)(1 - Fc), Fc = (1 - v.h)^5, so
//   integral L (1 - F) c_diff / pi cos dl  ~  c_diff (1 - F0)(1 - c(n.v)) E(n) / pi,
//   c(mu) = integral Fc cos / pi dl (src/gl/ibl/diffuseFresnel.ts),
// exact in a uniform environment, like every other term here.
#include "brdf/evaluateBrdf.glsl"
#include "brdf/integrate/lutCoords.glsl"
#include "ibl/common.glsl"

// #region dominantDirection
// Where to read the prefiltered map: the mirror direction R for a smooth surface, bent toward the
// normal as roughness grows and the view grazes, because the real lobe (shadowed below the
// horizon) leans that way (Lagarde and de Rousiers 2014, "Moving Frostbite to Physically Based
// Rendering 3.0", sec. 4.9.3). Filament and three.js bend by t = alpha^2 at every view; here t
// comes from the LUT's third channel, fitted per n.v and roughness so that the prefilter's lobe
// is closest in L2 to the true one (dominantDirectionMix, src/brdf/integrate/dominantDirection.ts).
vec3 specularDominantDirection(vec3 n, vec3 R, float t) {
  return normalize(mix(R, n, t));
}
// #endregion dominantDirection

// c(n.v) by linear interpolation between the nodes mu_i = i / (N - 1) (twin of
// lookupDiffuseFresnel in src/gl/ibl/diffuseFresnel.ts).
float diffuseFresnelLookup(highp sampler2D table, float NdotV) {
  float x = clamp(NdotV, 0.0, 1.0) * float(IBL_DIFFUSE_FRESNEL_SIZE - 1);
  int i0 = min(IBL_DIFFUSE_FRESNEL_SIZE - 2, int(floor(x)));
  float t = x - float(i0);
  return mix(texelFetch(table, ivec2(i0, 0), 0).r, texelFetch(table, ivec2(i0 + 1, 0), 0).r, t);
}

struct IblLighting {
  vec3 prefiltered;     // P(R, roughness)
  vec3 irradiance;      // E(n), SH or convolution
  vec2 dfg;             // (A, B) at (n.v, roughness)
  float energyLossV;    // 1 - E(v) from the energy table
  float energyLossAvg;  // 1 - E_avg
  float diffuseFresnel; // c(n.v)
};

// #region splitSumShade
vec3 splitSumShade(Material m, IblLighting L, bool multiScatter) {
  vec3 F0 = specularF0(m);
  float metallic = clamp(m.metallic, 0.0, 1.0);
  vec3 specular = L.prefiltered * (F0 * L.dfg.x + L.dfg.y); // F90 = 1
  if (multiScatter) {
    specular += F_ms_KullaConty(F0, 1.0 - L.energyLossAvg) * L.energyLossV * L.irradiance * INV_PI;
  }
  vec3 diffuse = (1.0 - metallic) * m.albedo * (1.0 - F0) * (1.0 - L.diffuseFresnel) * L.irradiance * INV_PI;
  return diffuse + specular;
}
// #endregion splitSumShade
