import { describe, expect, test } from 'vitest';
import {
  type ColorMap,
  ERROR_RAMP,
  ERROR_RAMP_PROJECTOR,
  INFERNO,
  INFERNO_PROJECTOR,
  PROJECTOR_FLARE,
  sampleColorMap,
  VIRIDIS,
  VIRIDIS_PROJECTOR,
} from '../../../src/color/colorMaps';
import { deltaE76, srgbToLab } from '../../../src/color/lab';

describe('srgbToLab', () => {
  // Known values (CIE 15:2004 formulas, D65): the 4-digit sRGB matrix moves them by under 0.05.
  test('white, black and the sRGB red primary', () => {
    const close = (got: readonly number[], want: number[]) => {
      for (let i = 0; i < 3; i++) expect(got[i]).toBeCloseTo(want[i]!, 1);
    };
    close(srgbToLab([1, 1, 1]), [100, 0, 0]);
    close(srgbToLab([0, 0, 0]), [0, 0, 0]);
    close(srgbToLab([1, 0, 0]), [53.24, 80.09, 67.2]);
  });

  test('flare lifts black and leaves white', () => {
    // Black at 10 % of white's luminance: L* = 116 * 0.1^(1/3) - 16 = 37.84.
    expect(srgbToLab([0, 0, 0], 0.1)[0]).toBeCloseTo(37.84, 1);
    expect(srgbToLab([1, 1, 1], 0.1)[0]).toBeCloseTo(100, 6);
  });
});

/** The steps a reader compares: 32 equal steps of t, as ΔE*ab under a flare. */
function steps(map: ColorMap, flare: number, n = 32): { smallest: number; lightness: number[] } {
  const lab = Array.from({ length: n + 1 }, (_, k) => srgbToLab(sampleColorMap(map, k / n), flare));
  const d = lab.slice(1).map((c, k) => deltaE76(lab[k]!, c));
  return { smallest: Math.min(...d), lightness: lab.map((c) => c[0]) };
}

const PAIRS: [ColorMap, ColorMap][] = [
  [VIRIDIS, VIRIDIS_PROJECTOR],
  [INFERNO, INFERNO_PROJECTOR],
  [ERROR_RAMP, ERROR_RAMP_PROJECTOR],
];

describe.each(PAIRS)('%s on a projector', (plain, projector) => {
  test('same number of stops (the shaders take them as a fixed-length uniform array)', () => {
    expect(projector.stops.length).toBe(plain.stops.length);
  });

  // 20:1 and 10:1, the lit-classroom contrasts the map is for (PROJECTOR_FLARE).
  test.each([0.05, PROJECTOR_FLARE])('the smallest step is at least 1.4x larger at flare %s', (flare) => {
    // 1.4x: below it the gain would be within what the choice of 32 steps moves; the sweep
    // that chose each map's start gave 1.5x to 2.6x.
    expect(steps(projector, flare).smallest).toBeGreaterThan(1.4 * steps(plain, flare).smallest);
  });

  test('lightness still rises with t under flare, over at least 95 % of the plain range', () => {
    const p = steps(projector, PROJECTOR_FLARE).lightness;
    for (let k = 1; k < p.length; k++) expect(p[k]).toBeGreaterThan(p[k - 1]!);
    const range = (l: number[]) => l[l.length - 1]! - l[0]!;
    expect(range(p)).toBeGreaterThan(0.95 * range(steps(plain, PROJECTOR_FLARE).lightness));
  });

  test('still evenly readable on a display in the dark (no step under 3 ΔE)', () => {
    // 3 ΔE: above the just noticeable difference of about 2.3 (Mahy et al. 1994).
    expect(steps(projector, 0).smallest).toBeGreaterThan(3);
  });
});
