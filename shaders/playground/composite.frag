// The playground's picture (src/gl/playground/view.ts): the reader's sphere (left half) beside
// the reference's or the difference (right half), from the two linear float targets that
// playground/sphere.frag wrote; exposure, tone mapping and sRGB as the material widget does
// (color/toneMapping.glsl). Overlays on the reader's half, where uOverlay is 1:
//   NaN or infinite -> magenta, negative (any channel) -> cyan.
// The difference: |yours - reference| summed over the channels, in false colour (black, blue,
// green, yellow, red at uDifferenceScale), the scale shown beside the picture.
#include "color/toneMapping.glsl"

uniform sampler2D uYours;
uniform sampler2D uReference;
uniform vec2 uSize;            // the canvas rectangle, pixels
uniform float uExposure;       // EV
uniform int uToneMapping;
uniform int uShowDifference;   // 0: the reference on the right, 1: the difference
uniform int uOverlay;          // 1: mark NaN/Inf and negative pixels on the reader's half
uniform float uDifferenceScale; // the difference that reaches the top of the false-colour scale

layout(location = 0) out highp vec4 outColor;

const vec3 BACKGROUND_SRGB = vec3(0.11, 0.118, 0.133); // #1c1e22, the material widget's background
const vec3 MARK_NONFINITE = vec3(1.0, 0.0, 1.0);
const vec3 MARK_NEGATIVE = vec3(0.0, 1.0, 1.0);

bool nonFinite(vec3 c) {
  return any(isnan(c)) || any(isinf(c));
}

vec3 display(vec3 linear) {
  return encodeSRGB(toneMap(linear * exp2(uExposure), uToneMapping));
}

// Black -> blue -> green -> yellow -> red over [0, 1].
vec3 falseColour(float x) {
  float t = clamp(x, 0.0, 1.0) * 4.0;
  vec3 stops[5] = vec3[5](vec3(0.0), vec3(0.1, 0.2, 1.0), vec3(0.1, 0.85, 0.25), vec3(1.0, 0.9, 0.1), vec3(1.0, 0.15, 0.1));
  int i = int(min(floor(t), 3.0));
  return mix(stops[i], stops[i + 1], t - float(i));
}

void main() {
  float half_ = floor(uSize.x * 0.5);
  bool left = gl_FragCoord.x < half_;
  vec2 uv = vec2((left ? gl_FragCoord.x : gl_FragCoord.x - half_) / half_, gl_FragCoord.y / uSize.y);
  vec4 yours = texture(uYours, uv);
  vec4 reference = texture(uReference, uv);
  vec4 here = left ? yours : reference;
  if (here.a < 0.5) {
    outColor = vec4(BACKGROUND_SRGB, 1.0);
    return;
  }
  if (left) {
    if (uOverlay == 1 && nonFinite(yours.rgb)) outColor = vec4(MARK_NONFINITE, 1.0);
    else if (uOverlay == 1 && any(lessThan(yours.rgb, vec3(0.0)))) outColor = vec4(MARK_NEGATIVE, 1.0);
    else outColor = vec4(display(yours.rgb), 1.0);
    return;
  }
  if (uShowDifference == 0) {
    outColor = vec4(display(reference.rgb), 1.0);
    return;
  }
  vec3 d = abs(yours.rgb - reference.rgb);
  outColor = vec4(nonFinite(d) ? MARK_NONFINITE : falseColour((d.r + d.g + d.b) / uDifferenceScale), 1.0);
}
