/**
 * The furnace's heat map of |1 - L_out|: a log scale and its colours, defined once here for the
 * shader (uniforms of shaders/furnace/display.frag) and the DOM legend (a CSS gradient).
 *
 * Colours: the canvas theme's heat map (src/gl/core/canvasTheme.ts: src/color/colorMaps.ts's
 * INFERNO, or its projector respacing), interpolated linearly in sRGB between its stops.
 * Dark = no error, bright = large error.
 */
import { type ColorMap, INFERNO, colorMapCss, sampleColorMap } from '../../color/colorMaps';
import type { RGB } from '../../color/srgb';
import { canvasTheme } from '../core/canvasTheme';

/** What the furnace's panels show (uView of shaders/furnace/display.frag: FURNACE_VIEW_IMAGE, FURNACE_VIEW_HEAT). */
export const FURNACE_VIEW_MODES = ['image', 'heat-map'] as const;
export type FurnaceViewMode = (typeof FURNACE_VIEW_MODES)[number];

/** The scale spans |1 - L| from 10^LOG_MIN to 10^LOG_MAX: 1e-4 (far below the 0.005 bar) to 1. */
export const HEAT_LOG_MIN = -4;
export const HEAT_LOG_MAX = 0;

/** The map of the page's mode; its colours (sRGB, stop k at k / (n - 1)) are uStops of the display shader. */
export function heatMap(): ColorMap {
  return canvasTheme().heat;
}

/** Stops of the map in every mode (checked by tests/unit/color/colorMaps.test.ts): the length of uStops. */
export const HEAT_STOP_COUNT = INFERNO.stops.length;

/** Position in [0, 1] of an error on the scale (the shader's formula). */
export function heatPosition(error: number): number {
  const t = (Math.log10(Math.abs(error)) - HEAT_LOG_MIN) / (HEAT_LOG_MAX - HEAT_LOG_MIN);
  return Math.min(1, Math.max(0, t));
}

/** The colour (sRGB) at position t, as the shader interpolates it. */
export function heatColour(t: number, map: ColorMap = heatMap()): RGB {
  return sampleColorMap(map, t);
}

/** The legend's CSS gradient, left = 10^HEAT_LOG_MIN. */
export function heatGradientCss(map: ColorMap = heatMap()): string {
  return colorMapCss(map);
}

/** Legend ticks: each power of ten on the scale, with its position in [0, 1]. */
export function heatTicks(): { label: string; position: number }[] {
  const out: { label: string; position: number }[] = [];
  for (let e = HEAT_LOG_MIN; e <= HEAT_LOG_MAX; e++) {
    out.push({ label: e === 0 ? '1' : `10${superscript(e)}`, position: (e - HEAT_LOG_MIN) / (HEAT_LOG_MAX - HEAT_LOG_MIN) });
  }
  return out;
}

function superscript(e: number): string {
  const digits: Record<string, string> = { '-': '⁻', '0': '⁰', '1': '¹', '2': '²', '3': '³', '4': '⁴', '5': '⁵', '6': '⁶', '7': '⁷', '8': '⁸', '9': '⁹' };
  return String(e)
    .split('')
    .map((c) => digits[c] ?? c)
    .join('');
}
