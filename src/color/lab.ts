/**
 * CIELAB and the colour difference ΔE*ab, for measuring colour maps: how far apart two colours
 * look, and how that changes on a projector, whose black is lifted by the room's light.
 */
import type { RGB } from './srgb';
import { srgbToLinear } from './srgb';

export type Lab = readonly [number, number, number];

/**
 * Linear sRGB to CIE XYZ (D65 white, Y of white = 1): IEC 61966-2-1:1999, section 5.2, the
 * matrix from the primaries' chromaticities.
 */
const SRGB_TO_XYZ = [
  [0.4124, 0.3576, 0.1805],
  [0.2126, 0.7152, 0.0722],
  [0.0193, 0.1192, 0.9505],
] as const;
/** The D65 white point's XYZ (CIE 15:2004, table T.3), what CIELAB is relative to. */
const D65_WHITE = [0.95047, 1, 1.08883] as const;

/** CIELAB's companding function f(t) (CIE 15:2004, section 8.2.1): a cube root, linear near 0. */
function labF(t: number): number {
  const d = 6 / 29;
  return t > d ** 3 ? Math.cbrt(t) : t / (3 * d * d) + 4 / 29;
}

/**
 * A projector in a lit room: the light that falls on the screen adds the same amount to every
 * colour, `flare` times the white, so black shows at `flare` of white (contrast 1/flare : 1).
 * In linear light: c' = flare + (1 - flare) c.
 */
export function withFlare(linear: number, flare: number): number {
  return flare + (1 - flare) * linear;
}

/** sRGB (display-encoded, [0, 1]) to CIELAB (CIE 15:2004, section 8.2.1), as seen under `flare` (0: a display in the dark). */
export function srgbToLab(c: RGB, flare = 0): Lab {
  const lin = c.map((x) => withFlare(srgbToLinear(x), flare));
  const [x, y, z] = SRGB_TO_XYZ.map((row, i) => (row[0] * lin[0]! + row[1] * lin[1]! + row[2] * lin[2]!) / D65_WHITE[i]!);
  const fy = labF(y!);
  return [116 * fy - 16, 500 * (labF(x!) - fy), 200 * (fy - labF(z!))];
}

/** ΔE*ab (CIE 1976): the Euclidean distance in CIELAB; about 2.3 is a just noticeable difference (Mahy, Van Eycken and Oosterlinck 1994, "Evaluation of uniform color spaces developed after the adoption of CIELAB and CIELUV", Color Res. Appl. 19(2)). */
export function deltaE76(a: Lab, b: Lab): number {
  return Math.hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);
}
