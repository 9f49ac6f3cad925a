// One face of the cosine-convolved irradiance cube (irradianceConvolution, irradiance.glsl).
#include "ibl/irradiance.glsl"

uniform highp samplerCube uEnvironment;
uniform int uFace;
uniform float uSize;
uniform int uSamples;
uniform bool uFis;

layout(location = 0) out highp vec4 outColor;

void main() {
  vec3 n = cubeTexelDirection(uFace, gl_FragCoord.xy, uSize);
  outColor = vec4(irradianceConvolution(uEnvironment, IBL_ENV_CUBE_SIZE, n, uSamples, uFis), 1.0);
}
