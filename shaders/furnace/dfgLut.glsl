// Addressing of the split-sum DFG LUT of src/gl/lut/dfgLut.ts (shaders/ibl/dfgLut.frag): texel
// (i, j) holds (scale, bias) at n.v = i / (N - 1), roughness = j / (N - 1), so the coordinate
// u (N - 1) / N + 0.5 / N puts 0 and 1 on the centres of the edge texels and a bilinear fetch
// returns the table's nodes exactly there (three.js uses the same remap for its LTC tables).

// #region dfgLutUv
vec2 dfgLutUv(float NdotV, float roughness, ivec2 size) {
  vec2 n = vec2(size);
  return vec2(clamp(NdotV, 0.0, 1.0), clamp(roughness, 0.0, 1.0)) * (n - 1.0) / n + 0.5 / n;
}

// (scale, bias) at (n.v, roughness), bilinear by the texture unit (the LUT is linear-filtered).
vec2 sampleDfgLut(highp sampler2D lut, float NdotV, float roughness) {
  return texture(lut, dfgLutUv(NdotV, roughness, textureSize(lut, 0))).xy;
}
// #endregion dfgLutUv
