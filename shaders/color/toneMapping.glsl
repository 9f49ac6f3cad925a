// Display transforms applied by the material shaders, in this order: exposure, tone mapping,
// sRGB encoding. Ids TONE_MAPPING_* are generated defines (src/gl/core/glslConstants.ts) from
// src/gl/core/toneMapping.ts (uToneMapping is a uniform, so switching the curve never compiles a program).

// #region toneMapping
// Reinhard, Stark, Shirley, Ferwerda 2002, "Photographic Tone Reproduction for Digital Images",
// eq. 3: L / (1 + L), per channel.
vec3 toneMapReinhard(vec3 x) {
  return x / (1.0 + x);
}

// Narkowicz 2015, "ACES Filmic Tone Mapping Curve" (blog post): the rational fit
// x (2.51 x + 0.03) / (x (2.43 x + 0.59) + 0.14) of the ACES RRT + ODT, clamped to [0, 1].
vec3 toneMapACES(vec3 x) {
  return clamp(x * (2.51 * x + 0.03) / (x * (2.43 * x + 0.59) + 0.14), 0.0, 1.0);
}

vec3 toneMap(vec3 x, int curve) {
  if (curve == TONE_MAPPING_REINHARD) return toneMapReinhard(x);
  if (curve == TONE_MAPPING_ACES) return toneMapACES(x);
  return x;
}

// IEC 61966-2-1:1999 (sRGB), the encoding transfer function, on [0, 1].
vec3 encodeSRGB(vec3 linear) {
  vec3 c = clamp(linear, 0.0, 1.0);
  vec3 lo = 12.92 * c;
  vec3 hi = 1.055 * pow(c, vec3(1.0 / 2.4)) - 0.055;
  return mix(hi, lo, vec3(lessThanEqual(c, vec3(0.0031308))));
}
// #endregion toneMapping
