// Every picture <pbr-ibl> shows, drawn into the widget's rectangle of the page's canvas:
// comparisons of two float images (split line, heat map), a cube map at one mip as a latitude-
// longitude image, the SH irradiance, their difference, the equirect itself and the DFG LUT.
// Radiance goes through exposure, tone mapping and sRGB encoding (color/toneMapping.glsl);
// irradiance is shown as E / pi (the radiance of a white Lambertian surface under it).
// DISPLAY_* mode ids and DISPLAY_RAMP_STOPS are generated defines (src/gl/core/glslConstants.ts)
// from src/gl/ibl/constants.ts; the ramp's colours are the uniform uRamp.
#include "brdf/integrate/lutCoords.glsl"
#include "ibl/common.glsl"
#include "ibl/sh9.glsl"
#include "ibl/scene.glsl"
#include "color/toneMapping.glsl"
#include "color/colorMap.glsl"

uniform int uMode;
uniform vec3 uBackground;       // sRGB, already display-encoded
uniform float uExposure;        // EV
uniform int uToneMapping;
uniform highp sampler2D uImageA; // linear radiance x uScaleA; alpha of uMask marks the surface
uniform float uScaleA;
uniform highp sampler2D uImageB;
uniform float uScaleB;
uniform highp sampler2D uMask;
uniform float uSplit;           // x of the split line in [0, 1]: A left of it, B right
uniform float uHeatMax;         // error mapped to the top of the ramp
uniform vec3 uRamp[DISPLAY_RAMP_STOPS];
uniform highp samplerCube uCube;
uniform float uLod;
uniform vec3 uSH[9];
uniform highp sampler2D uEquirect;
uniform highp sampler2D uLut;
uniform float uLutSize;

layout(location = 0) out highp vec4 outColor;

vec3 display(vec3 radiance) {
  return encodeSRGB(toneMap(max(radiance, 0.0) * exp2(uExposure), uToneMapping));
}

DEFINE_COLOR_MAP(ramp, uRamp, DISPLAY_RAMP_STOPS)

void main() {
#ifdef DISPLAY_ONLY
  // One program per mode (displayProgram, src/gl/ibl/programs.ts): the other modes compile out.
  const int mode = DISPLAY_ONLY;
#else
  int mode = uMode;
#endif
  vec2 uv = gl_FragCoord.xy / uViewSize;
  vec3 color = uBackground;
  if (mode == DISPLAY_COMPARE || mode == DISPLAY_HEAT) {
    // Where the surface is: traced here, at the display's resolution, with 2 x 2 rays per pixel
    // (the same analytic scene the images were rendered from), so the silhouette stays sharp and
    // smooth however much the images are enlarged. The images themselves are zero off the
    // surface and their mask's alpha is 1 on it, so image / alpha (both read bilinearly) is the
    // surface's own value near the edge, not a blend with black.
    float coverage = 0.0;
    for (int k = 0; k < 4; k++) {
      vec2 offset = vec2(float(k & 1), float(k >> 1)) * 0.5 - 0.25;
      if (traceScene(gl_FragCoord.xy + offset).hit) coverage += 0.25;
    }
    float known = texture(uMask, uv).a;
    // Below 1/64 of mask coverage a pixel counts as unseen: dividing by less only amplifies noise.
    if (coverage > 0.0 && known > 1.0 / 64.0) {
      vec3 a = texture(uImageA, uv).rgb * uScaleA / known;
      vec3 b = texture(uImageB, uv).rgb * uScaleB / known;
      vec3 shown;
      if (mode == DISPLAY_HEAT) {
        vec3 d = abs(a - b);
        shown = ramp(max(d.r, max(d.g, d.b)) / uHeatMax);
      } else {
        shown = display(uv.x < uSplit ? a : b);
      }
      color = mix(uBackground, shown, coverage);
    }
    // The split line: two device pixels wide, white over a dark edge so it reads on any image.
    if (mode == DISPLAY_COMPARE && uSplit > 0.0 && uSplit < 1.0) {
      float dx = abs(gl_FragCoord.x - uSplit * uViewSize.x);
      if (dx < 1.0) color = vec3(1.0);
      else if (dx < 2.0) color = vec3(0.0);
    }
  } else if (mode == DISPLAY_CUBE) {
    color = display(textureLod(uCube, equirectDirection(uv), uLod).rgb);
  } else if (mode == DISPLAY_CUBE_IRRADIANCE) {
    color = display(texture(uCube, equirectDirection(uv)).rgb * INV_PI);
  } else if (mode == DISPLAY_SH) {
    color = display(max(shIrradiance(uSH, equirectDirection(uv)), 0.0) * INV_PI);
  } else if (mode == DISPLAY_IRRADIANCE_DIFFERENCE) {
    vec3 d = equirectDirection(uv);
    vec3 e = abs(max(shIrradiance(uSH, d), 0.0) - texture(uCube, d).rgb) * INV_PI;
    color = ramp(max(e.r, max(e.g, e.b)) / uHeatMax);
  } else if (mode == DISPLAY_EQUIRECT) {
    ivec2 size = textureSize(uEquirect, 0);
    color = display(texelFetch(uEquirect, clamp(ivec2(floor(uv * vec2(size))), ivec2(0), size - 1), 0).rgb);
  } else if (mode == DISPLAY_LUT) {
    vec2 ab = dfgLookup(uLut, uLutSize, uv.x, uv.y).rg;
    color = encodeSRGB(vec3(ab, 0.0));
  }
  outColor = vec4(color, 1.0);
}
