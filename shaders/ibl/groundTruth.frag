// Ground truth for <pbr-ibl>: brute-force Monte Carlo of the same BRDF (evaluateBrdf.glsl, the
// twin of the TS reference, plus the Kulla-Conty lobe with the same tables) against the same
// environment (the equirect itself, piecewise constant), per pixel and progressive: each pass
// adds uSampleCount samples to the running sums in uPrevious (ping-pong), so the estimate at any
// moment is sum / count.
//   L_o = integral L(l) f(v, l) (n.l) dl
// Two techniques per sample (Veach and Guibas 1995, "Optimally Combining Sampling Techniques for
// Monte Carlo Rendering", the balance heuristic, one sample each):
//   (b) the BRDF: visible normals (Heitz 2018) with probability specProb, else cosine;
//   (e) the environment by luminance (envSampling.glsl);
// and each sample l weighs f L cos / (p_b(l) + p_e(l)). Unbiased for any specProb > 0 where the
// specular lobe lives; the estimate converges to the integral, noise ~ 1 / sqrt(count).
// Output: rgb = sum of the per-sample estimates, a = sum of their squared luminance (for the
// standard error of the mean that the widget reports).
#include "brdf/evaluateBrdf.glsl"
#include "ibl/common.glsl"
#include "ibl/scene.glsl"
#include "ibl/rotatedSobol.glsl"
#include "ibl/envSampling.glsl"
#include "ibl/irradiance.glsl"

uniform highp sampler2D uPrevious;
uniform int uSampleStart;
uniform int uSampleCount;
uniform vec3 uAlbedo;
uniform float uMetallic;
uniform float uRoughness;
uniform bool uMultiScatter;
uniform highp sampler2D uIblEnergyTable;
uniform float uEnergyLossAvg;
uniform uint uSeed;

layout(location = 0) out highp vec4 outColor;

struct Shading {
  Material m;
  vec3 n;
  vec3 v;
  float NdotV;
  float alpha;
  float specProb;
  float lossV;
  vec3 Fms;
};

// f(v, l) (n.l): the reference BRDF; its Kulla-Conty lobe is added here (evaluateBrdf.glsl's
// multiScatterLobeAt) with 1 - E_avg (a uniform from the TS table), F_ms and 1 - E(n.v) hoisted
// out of the loop instead of recomputed per sample.
vec3 brdfCosine(Shading s, vec3 l) {
  float NdotL = dot(s.n, l);
  if (NdotL <= 0.0) return vec3(0.0);
  BrdfValue f = evaluateBrdf(s.m, s.n, s.v, l);
  vec3 specular = f.specular;
  if (uMultiScatter) specular += multiScatterLobeAt(uIblEnergyTable, s.lossV, uEnergyLossAvg, s.Fms, NdotL, s.m.roughness);
  return (f.diffuse + specular) * NdotL;
}

// Density of l under the visible-normal sampler: G1(v) D(h) / (4 n.v), the density of h
// (Heitz 2018, eq. 3) times the reflection Jacobian 1 / (4 v.h).
float vndfPdf(Shading s, vec3 l) {
  vec3 h = normalize(s.v + l);
  float NdotH = dot(s.n, h);
  if (NdotH <= 0.0 || dot(s.v, h) <= 0.0) return 0.0;
  vec3 c = cross(s.n, h);
  return G1_Smith(s.NdotV, s.alpha) * D_GGX(NdotH, dot(c, c), s.alpha) / (4.0 * s.NdotV);
}

float brdfPdf(Shading s, vec3 l) {
  float cosine = max(dot(s.n, l), 0.0) * INV_PI;
  return s.specProb * vndfPdf(s, l) + (1.0 - s.specProb) * cosine;
}

vec3 sampleBrdf(Shading s, vec2 u) {
  if (u.x < s.specProb) {
    u.x /= s.specProb;
    vec3 t, b;
    orthonormalBasis(s.n, t, b);
    vec3 vLocal = vec3(dot(s.v, t), dot(s.v, b), s.NdotV);
    vec3 h = toWorld(sampleGGX_VNDF(vLocal, u, s.alpha), s.n);
    return reflect(-s.v, h);
  }
  u.x = (u.x - s.specProb) / (1.0 - s.specProb);
  return toWorld(sampleCosineHemisphere(u), s.n);
}

// Share of the BRDF samples given to the specular lobe: its Fresnel weight at n.v against the
// diffuse albedo, kept within [0.1, 0.9] while both lobes exist.
float specularProbability(Material m, float NdotV) {
  vec3 F0 = specularF0(m);
  float spec = luminance(F_Schlick(NdotV, F0));
  float diff = luminance((1.0 - clamp(m.metallic, 0.0, 1.0)) * m.albedo * (1.0 - F0));
  if (diff <= 0.0) return 1.0;
  return clamp(spec / (spec + diff), 0.1, 0.9);
}

void main() {
  vec4 previous = texelFetch(uPrevious, ivec2(gl_FragCoord.xy), 0);
  SurfaceHit hit = traceScene(gl_FragCoord.xy);
  float NdotV = hit.hit ? dot(hit.n, hit.v) : 0.0;
  if (NdotV <= 0.0) {
    outColor = previous;
    return;
  }
  Shading s;
  s.m = Material(uAlbedo, uMetallic, uRoughness);
  s.n = hit.n;
  s.v = hit.v;
  s.NdotV = NdotV;
  s.alpha = alphaFromRoughness(clamp(uRoughness, 0.0, 1.0));
  s.specProb = specularProbability(s.m, NdotV);
  s.lossV = lookupEnergyAndLoss(uIblEnergyTable, NdotV, s.m.roughness).y;
  s.Fms = F_ms_KullaConty(specularF0(s.m), 1.0 - uEnergyLossAvg);

  uint pixel = uint(gl_FragCoord.x) + 65536u * uint(gl_FragCoord.y);
  vec2 rotB = rotationFromSeed(pcgHash(pixel) ^ uSeed);
  vec2 rotE = rotationFromSeed(pcgHash(pixel ^ 0x68e31da4u) ^ uSeed);
  vec3 sum = vec3(0.0);
  float sumSq = 0.0;
  for (int k = 0; k < uSampleCount; k++) {
    vec2 base = sobol2D(uint(uSampleStart + k));
    vec3 x = vec3(0.0);
    vec3 lb = sampleBrdf(s, fract(base + rotB));
    float pb = brdfPdf(s, lb);
    if (pb > 0.0) x += brdfCosine(s, lb) * environmentRadiance(lb) / (pb + environmentPdf(lb));
    ivec2 texel;
    vec3 le = sampleEnvironment(fract(base + rotE), texel);
    vec3 Le = texelFetch(uEquirect, texel, 0).rgb;
    float pe = luminance(Le) / uEnvNorm;
    if (pe > 0.0) x += brdfCosine(s, le) * Le / (pe + brdfPdf(s, le));
    sum += x;
    float y = luminance(x);
    sumSq += y * y;
  }
  outColor = previous + vec4(sum, sumSq);
}
