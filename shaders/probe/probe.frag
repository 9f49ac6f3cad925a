// GPU probe (tests/gpu/probe.html): one BRDF evaluation per texel, through the same lessonShade
// the material shader uses (the reference of brdf/evaluateBrdf.glsl with the lesson's switches of
// shaders/lesson/, all at the reference by default; evaluateBlinnPhong's lobes with
// SHADING_BLINN_PHONG), into RGBA32F targets read back as floats.
// Inputs: uInputs is W x 4H RGBA32F; for output texel (x, y) the rows y, y + H, y + 2H, y + 3H
// hold (albedo, metallic), (n, roughness), (v, -), (l, -).
#include "lesson/shading.glsl"

uniform highp sampler2D uInputs;
uniform int uRows;

layout(location = 0) out highp vec4 outDiffuse;
layout(location = 1) out highp vec4 outSpecular;
layout(location = 2) out highp vec4 outDGV;   // (D, G, V, valid)
layout(location = 3) out highp vec4 outF;     // (F, NdotH)

void main() {
  ivec2 p = ivec2(gl_FragCoord.xy);
  vec4 a = texelFetch(uInputs, p, 0);
  vec4 b = texelFetch(uInputs, p + ivec2(0, uRows), 0);
  vec4 c = texelFetch(uInputs, p + ivec2(0, 2 * uRows), 0);
  vec4 d = texelFetch(uInputs, p + ivec2(0, 3 * uRows), 0);
  Material m = Material(a.rgb, a.a, b.w);
  BrdfTerms t = lessonShade(m, b.xyz, c.xyz, d.xyz);
  outDiffuse = vec4(t.diffuse, 1.0);
  outSpecular = vec4(t.specular, 1.0);
  outDGV = t.valid ? vec4(t.D, t.G, t.V, 1.0) : vec4(0.0);
  outF = t.valid ? vec4(t.F, t.NdotH) : vec4(0.0);
}
