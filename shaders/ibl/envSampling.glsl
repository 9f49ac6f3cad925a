// Importance sampling of an equirectangular environment by its luminance (the piecewise-constant
// 2D distribution of Pharr, Jakob, Humphreys, "Physically Based Rendering", 4th ed., sec. A.5 and
// 12.5: a marginal over rows, a conditional over the texels of each row). A texel's probability
// is luminance x solid angle / Z (Z = sum of both over the map, uEnvNorm); inside the texel the
// direction is uniform in solid angle (uniform in longitude and in sin(latitude)), so the density
// per steradian is luminance(L(l)) / Z. Tables: src/gl/ibl/equirect.ts (buildSamplingTables).

uniform highp sampler2D uEquirect;       // RGBA32F radiance, texelFetch only
uniform highp sampler2D uMarginalCdf;    // R32F, H x 1: P(row <= j)
uniform highp sampler2D uConditionalCdf; // R32F, W x H: P(column <= i | row j)
uniform float uEnvNorm;                  // Z = sum luminance x solid angle

vec3 environmentRadiance(vec3 d) {
  ivec2 size = textureSize(uEquirect, 0);
  return texelFetch(uEquirect, equirectTexel(d, size), 0).rgb;
}

float environmentPdf(vec3 d) {
  return luminance(environmentRadiance(d)) / uEnvNorm;
}

// Smallest k in [0, n) with cdf[k] > u (cdf[n - 1] = 1), and where u falls inside bin k.
int searchCdf(highp sampler2D cdf, int row, int n, float u, out float t) {
  int lo = 0;
  int hi = n - 1;
  while (lo < hi) {
    int mid = (lo + hi) / 2;
    if (texelFetch(cdf, ivec2(mid, row), 0).r > u) hi = mid;
    else lo = mid + 1;
  }
  float c0 = lo > 0 ? texelFetch(cdf, ivec2(lo - 1, row), 0).r : 0.0;
  float c1 = texelFetch(cdf, ivec2(lo, row), 0).r;
  t = c1 > c0 ? clamp((u - c0) / (c1 - c0), 0.0, 1.0) : 0.5;
  return lo;
}

// #region sampleEnvironment
// A direction from the environment's distribution, and the texel it was drawn from: callers read
// the radiance and pdf of that texel rather than looking the direction up again, because the
// direction's sin/cos are approximate on SwiftShader (tests/gpu/lut.spec.ts allows for them),
// enough to land some of the samples of a small texel (a sun) in a neighbour.
vec3 sampleEnvironment(vec2 u, out ivec2 texel) {
  ivec2 size = textureSize(uEquirect, 0);
  float tRow, tColumn;
  int j = searchCdf(uMarginalCdf, 0, size.y, u.y, tRow);
  int i = searchCdf(uConditionalCdf, j, size.x, u.x, tColumn);
  float z0 = sin((float(j) / float(size.y) - 0.5) * PI);
  float z1 = sin((float(j + 1) / float(size.y) - 0.5) * PI);
  float y = mix(z0, z1, tRow);
  float phi = ((float(i) + tColumn) / float(size.x) - 0.5) * 2.0 * PI;
  float r = sqrt(max(0.0, 1.0 - y * y));
  texel = ivec2(i, j);
  return vec3(r * cos(phi), y, r * sin(phi));
}
// #endregion sampleEnvironment
