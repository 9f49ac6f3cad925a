// The playground's picture (src/gl/playground/view.ts): the reader's sphere (left half) beside
// the reference's or the difference (right half), from the two linear float targets that
// playground/sphere.frag wrote; exposure, tone mapping and sRGB as the material widget does
// (color/toneMapping.glsl). Overlays on the reader's half, where uOverlay is 1:
//   NaN or infinite -> magenta, negative (any channel) -> cyan, and, where uEnergyReady is 1,
//   reflects more than arrives -> yellow stripes over the picture: the directional
//   albedo E(n.v) of the reader's BRDF at the pixel's n.v (uEnergyTable, from
//   src/gl/playground/energy-table.ts; the sphere's alpha is 1 + n.v) above uEnergyLimit.
// The difference: |yours - reference| summed over the channels, in the canvas theme's error map
// (uRamp, src/gl/core/canvasTheme.ts; the top at uDifferenceScale), the scale shown beside the
// picture. Off the spheres: the theme's backdrop (uBackground).
#include "color/toneMapping.glsl"
#include "color/colorMap.glsl"

uniform sampler2D uYours;
uniform sampler2D uReference;
uniform vec2 uSize;            // the canvas rectangle, pixels
uniform float uExposure;       // EV
uniform int uToneMapping;
uniform int uShowDifference;   // 0: the reference on the right, 1: the difference
uniform int uOverlay;          // 1: mark NaN/Inf and negative pixels on the reader's half
uniform float uDifferenceScale; // the difference that reaches the top of the false-colour scale
uniform highp sampler2D uEnergyTable; // ENERGY_TABLE_SIZE x 1, red: E of the largest channel at node k
uniform int uEnergyReady;       // 1: the table belongs to the reader's current program and sliders
uniform float uEnergyLimit;     // ENERGY_GAIN_LIMIT (src/gl/playground/energy-lookup.ts)
uniform vec3 uBackground;       // sRGB: the canvas theme's backdrop
uniform vec3 uRamp[DISPLAY_RAMP_STOPS]; // sRGB: the canvas theme's error map, low to high

layout(location = 0) out highp vec4 outColor;

const vec3 MARK_NONFINITE = vec3(1.0, 0.0, 1.0);
const vec3 MARK_NEGATIVE = vec3(0.0, 1.0, 1.0);
const vec3 MARK_ENERGY = vec3(1.0, 0.86, 0.0);
const float MARK_ENERGY_STRIPE_PX = 4.0; // width of each stripe and each gap, device pixels

bool nonFinite(vec3 c) {
  return any(isnan(c)) || any(isinf(c));
}

vec3 display(vec3 linear) {
  return encodeSRGB(toneMap(linear * exp2(uExposure), uToneMapping));
}

// E at n.v: node k at n.v = (k / (size - 1))^2, linear between nodes (energyAt in energy-lookup.ts).
float energyAt(float NdotV) {
  int size = textureSize(uEnergyTable, 0).x;
  float x = sqrt(clamp(NdotV, 0.0, 1.0)) * float(size - 1);
  int i = min(int(floor(x)), size - 2);
  float t = x - float(i);
  return mix(texelFetch(uEnergyTable, ivec2(i, 0), 0).r, texelFetch(uEnergyTable, ivec2(i + 1, 0), 0).r, t);
}

// Diagonal yellow stripes: marked, with the picture still showing between them.
vec3 markEnergy(vec3 picture) {
  float band = floor((gl_FragCoord.x + gl_FragCoord.y) / MARK_ENERGY_STRIPE_PX);
  return mod(band, 2.0) < 1.0 ? MARK_ENERGY : picture;
}

// |yours - reference| / uDifferenceScale in the theme's error map (the IBL comparisons' too).
DEFINE_COLOR_MAP(falseColour, uRamp, DISPLAY_RAMP_STOPS)

void main() {
  float half_ = floor(uSize.x * 0.5);
  bool left = gl_FragCoord.x < half_;
  vec2 uv = vec2((left ? gl_FragCoord.x : gl_FragCoord.x - half_) / half_, gl_FragCoord.y / uSize.y);
  vec4 yours = texture(uYours, uv);
  vec4 reference = texture(uReference, uv);
  vec4 here = left ? yours : reference;
  if (here.a < 0.5) {
    outColor = vec4(uBackground, 1.0);
    return;
  }
  if (left) {
    if (uOverlay == 1 && nonFinite(yours.rgb)) outColor = vec4(MARK_NONFINITE, 1.0);
    else if (uOverlay == 1 && any(lessThan(yours.rgb, vec3(0.0)))) outColor = vec4(MARK_NEGATIVE, 1.0);
    else if (uOverlay == 1 && uEnergyReady == 1 && energyAt(yours.a - 1.0) > uEnergyLimit) outColor = vec4(markEnergy(display(yours.rgb)), 1.0);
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
