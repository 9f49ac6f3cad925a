// Level m of the environment's mip chain, the source of filtered importance sampling: each texel
// is the solid-angle-weighted mean (cubeTexelSolidAngle, common.glsl) of the 2^m x 2^m texels of
// level 0 below it, so every level holds the same radiant power as level 0. (gl.generateMipmap's
// box filter weighs a corner texel like a centre one, five times its share: a small bright source
// near a face corner, like a sun, would come out too bright in the coarse levels FIS reads.)
#include "ibl/common.glsl"

uniform highp samplerCube uSource; // level 0, read at texel centres (bilinear there is the texel)
uniform int uFace;
uniform float uSourceSize;
uniform int uFactor;               // 2^m

layout(location = 0) out highp vec4 outColor;

void main() {
  vec2 first = floor(gl_FragCoord.xy) * float(uFactor);
  vec3 sum = vec3(0.0);
  float weight = 0.0;
  for (int j = 0; j < uFactor; j++) {
    for (int i = 0; i < uFactor; i++) {
      vec2 st = (first + vec2(float(i), float(j)) + 0.5) / uSourceSize * 2.0 - 1.0;
      float omega = cubeTexelSolidAngle(st, 2.0 / uSourceSize);
      sum += textureLod(uSource, cubeFaceDirection(uFace, st), 0.0).rgb * omega;
      weight += omega;
    }
  }
  outColor = vec4(sum / weight, 1.0);
}
