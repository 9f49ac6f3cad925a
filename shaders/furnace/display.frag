// Shows one panel of the furnace (ground truth or fast path) on the widget's canvas: the sphere
// cells of a float target, scaled to the display. Inside a sphere: bilinear interpolation done by
// hand with texelFetch (filter-independent; RGBA32F need not be filterable) over the sphere's own
// texels only (a = n.v > 0 marks them), so the environment never bleeds into the rim; at the
// silhouette the sphere's analytic coverage of the display pixel blends it with the
// environment, so the edge is smooth rather than the target's pixel staircase. Two views:
// - image: L_out as display sRGB (IEC 61966-2-1 via encodeSRGB), no exposure or tone mapping,
//   so the environment (radiance 1) is white and a sphere that reflects everything vanishes;
// - heat map: |1 - Y| with Y the Rec. 709 luminance of L_out, on a log scale from 10^uLogRange.x
//   to 10^uLogRange.y, through the colour stops of src/gl/furnace/heatmap.ts (sRGB, so no
//   encoding). Outside the spheres L_out = 1, the darkest colour.
// Layout (src/gl/furnace/layout.ts), device pixels, GL origin bottom-left: the panel's top-left
// corner at uPanelTopLeft, cells uCellPx wide, uPitch apart (the gaps and label strips between
// them are left to the clear colour).
#include "color/toneMapping.glsl"
#include "color/colorMap.glsl"

uniform highp sampler2D uSource;   // running sum (truth) or radiance (fast)
uniform float uScale;              // 1 / sample count for the truth, 1 for the fast path
uniform int uView;                 // FURNACE_VIEW_IMAGE | FURNACE_VIEW_HEAT
uniform vec2 uPanelTopLeft;
uniform float uCellPx;
uniform vec2 uPitch;
uniform int uColumns;
uniform int uRows;
uniform int uCell;                 // target pixels per cell side
uniform vec3 uLuminance;           // Rec. 709 weights
uniform vec2 uLogRange;            // log10 of the heat map's ends
uniform vec3 uStops[FURNACE_HEAT_STOPS];
uniform float uRadiance;           // the environment, seen around the spheres

layout(location = 0) out highp vec4 outColor;

DEFINE_COLOR_MAP(heatColour, uStops, FURNACE_HEAT_STOPS)

// The sphere's radiance at a continuous target coordinate within a cell (pixel centres at k + 0.5).
vec3 fetchSphere(ivec2 cellOrigin, vec2 texel) {
  vec2 q = clamp(texel - 0.5, vec2(0.0), vec2(float(uCell - 1)));
  ivec2 i0 = ivec2(floor(q));
  vec2 f = q - vec2(i0);
  vec3 sum = vec3(0.0);
  float weight = 0.0;
  for (int k = 0; k < 4; k++) {
    ivec2 o = ivec2(k & 1, k >> 1);
    vec4 texel4 = texelFetch(uSource, cellOrigin + min(i0 + o, ivec2(uCell - 1)), 0);
    float w = (o.x == 1 ? f.x : 1.0 - f.x) * (o.y == 1 ? f.y : 1.0 - f.y) * float(texel4.a > 0.0);
    sum += w * texel4.rgb;
    weight += w;
  }
  return weight > 0.0 ? sum / weight * uScale : vec3(uRadiance);
}

void main() {
  // Position from the panel's top-left corner, y down (rows are laid out top to bottom).
  vec2 q = vec2(gl_FragCoord.x - uPanelTopLeft.x, uPanelTopLeft.y - gl_FragCoord.y);
  vec2 cellIndex = floor(q / uPitch);
  vec2 inCell = q - cellIndex * uPitch;
  int column = int(cellIndex.x);
  int row = int(cellIndex.y);
  if (q.x < 0.0 || q.y < 0.0 || column >= uColumns || row >= uRows || inCell.x >= uCellPx || inCell.y >= uCellPx) discard;
  // Cell uv with y up, as the target stores it; metallic row 0 is the target's top cell row.
  vec2 uv = vec2(inCell.x, uCellPx - inCell.y) / uCellPx;
  ivec2 cellOrigin = ivec2(column, uRows - 1 - row) * uCell;
  vec2 texel = uv * float(uCell);
  float radius = 0.5 * float(uCell) - FURNACE_SPHERE_MARGIN;          // target pixels
  float distance = length(texel - 0.5 * float(uCell));
  float coverage = clamp((radius - distance) * uCellPx / float(uCell) + 0.5, 0.0, 1.0);
  vec3 L = mix(vec3(uRadiance), coverage > 0.0 ? fetchSphere(cellOrigin, texel) : vec3(uRadiance), coverage);
  if (uView == FURNACE_VIEW_HEAT) {
    float e = abs(1.0 - dot(uLuminance, L));
    float t = (log(max(e, 1e-30)) / log(10.0) - uLogRange.x) / (uLogRange.y - uLogRange.x);
    outColor = vec4(heatColour(t), 1.0);
  } else {
    outColor = vec4(encodeSRGB(L), 1.0);
  }
}
