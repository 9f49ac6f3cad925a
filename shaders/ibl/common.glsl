// Directions shared by every IBL pass: cube-map faces, the equirectangular (latitude-longitude)
// mapping, a tangent frame, and the two mip-level rules (roughness -> lod, sample pdf -> lod).
// Constants (IBL_*) are generated defines (src/gl/core/glslConstants.ts) from src/gl/ibl/constants.ts.
#include "brdf/integrate/basis.glsl"

// #region cubeFaceDirection
// Direction of the point (sc, tc) in [-1, 1]^2 of cube face `face` (0..5 = +x, -x, +y, -y, +z, -z):
// the inverse of the face selection in OpenGL ES 3.0.6, sec. 3.8.10, table 3.21
// (+x: sc = -rz, tc = -ry; +y: sc = rx, tc = rz; +z: sc = rx, tc = -ry; ...), so a texel
// rendered here is the texel a samplerCube lookup in that direction reads.
vec3 cubeFaceDirection(int face, vec2 st) {
  if (face == 0) return vec3(1.0, -st.y, -st.x);
  if (face == 1) return vec3(-1.0, -st.y, st.x);
  if (face == 2) return vec3(st.x, 1.0, st.y);
  if (face == 3) return vec3(st.x, -1.0, -st.y);
  if (face == 4) return vec3(st.x, -st.y, 1.0);
  return vec3(-st.x, -st.y, -1.0);
}

// Solid angle of a small square of side `side` centred at (sc, tc) on a cube face at distance 1:
// the area element dA cos(theta) / r^2 = dA / (1 + sc^2 + tc^2)^(3/2) (Driscoll 2012, "Cubemap
// Texel Solid Angle"), exact to O(side^2) relative. The exact antiderivative
// atan(x y / sqrt(x^2 + y^2 + 1)) is not used: differences of atan values for a texel's small
// solid angle need the atan to far more digits than SwiftShader's approximate atan has.
float cubeTexelSolidAngle(vec2 st, float side) {
  float r2 = 1.0 + dot(st, st);
  return side * side / (r2 * sqrt(r2));
}

// Unit direction through the centre of the fragment's texel on a face of side `size`.
vec3 cubeTexelDirection(int face, vec2 fragCoord, float size) {
  return normalize(cubeFaceDirection(face, fragCoord / size * 2.0 - 1.0));
}
// #endregion cubeFaceDirection

// #region equirect
// three.js's equirectUv (src/renderers/shaders/ShaderChunk/common.glsl.js), so our environment
// and three.js's PMREM see the same sky: u = atan(z, x) / (2 pi) + 1/2, v = asin(y) / pi + 1/2,
// v = 0 at the bottom row (y = -1). Twin of equirectUv in src/gl/ibl/equirect.ts.
vec2 equirectUv(vec3 d) {
  float u = atan(d.z, d.x) * (0.5 * INV_PI) + 0.5;
  float v = asin(clamp(d.y, -1.0, 1.0)) * INV_PI + 0.5;
  return vec2(u, v);
}

// Inverse of equirectUv: longitude phi = 2 pi (u - 1/2), latitude = pi (v - 1/2).
vec3 equirectDirection(vec2 uv) {
  float phi = (uv.x - 0.5) * 2.0 * PI;
  float lat = (uv.y - 0.5) * PI;
  return vec3(cos(lat) * cos(phi), sin(lat), cos(lat) * sin(phi));
}

// The texel of a width x height map that holds direction d (the map is piecewise constant).
ivec2 equirectTexel(vec3 d, ivec2 size) {
  vec2 uv = equirectUv(d);
  return clamp(ivec2(floor(uv * vec2(size))), ivec2(0), size - 1);
}
// #endregion equirect

// Local (x, y, z) around n -> world, in the orthonormal basis (t, b, n) of brdf/integrate/basis.glsl.
vec3 toWorld(vec3 local, vec3 n) {
  vec3 t, b;
  orthonormalBasis(n, t, b);
  return local.x * t + local.y * b + local.z * n;
}

// #region roughnessToLod
// Which mip of the prefiltered chain holds a roughness (Filament, shaders/src/light_indirect.fs,
// perceptualRoughnessToLod): lod = L r (2 - r), L = IBL_PREFILTER_MAX_LOD, so level m was
// filtered at r_m = 1 - sqrt(1 - m / L) (Filament's cmgen, lodToPerceptualRoughness). The
// mapping spends more levels on the low roughnesses, where the lobe changes fastest.
float roughnessToLod(float roughness) {
  float r = clamp(roughness, 0.0, 1.0);
  return IBL_PREFILTER_MAX_LOD * r * (2.0 - r);
}

float lodToRoughness(float lod) {
  return 1.0 - sqrt(max(0.0, 1.0 - lod / IBL_PREFILTER_MAX_LOD));
}
// #endregion roughnessToLod

// #region fisLod
// Filtered importance sampling (Krivanek and Colbert 2008, "Real-time Shading with Filtered
// Importance Sampling", EGSR; the same rule in Colbert and Krivanek 2007, GPU Gems 3, ch. 20):
// a sample drawn with pdf p out of N stands for the solid angle Omega_s = 1 / (N p); a texel of
// level 0 of a cube with faces w x w covers Omega_p = 4 pi / (6 w^2); read the source at
// lod = 1/2 log2(Omega_s / Omega_p) + bias (bias IBL_FIS_LOD_BIAS = 1, as Filament's cmgen), so
// each sample averages the texels around it instead of picking one. Kills the "bright dots" a
// small bright source (the sun) leaves with few samples.
float fisLod(float pdf, float samples, float sourceSize) {
  float omegaS = 1.0 / (samples * max(pdf, 1e-30));
  float omegaP = 4.0 * PI / (6.0 * sourceSize * sourceSize);
  return max(0.0, 0.5 * log2(omegaS / omegaP) + IBL_FIS_LOD_BIAS);
}
// #endregion fisLod

// Luminance of linear Rec. 709 / sRGB primaries (ITU-R BT.709-6, item 3.3), the weight of the
// environment's importance sampling (twin of luminance in src/gl/ibl/equirect.ts).
float luminance(vec3 c) {
  return dot(c, vec3(IBL_LUMA_R, IBL_LUMA_G, IBL_LUMA_B));
}
