// Samplers of directions around n = +z: cosine-weighted (diffuse lobes) and GGX half vectors.
// Twin of sampleCosineHemisphere, sampleGGX_NDF and sampleGGX_VNDF in src/brdf/integrate/samplers.ts.

// #region sampleCosineHemisphere
// Malley's method: a uniform point on the unit disc (polar: r = sqrt(u1), phi = 2 pi u2) lifted
// to the hemisphere around +z; pdf = cos(theta) / pi (Pharr, Jakob, Humphreys, "Physically Based
// Rendering", 4th ed., sec. A.5.3).
vec3 sampleCosineHemisphere(vec2 u) {
  float r = sqrt(u.x);
  float phi = 2.0 * PI * u.y;
  return vec3(r * cos(phi), r * sin(phi), sqrt(max(0.0, 1.0 - u.x)));
}
// #endregion sampleCosineHemisphere

// #region sampleGGX_NDF
// Walter et al. 2007, "Microfacet Models for Refraction through Rough Surfaces", eq. 35-36:
// cos^2 theta = (1 - u1) / (1 + (a^2 - 1) u1); pdf of h = D(h) (n.h).
vec3 sampleGGX_NDF(vec2 u, float alpha) {
  float a2 = alpha * alpha;
  float cos2 = (1.0 - u.x) / (1.0 + (a2 - 1.0) * u.x);
  float cosTheta = sqrt(cos2);
  float sinTheta = sqrt(max(0.0, 1.0 - cos2));
  float phi = 2.0 * PI * u.y;
  return vec3(sinTheta * cos(phi), sinTheta * sin(phi), cosTheta);
}
// #endregion sampleGGX_NDF

// #region sampleGGX_VNDF
// Heitz 2018, "Sampling the GGX Distribution of Visible Normals", JCGT 7(4), listing 1
// (isotropic alpha); pdf of h = G1(v) max(0, v.h) D(h) / (n.v) (ibid., eq. 3).
vec3 sampleGGX_VNDF(vec3 v, vec2 u, float alpha) {
  vec3 vh = normalize(vec3(alpha * v.x, alpha * v.y, v.z));
  float lensq = vh.x * vh.x + vh.y * vh.y;
  // v parallel to n: any tangent will do (the frame is otherwise undefined).
  vec3 t1 = lensq > 0.0 ? vec3(-vh.y, vh.x, 0.0) * inversesqrt(lensq) : vec3(1.0, 0.0, 0.0);
  vec3 t2 = cross(vh, t1);
  float r = sqrt(u.x);
  float phi = 2.0 * PI * u.y;
  float p1 = r * cos(phi);
  float s = 0.5 * (1.0 + vh.z);
  float p2 = (1.0 - s) * sqrt(max(0.0, 1.0 - p1 * p1)) + s * r * sin(phi);
  float p3 = sqrt(max(0.0, 1.0 - p1 * p1 - p2 * p2));
  vec3 nh = p1 * t1 + p2 * t2 + p3 * vh;
  return normalize(vec3(alpha * nh.x, alpha * nh.y, max(0.0, nh.z)));
}
// #endregion sampleGGX_VNDF
