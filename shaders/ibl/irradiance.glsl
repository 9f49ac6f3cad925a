// Diffuse irradiance by cosine convolution: E(n) = integral L(l) (n.l) dl, estimated with
// cosine-distributed directions (pdf (n.l) / pi; Malley's method, Pharr, Jakob, Humphreys,
// "Physically Based Rendering", 4th ed., sec. A.5.3), so E = pi mean(L(l_k)). With filtered
// importance sampling each direction reads the source mip matching 1 / (N pdf) (fisLod).
// Compare sh9.glsl: the same quantity from nine numbers.
#include "brdf/integrate/hammersley.glsl"
#include "ibl/common.glsl"

// #region sampleCosineHemisphere
// Malley's method: a uniform point on the unit disc (polar: r = sqrt(u1), phi = 2 pi u2) lifted
// to the hemisphere around +z. Twin of sampleCosineHemisphere in src/brdf/integrate/samplers.ts.
vec3 sampleCosineHemisphere(vec2 u) {
  float r = sqrt(u.x);
  float phi = 2.0 * PI * u.y;
  return vec3(r * cos(phi), r * sin(phi), sqrt(max(0.0, 1.0 - u.x)));
}
// #endregion sampleCosineHemisphere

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
