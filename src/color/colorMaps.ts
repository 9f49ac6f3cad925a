/**
 * The colour maps of the site, each as evenly spaced sRGB stops interpolated linearly in sRGB
 * between them: what sampleColorMap computes, what the shaders that get the stops as a uniform
 * array do, and what a CSS linear-gradient of the same stops shows.
 */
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
