// Diffuse irradiance by cosine convolution: E(n) = integral L(l) (n.l) dl, estimated with
// cosine-distributed directions (pdf (n.l) / pi; Malley's method, Pharr, Jakob, Humphreys,
// "Physically Based Rendering", 4th ed., sec. A.5.3), so E = pi mean(L(l_k)). With filtered
// importance sampling each direction reads the source mip matching 1 / (N pdf) (fisLod).
// Compare sh9.glsl: the same quantity from nine numbers.
#include "brdf/integrate/hammersley.glsl"
#include "brdf/integrate/samplers.glsl"
#include "ibl/common.glsl"

// #region irradianceConvolution
vec3 irradianceConvolution(highp samplerCube env, float sourceSize, vec3 n, int samples, bool fis) {
  vec3 sum = vec3(0.0);
  for (int i = 0; i < samples; i++) {
    vec3 local = sampleCosineHemisphere(hammersley(i, samples));
    float lod = fis ? fisLod(local.z * INV_PI, float(samples), sourceSize) : 0.0;
    sum += textureLod(env, toWorld(local, n), lod).rgb;
  }
  return PI * sum / float(samples);
}
// #endregion irradianceConvolution
