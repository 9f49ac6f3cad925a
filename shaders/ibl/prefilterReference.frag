// Ground truth of the prefiltered chain (for the benchmark): the integral the prefilter estimates,
//   P(R) = integral L(l) p(l) (R.l)+ dl / integral p(l) (R.l)+ dl,  p(l) = D(h) / 4 (v = n = R),
// with the environment itself (the equirect, piecewise constant) and many samples: the numerator
// by two techniques, GGX normals (the lobe) and the environment by luminance, combined with the
// balance heuristic (Veach and Guibas 1995), so a small sun is found at every roughness; the
// denominator, smooth, by the lobe alone. Fragment (k, m): direction k of uDirections, mip m
// (roughness lodToRoughness(m), common.glsl).
#include "brdf/D_GGX.glsl"
#include "brdf/integrate/samplers.glsl"
#include "brdf/roughness.glsl"
#include "ibl/common.glsl"
#include "ibl/rotatedSobol.glsl"
#include "ibl/envSampling.glsl"

uniform highp sampler2D uDirections; // RGBA32F, K x 1: unit directions R
uniform int uSamples;

layout(location = 0) out highp vec4 outColor;

float lobePdf(vec3 R, vec3 l, float alpha) {
  vec3 h = normalize(R + l);
  float NdotH = dot(R, h);
  if (NdotH <= 0.0) return 0.0;
  vec3 c = cross(R, h);
  return D_GGX(NdotH, dot(c, c), alpha) * 0.25;
}

void main() {
  vec3 R = normalize(texelFetch(uDirections, ivec2(int(gl_FragCoord.x), 0), 0).xyz);
  float alpha = alphaFromRoughness(lodToRoughness(floor(gl_FragCoord.y)));
  vec2 rot = rotationFromSeed(pcgHash(uint(gl_FragCoord.x) * 7919u + uint(gl_FragCoord.y)));
  vec3 numerator = vec3(0.0);
  float denominator = 0.0;
  for (int i = 0; i < uSamples; i++) {
    vec2 u = fract(sobol2D(uint(i)) + rot);
    // Technique 1: the lobe.
    vec3 h = toWorld(sampleGGX_NDF(u, alpha), R);
    vec3 l = 2.0 * dot(R, h) * h - R;
    float cosine = dot(R, l);
    if (cosine > 0.0) {
      float p = lobePdf(R, l, alpha);
      vec3 L = environmentRadiance(l);
      float pe = luminance(L) / uEnvNorm;
      numerator += L * cosine * p / (p + pe);
      denominator += cosine;
    }
    // Technique 2: the environment.
    ivec2 texel;
    vec3 le = sampleEnvironment(fract(u.yx + rot.yx), texel);
    float ce = dot(R, le);
    if (ce > 0.0) {
      vec3 Le = texelFetch(uEquirect, texel, 0).rgb;
      float pe = luminance(Le) / uEnvNorm;
      float p = lobePdf(R, le, alpha);
      if (pe > 0.0) numerator += Le * ce * p / (p + pe);
    }
  }
  // numerator / N estimates integral L p cos; denominator / N estimates integral p cos.
  outColor = vec4(denominator > 0.0 ? numerator / denominator : vec3(0.0), 1.0);
}
