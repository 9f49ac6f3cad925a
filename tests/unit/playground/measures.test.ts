/** The counts behind the playground's overlays and difference scale, on hand-made pixels. */
import { describe, expect, it } from 'vitest';
import { ENERGY_TABLE_SIZE } from '../../../src/gl/playground/energy-lookup';
import { measurePixels } from '../../../src/gl/playground/view';

/** RGBA float pixels from [r, g, b, a] tuples. */
const px = (...p: number[][]) => new Float32Array(p.flat());

describe('measurePixels', () => {
  it('counts surface pixels only, NaN and infinite apart from negative, and the largest summed |difference| of the finite ones', () => {
    const yours = px([1, 1, 1, 1], [Number.NaN, 0, 0, 1], [0, Number.POSITIVE_INFINITY, 0, 1], [-0.5, 0, 0, 1], [9, 9, 9, 0]);
    const reference = px([0.5, 1, 0.75, 1], [0, 0, 0, 1], [0, 0, 0, 1], [0, 0, 0, 1], [0, 0, 0, 0]);
    // |1 - 0.5| + 0 + |1 - 0.75| = 0.75 beats the negative pixel's 0.5; the background (alpha 0) is left out.
    expect(measurePixels(yours, reference)).toEqual({ pixels: 4, nonFinite: 2, negative: 1, energyGain: 0, maxDifference: 0.75 });
  });

  it('equal pictures differ by exactly 0', () => {
    const a = px([0.2, 0.3, 0.4, 1], [0, 0, 0, 1]);
    expect(measurePixels(a, a.slice())).toMatchObject({ maxDifference: 0, nonFinite: 0, negative: 0 });
  });

  it('counts the pixels whose n.v (alpha - 1) the energy table puts above the limit, and none without a table', () => {
    // E = 2 at n.v = 0 falling linearly in sqrt(n.v) to 0 at n.v = 1: above 1 + 1e-3 for sqrt(n.v) < 0.4995.
    const table = Float32Array.from({ length: ENERGY_TABLE_SIZE }, (_, k) => 2 * (1 - k / (ENERGY_TABLE_SIZE - 1)));
    const yours = px([0.1, 0.1, 0.1, 1 + 0.01], [0.1, 0.1, 0.1, 1 + 0.2], [0.1, 0.1, 0.1, 1 + 0.36], [0.1, 0.1, 0.1, 2]);
    expect(measurePixels(yours, yours.slice(), table).energyGain).toBe(2);
    expect(measurePixels(yours, yours.slice()).energyGain).toBe(0);
  });
});
