// A procedural normal map (no texture to load) and the tangent frame to apply it, for the
// normal-mapping lesson. Which of them a material uses (NORMAL_MAP: none, the correct
// tangent-space mapping, or the classic mistake of using the tangent-space normal as a
// world-space normal) is chosen in shaders/lesson/surface.glsl.

// #region bumpNormal
// Tangent-space normal of a grid of round bumps: in each cell, inside radius BUMP_RADIUS, the
// normal of a spherical cap tilted by up to asin(BUMP_TILT); flat (0, 0, 1) between bumps.
const float BUMP_RADIUS = 0.4;
const float BUMP_TILT = 0.6;

vec3 bumpNormal(vec2 uv, vec2 cells) {
  vec2 c = fract(uv * cells) - 0.5;
  float r = length(c) / BUMP_RADIUS;
  if (r >= 1.0) return vec3(0.0, 0.0, 1.0);
  vec2 slope = c / BUMP_RADIUS * BUMP_TILT;
  return vec3(slope, sqrt(1.0 - dot(slope, slope)));
}
// #endregion bumpNormal

// #region cotangentFrame
// Tangent frame from screen-space derivatives, no precomputed tangents: Schueler 2006,
// "Normal Mapping without Precomputed Tangents" (ShaderX5, ch. 2.6), the cotangent frame
// T = dp2perp du1 + dp1perp du2, B = dp2perp dv1 + dp1perp dv2, scaled by its largest length.
mat3 cotangentFrame(vec3 N, vec3 p, vec2 uv) {
  vec3 dp1 = dFdx(p);
  vec3 dp2 = dFdy(p);
  vec2 duv1 = dFdx(uv);
  vec2 duv2 = dFdy(uv);
  vec3 dp2perp = cross(dp2, N);
  vec3 dp1perp = cross(N, dp1);
  vec3 T = dp2perp * duv1.x + dp1perp * duv2.x;
  vec3 B = dp2perp * duv1.y + dp1perp * duv2.y;
  float scale = inversesqrt(max(max(dot(T, T), dot(B, B)), 1e-30));
  return mat3(T * scale, B * scale, N);
}
// #endregion cotangentFrame
