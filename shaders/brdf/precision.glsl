// Precision helpers shared by the twins (GLSL side of src/brdf/precision.ts).
// BRDF_MEDIUMP is written by the loader (1 when the fragment stage is `precision mediump float`).

// #region saturateMediump
// Filament (shaders/src/common_math.fs, saturateMediump): clamp to the largest finite half so a
// mediump product cannot overflow to infinity; identity in highp. Twin of Arith.saturate.
float saturateMediump(float x) {
#if BRDF_MEDIUMP
  return min(x, MEDIUMP_FLT_MAX);
#else
  return x;
#endif
}
// #endregion saturateMediump

// The smallest perceptual roughness this precision honours (twin of minRoughnessFor):
// alpha^2 = r^4 must stay a normal fp16 number in mediump.
#if BRDF_MEDIUMP
#define MIN_ROUGHNESS_FOR_PRECISION MIN_ROUGHNESS_MEDIUMP
#else
#define MIN_ROUGHNESS_FOR_PRECISION MIN_ROUGHNESS
#endif
