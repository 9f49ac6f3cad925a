// One face of one level of the specular prefiltered chain (prefilterGGX, prefilter.glsl).
// Level m is filtered at roughness r_m = lodToRoughness(m) (common.glsl); level 0 is the mirror.
#include "ibl/prefilter.glsl"

uniform highp samplerCube uEnvironment; // the environment cube, with its box-filtered mip chain
uniform int uFace;
uniform float uSize;      // side of the face being written
uniform float uRoughness;
uniform int uSamples;
uniform bool uVndf;
uniform bool uFis;

layout(location = 0) out highp vec4 outColor;

void main() {
  vec3 R = cubeTexelDirection(uFace, gl_FragCoord.xy, uSize);
  outColor = vec4(prefilterGGX(uEnvironment, IBL_ENV_CUBE_SIZE, R, uRoughness, uSamples, uVndf, uFis), 1.0);
}
