/**
 * The colour maps of the site, each as evenly spaced sRGB stops interpolated linearly in sRGB
 * between them: what sampleColorMap computes, what the shaders that get the stops as a uniform
 * array do, and what a CSS linear-gradient of the same stops shows.
 */
import { deltaE76, srgbToLab } from './lab';
import { hexToSrgb, type RGB } from './srgb';

export interface ColorMap {
  readonly name: string;
  /** sRGB in [0, 1], stop k at t = k / (n - 1). */
  readonly stops: readonly RGB[];
}

/**
 * viridis at t = 0, 1/8, ..., 1: perceptually uniform and readable in greyscale and by
 * colour-blind readers (Smith and van der Walt 2015, "A Better Default Colormap for Matplotlib",
 * SciPy 2015; the values are matplotlib's `viridis` table at those points). The 3D lobe's values.
 */
export const VIRIDIS: ColorMap = {
  name: 'viridis',
  stops: ['#440154', '#472c7a', '#3b518b', '#2c718e', '#21908d', '#27ad81', '#5cc863', '#aadc32', '#fde725'].map(hexToSrgb),
};

/**
 * Five stops of matplotlib's "inferno" at 0, 1/4, 1/2, 3/4, 1 (van der Walt and Smith 2015, the
 * perceptually uniform colour maps of matplotlib 2.0; CC0); close to the 256-entry map at this
 * scale. The furnace's heat map of |1 - L| (src/gl/furnace/heatmap.ts).
 */
export const INFERNO: ColorMap = {
  name: 'inferno',
  stops: [
    [0.001462, 0.000466, 0.013866],
    [0.3415, 0.062325, 0.429425],
    [0.735683, 0.215906, 0.330245],
    [0.978422, 0.557937, 0.034931],
    [0.988362, 0.998364, 0.644924],
  ],
};

/**
 * Low to high: dark blue, teal, yellow-green, yellow, white. Monotonic in lightness, so the order
 * reads without colour. The IBL comparison's heat map (shaders/ibl/iblDisplay.frag, uRamp).
 */
export const ERROR_RAMP: ColorMap = {
  name: 'error ramp',
  stops: ['#0d0887', '#2a788e', '#7ad151', '#fde725', '#ffffff'].map(hexToSrgb),
};

/**
 * The flare a projector map is made for: black at a tenth of white (10:1), a projector in a
 * classroom with the lights on. Projector contrast in a lit room is commonly 5:1 to 30:1
 * (the ANSI contrast of the projector itself is far higher, the room's light on the screen sets
 * it); 10:1 is the middle of that range, and tests/unit/color/colorMaps.test.ts checks the maps
 * at 20:1 and 10:1.
 */
export const PROJECTOR_FLARE = 0.1;

/** Samples of a map's path when measuring its length in ΔE (the path between stops is straight in sRGB, so this is plenty). */
const PATH_SAMPLES = 2048;

/**
 * The map's colours from t = `start` to 1, respaced so that equal steps of t are equal steps of
 * ΔE*ab under `flare`: what a projector in a lit room shows as evenly spaced. The flare lifts
 * the dark end, where the dark-background maps spend their first stops, so those stops look
 * alike there; spacing by the flared distance gives every step the same visible difference,
 * and a `start` above 0 skips the near-black part no stop spacing can rescue (inside one
 * segment). Same number of stops as the map (the shaders' uniform arrays have that length).
 */
export function respacedForFlare(map: ColorMap, flare: number, start = 0): ColorMap {
  const at = (i: number) => start + ((1 - start) * i) / PATH_SAMPLES;
  const arc = [0];
  let prev = srgbToLab(sampleColorMap(map, at(0)), flare);
  for (let i = 1; i <= PATH_SAMPLES; i++) {
    const next = srgbToLab(sampleColorMap(map, at(i)), flare);
    arc.push(arc[i - 1]! + deltaE76(prev, next));
    prev = next;
  }
  const n = map.stops.length;
  const stops = Array.from({ length: n }, (_, k) => sampleColorMap(map, at(sampleAtArc(arc, (arc[PATH_SAMPLES]! * k) / (n - 1)))));
  return { name: `${map.name}, projector`, stops };
}

/** The fractional sample index where the cumulative arc length `arc` reaches `length`. */
function sampleAtArc(arc: readonly number[], length: number): number {
  let lo = 0;
  let hi = arc.length - 1;
  while (hi - lo > 1) {
    const mid = (lo + hi) >> 1;
    if (arc[mid]! < length) lo = mid;
    else hi = mid;
  }
  const span = arc[hi]! - arc[lo]!;
  return span > 0 ? lo + (length - arc[lo]!) / span : lo;
}

/**
 * The projector versions of the maps (respacedForFlare at PROJECTOR_FLARE). Each `start` is the
 * one that made the smallest of 32 equal steps largest under that flare, in a sweep of 0 to 0.2
 * by 0.02 (tests/unit/color/colorMaps.test.ts asserts the gain): viridis needs none, inferno
 * loses its near-black tenth, the error ramp the first 4 %.
 */
export const VIRIDIS_PROJECTOR = respacedForFlare(VIRIDIS, PROJECTOR_FLARE);
export const INFERNO_PROJECTOR = respacedForFlare(INFERNO, PROJECTOR_FLARE, 0.1);
export const ERROR_RAMP_PROJECTOR = respacedForFlare(ERROR_RAMP, PROJECTOR_FLARE, 0.04);

/** The colour at t in [0, 1] (clamped; NaN reads as 0). */
export function sampleColorMap(map: ColorMap, t: number): RGB {
  const n = map.stops.length;
  const x = Math.min(1, Math.max(0, Number.isFinite(t) ? t : 0)) * (n - 1);
  const i = Math.min(n - 2, Math.floor(x));
  const f = x - i;
  const a = map.stops[i]!;
  const b = map.stops[i + 1]!;
  return [a[0] + (b[0] - a[0]) * f, a[1] + (b[1] - a[1]) * f, a[2] + (b[2] - a[2]) * f];
}

/** The map as a CSS gradient, t = 0 at the start (8-bit sRGB stops at their positions). */
export function colorMapCss(map: ColorMap, direction = 'to right'): string {
  const n = map.stops.length;
  const rgb = (c: RGB) => `rgb(${c.map((x) => Math.round(x * 255)).join(' ')})`;
  const stops = map.stops.map((c, k) => `${rgb(c)} ${((100 * k) / (n - 1)).toFixed(0)}%`);
  return `linear-gradient(${direction}, ${stops.join(', ')})`;
}
