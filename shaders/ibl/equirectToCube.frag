// Equirectangular map -> one face of a cube map. Each cube texel is the box average of
// IBL_CUBE_SUPERSAMPLE^2 nearest equirect texels at evenly spaced points of the texel (the
// equirect is treated as piecewise constant, as the ground truth treats it).
#include "ibl/common.glsl"

uniform highp sampler2D uEquirect; // RGBA32F, linear radiance, row 0 at the bottom (v = 0)
uniform int uFace;
uniform float uSize;

layout(location = 0) out highp vec4 outColor;

void main() {
  ivec2 size = textureSize(uEquirect, 0);
  vec3 sum = vec3(0.0);
  for (int j = 0; j < IBL_CUBE_SUPERSAMPLE; j++) {
    for (int i = 0; i < IBL_CUBE_SUPERSAMPLE; i++) {
      vec2 offset = (vec2(float(i), float(j)) + 0.5) / float(IBL_CUBE_SUPERSAMPLE) - 0.5;
      vec3 d = normalize(cubeFaceDirection(uFace, (gl_FragCoord.xy + offset) / uSize * 2.0 - 1.0));
      sum += texelFetch(uEquirect, equirectTexel(d, size), 0).rgb;
    }
  }
  outColor = vec4(sum / float(IBL_CUBE_SUPERSAMPLE * IBL_CUBE_SUPERSAMPLE), 1.0);
}
