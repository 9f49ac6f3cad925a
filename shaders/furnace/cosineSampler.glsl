// Cosine-weighted hemisphere sampling around n = +z by Malley's method (uniform disk, lifted):
// pdf = cos(theta) / pi (Pharr, Jakob, Humphreys, pbrt 4th ed., sec. A.5.3). Twin of
// sampleCosineHemisphere in src/brdf/integrate/samplers.ts (GLSL lives here until
// shaders/brdf/integrate/samplers.glsl has it).

// #region sampleCosineHemisphere
vec3 sampleCosineHemisphere(vec2 u) {
  float r = sqrt(u.x);
  float phi = 2.0 * PI * u.y;
  return vec3(r * cos(phi), r * sin(phi), sqrt(max(0.0, 1.0 - u.x)));
}
// #endregion sampleCosineHemisphere
