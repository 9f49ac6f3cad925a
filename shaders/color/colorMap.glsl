// The colour maps of src/color/colorMaps.ts (sampleColorMap there is the twin): `count` sRGB
// stops evenly spaced over t in [0, 1], linear in sRGB between them, t clamped. The stops are a
// uniform array (the canvas theme's map, src/gl/core/canvasTheme.ts, set per draw), so one
// program draws every mode's map. DEFINE_COLOR_MAP(name, stops, count) declares
// `vec3 name(float t)` over the uniform array `stops` of length `count`.
#define DEFINE_COLOR_MAP(name, stops, count) vec3 name(float t) { float x = clamp(t, 0.0, 1.0) * float(count - 1); int i = min(count - 2, int(floor(x))); return mix(stops[i], stops[i + 1], x - float(i)); }
