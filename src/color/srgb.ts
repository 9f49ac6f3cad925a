/** Colour conversion between what a colour picker speaks (sRGB hex) and what shading needs (linear). */

export type RGB = readonly [number, number, number];

// #region srgbToLinear
/**
 * sRGB electro-optical transfer function, one channel in [0, 1].
 * IEC 61966-2-1:1999, "Default RGB colour space - sRGB", section 5.2 (the piecewise curve:
 * linear below 0.04045, a 2.4 power above).
 */
export function srgbToLinear(c: number): number {
  return c <= 0.04045 ? c / 12.92 : ((c + 0.055) / 1.055) ** 2.4;
}
// #endregion srgbToLinear

/** Inverse of srgbToLinear (IEC 61966-2-1:1999, section 5.3). */
export function linearToSrgb(c: number): number {
  return c <= 0.0031308 ? c * 12.92 : 1.055 * c ** (1 / 2.4) - 0.055;
}

/** '#rrggbb' to sRGB channels in [0, 1]; the input must already be validated. */
export function hexToSrgb(hex: string): RGB {
  const n = Number.parseInt(hex.slice(1), 16);
  return [((n >> 16) & 255) / 255, ((n >> 8) & 255) / 255, (n & 255) / 255];
}

/** '#rrggbb' (sRGB, as a colour picker gives it) to linear RGB for shading. */
export function hexToLinear(hex: string): RGB {
  const [r, g, b] = hexToSrgb(hex);
  return [srgbToLinear(r), srgbToLinear(g), srgbToLinear(b)];
}
