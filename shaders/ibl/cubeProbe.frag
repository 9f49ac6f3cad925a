// Reads a cube map at given directions and mip levels (for the benchmark): fragment (k, m) is
// textureLod(uCube, direction k, uLodScale * m), linear radiance, no filtering of our own.
#include "ibl/common.glsl"

uniform highp samplerCube uCube;
uniform highp sampler2D uDirections; // RGBA32F, K x 1
uniform float uLodScale;

layout(location = 0) out highp vec4 outColor;

void main() {
  vec3 d = normalize(texelFetch(uDirections, ivec2(int(gl_FragCoord.x), 0), 0).xyz);
  outColor = vec4(textureLod(uCube, d, floor(gl_FragCoord.y) * uLodScale).rgb, 1.0);
}
