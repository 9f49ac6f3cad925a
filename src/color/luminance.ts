import type { Vec3 } from '../brdf';
import { linearToSrgb } from './srgb';

/**
 * Relative luminance weights of linear Rec. 709 / sRGB primaries (ITU-R BT.709-6, item 3.2;
 * IEC 61966-2-1 sRGB shares the primaries and white point). Used to plot one number per lobe.
 */
export const REC709_LUMINANCE: Vec3 = [0.2126, 0.7152, 0.0722];

/** Y = 0.2126 R + 0.7152 G + 0.0722 B of a linear RGB triple. */
export function luminance(c: Vec3): number {
  return REC709_LUMINANCE[0] * c[0] + REC709_LUMINANCE[1] * c[1] + REC709_LUMINANCE[2] * c[2];
}

/** Linear RGB to "#rrggbb" (sRGB, IEC 61966-2-1, rounded to 8 bits): what colour attributes take. */
export function toHexColor(c: Vec3): string {
  const byte = (x: number) =>
    Math.round(Math.min(1, Math.max(0, linearToSrgb(Math.min(1, Math.max(0, x))))) * 255)
      .toString(16)
      .padStart(2, '0');
  return `#${byte(c[0])}${byte(c[1])}${byte(c[2])}`;
}
