// Where the split-sum (DFG) LUT keeps its values and how a lookup reaches them: the one mapping
// for its writer (shaders/lut/dfgLut.frag) and every reader (the furnace's fast path, the IBL's
// split sum and LUT view). Twin of tableNdotV / tableRoughness in src/brdf/integrate/lutCoords.ts.
// Texel (i, j) of an N x N table holds the value at n.v = i / (N - 1), roughness = j / (N - 1),
// the node layout of the TS tables (splitSumTable, energyTable), so both ends are nodes rather
// than half a texel inside them. A texture coordinate u (N - 1) / N + 0.5 / N puts 0 and 1 on the
// centres of the edge texels, and a bilinear read between them interpolates the nodes (three.js
// uses the same remap for its LTC tables, lights_physical_pars_fragment.glsl.js, LTC_Uv).

// #region tableNodes
// The n.v of table column i and the roughness of row j (floored at TABLE_MIN_NDOTV, where the
// BRDF is still non-zero, and at MIN_ROUGHNESS, where alphaFromRoughness floors it anyway).
float tableNdotV(int i, int size) {
  return max(float(i) / float(size - 1), TABLE_MIN_NDOTV);
}
float tableRoughness(int j, int size) {
  return max(float(j) / float(size - 1), MIN_ROUGHNESS);
}
// #endregion tableNodes

// #region dfgLookup
// The texture coordinate of (n.v, roughness) on a LUT of `size` texels: the remap above.
vec2 dfgLutUv(float NdotV, float roughness, vec2 size) {
  return clamp(vec2(NdotV, roughness), 0.0, 1.0) * (size - 1.0) / size + 0.5 / size;
}

// The DFG LUT at (n.v, roughness), bilinear by the texture unit (the LUT is linear-filtered):
// (scale A, bias B, dominant-direction mix t) on a lutSize x lutSize table.
vec3 dfgLookup(highp sampler2D lut, float lutSize, float NdotV, float roughness) {
  return texture(lut, dfgLutUv(NdotV, roughness, vec2(lutSize))).rgb;
}
// #endregion dfgLookup
