/** The counts behind the playground's overlays and difference scale, on hand-made pixels. */
import { describe, expect, it } from 'vitest';
import { measurePixels } from '../../../src/gl/playground/view';

/** RGBA float pixels from [r, g, b, a] tuples. */
const px = (...p: number[][]) => new Float32Array(p.flat());

describe('measurePixels', () => {
  it('counts surface pixels only, NaN and infinite apart from negative, and the largest summed |difference| of the finite ones', () => {
    const yours = px([1, 1, 1, 1], [Number.NaN, 0, 0, 1], [0, Number.POSITIVE_INFINITY, 0, 1], [-0.5, 0, 0, 1], [9, 9, 9, 0]);
    const reference = px([0.5, 1, 0.75, 1], [0, 0, 0, 1], [0, 0, 0, 1], [0, 0, 0, 1], [0, 0, 0, 0]);
    // |1 - 0.5| + 0 + |1 - 0.75| = 0.75 beats the negative pixel's 0.5; the background (alpha 0) is left out.
    expect(measurePixels(yours, reference)).toEqual({ pixels: 4, nonFinite: 2, negative: 1, maxDifference: 0.75 });
  });

  it('equal pictures differ by exactly 0', () => {
    const a = px([0.2, 0.3, 0.4, 1], [0, 0, 0, 1]);
    expect(measurePixels(a, a.slice())).toMatchObject({ maxDifference: 0, nonFinite: 0, negative: 0 });
  });
});
