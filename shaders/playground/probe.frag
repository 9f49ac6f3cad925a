// The playground's check probe (src/gl/playground/probe.ts): the reader's functions, composed
// into the library (src/gl/playground/compose.ts), evaluated one input per texel into RGBA32F
// targets read back as floats. Two modes, by PLAYGROUND_PROBE_TERMS:
//   1: the terms called directly on given scalar arguments (D_GGX, F_Schlick, G/V_SchlickGGX),
//      inputs W x 2H: rows y and y + H hold (NdotV, NdotL, NdotH, NxH2) and (VdotH, alpha, F0, F90);
//      out0 = (D_GGX, F_Schlick float, F_Schlick vec3 red, -), out1 = (G_SchlickGGX, V_SchlickGGX, -, -).
//   0: the BRDF as the playground's sphere shades it (evaluateTerms of brdf/evaluateBrdf.glsl,
//      shaders/playground/sphere.frag), so a reader's brdfLobes, specularF0, fresnel, ... are
//      used as in the picture,
//      inputs W x 4H: (albedo, metallic), (n, roughness), (v, -), (l, -);
//      out0 = (diffuse, valid), out1 = (specular, -).
#include "brdf/evaluateBrdf.glsl"

uniform highp sampler2D uInputs;
uniform int uRows;

layout(location = 0) out highp vec4 outA;
layout(location = 1) out highp vec4 outB;

vec4 probeInput(ivec2 p, int block) {
  return texelFetch(uInputs, p + ivec2(0, block * uRows), 0);
}

void main() {
  ivec2 p = ivec2(gl_FragCoord.xy);
#if PLAYGROUND_PROBE_TERMS
  vec4 a = probeInput(p, 0);
  vec4 b = probeInput(p, 1);
  float NdotV = a.x, NdotL = a.y, NdotH = a.z, NxH2 = a.w;
  float VdotH = b.x, alpha = b.y, F0 = b.z, F90 = b.w;
  outA = vec4(D_GGX(NdotH, NxH2, alpha), F_Schlick(VdotH, F0, F90), F_Schlick(VdotH, vec3(F0)).r, 0.0);
  outB = vec4(G_SchlickGGX(NdotV, NdotL, alpha), V_SchlickGGX(NdotV, NdotL, alpha), 0.0, 0.0);
#else
  vec4 a = probeInput(p, 0);
  vec4 b = probeInput(p, 1);
  vec4 c = probeInput(p, 2);
  vec4 d = probeInput(p, 3);
  BrdfTerms t = evaluateTerms(Material(a.rgb, a.a, b.w), b.xyz, c.xyz, d.xyz);
  outA = vec4(t.diffuse, t.valid ? 1.0 : 0.0);
  outB = vec4(t.specular, 0.0);
#endif
}
