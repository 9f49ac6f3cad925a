/**
 * The furnace's heat map of |1 - L_out|: a log scale and its colours, defined once here for the
 * shader (uniforms of shaders/furnace/display.frag) and the DOM legend (a CSS gradient).
 *
 * Colours: five stops of matplotlib's "inferno" (van der Walt and Smith 2015, the perceptually
 * uniform colour maps of matplotlib 2.0; CC0), as sRGB, linearly interpolated in sRGB between
 * stops (close to the 256-entry map at this scale). Dark = no error, bright = large error.
 */
import type { Vec3 } from '../../brdf/index';

/** The scale spans |1 - L| from 10^LOG_MIN to 10^LOG_MAX: 1e-4 (far below the 0.005 bar) to 1. */
export const HEAT_LOG_MIN = -4;
export const HEAT_LOG_MAX = 0;

/** inferno at 0, 1/4, 1/2, 3/4, 1 (sRGB in [0, 1]). */
export const HEAT_STOPS: readonly Vec3[] = [
  [0.001462, 0.000466, 0.013866],
  [0.3415, 0.062325, 0.429425],
  [0.735683, 0.215906, 0.330245],
  [0.978422, 0.557937, 0.034931],
  [0.988362, 0.998364, 0.644924],
];

/** Position in [0, 1] of an error on the scale (the shader's formula). */
export function heatPosition(error: number): number {
  const t = (Math.log10(Math.abs(error)) - HEAT_LOG_MIN) / (HEAT_LOG_MAX - HEAT_LOG_MIN);
  return Math.min(1, Math.max(0, t));
}

/** The colour (sRGB) at position t, as the shader interpolates it. */
export function heatColour(t: number): Vec3 {
  const x = Math.min(1, Math.max(0, t)) * (HEAT_STOPS.length - 1);
  const i = Math.min(HEAT_STOPS.length - 2, Math.floor(x));
  const f = x - i;
  const a = HEAT_STOPS[i]!;
  const b = HEAT_STOPS[i + 1]!;
  return [a[0] + (b[0] - a[0]) * f, a[1] + (b[1] - a[1]) * f, a[2] + (b[2] - a[2]) * f];
}

const css = (c: Vec3) => `rgb(${c.map((x) => Math.round(x * 255)).join(' ')})`;

/** The legend's CSS gradient, left = 10^HEAT_LOG_MIN. */
export function heatGradientCss(): string {
  const stops = HEAT_STOPS.map((c, i) => `${css(c)} ${((100 * i) / (HEAT_STOPS.length - 1)).toFixed(0)}%`);
  return `linear-gradient(to right, ${stops.join(', ')})`;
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
  return String(e).split('').map((c) => digits[c] ?? c).join('');
}
