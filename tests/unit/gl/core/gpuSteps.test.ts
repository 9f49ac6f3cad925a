/**
 * The pure parts of the step machinery (src/gl/core/gpuSteps.ts): band sizing learns a pass's
 * cost and aims at STEP_MS, and a pass drawn in bands covers every row exactly once.
 */
import { describe, expect, it } from 'vitest';
import { BandSizer, MIN_BAND_ROWS, STEP_MS, drawInBands, type Rect } from '../../../../src/gl/core/gpuSteps';

/** Run a pass's bands to the end; `msPerRow` is what each row "costs". */
function runBands(height: number, msPerRow: number, blocking = false): Rect[] {
  const rects: Rect[] = [];
  const steps = drawInBands(
    `test/${height}/${msPerRow}/${blocking}`,
    64,
    height,
    1,
    (r) => {
      rects.push(r);
      return r.height * msPerRow;
    },
    blocking,
  );
  while (!steps.next().done);
  return rects;
}

describe('BandSizer', () => {
  it('starts with the smallest band, then sizes bands to STEP_MS from the measured rate', () => {
    const s = new BandSizer();
    expect(s.rows('a', 100, 128)).toBe(MIN_BAND_ROWS);
    // 4 rows of 100 units took 8 ms: 0.02 ms per unit, so STEP_MS (20 ms) is 10 rows of 100.
    s.record('a', 4, 100, 8);
    expect(s.rows('a', 100, 128)).toBe(Math.floor(STEP_MS / 2));
    expect(s.lastMs).toBe(8);
  });

  it('never goes below MIN_BAND_ROWS nor above the pass, and keeps kinds apart', () => {
    const s = new BandSizer();
    s.record('slow', 4, 100, 400);
    s.record('fast', 4, 100, 0.01);
    expect(s.rows('slow', 100, 128)).toBe(MIN_BAND_ROWS);
    expect(s.rows('fast', 100, 128)).toBe(128);
    expect(s.rows('fast', 100, 2)).toBe(2);
  });
});

describe('drawInBands', () => {
  for (const [height, msPerRow] of [
    [128, 3],
    [7, 50],
    [256, 0.1],
  ] as const)
    it(`covers rows 0..${height - 1} once each, in bands that follow the cost (${msPerRow} ms a row)`, () => {
      const rects = runBands(height, msPerRow);
      const rows = rects.flatMap((r) => Array.from({ length: r.height }, (_, k) => r.y + k));
      expect(rows).toEqual(Array.from({ length: height }, (_, k) => k));
      expect(rects.every((r) => r.x === 0 && r.width === 64)).toBe(true);
      // After the first (measured) band, none is much over STEP_MS unless it is the smallest band.
      for (const r of rects.slice(1)) if (r.height > MIN_BAND_ROWS) expect(r.height * msPerRow).toBeLessThanOrEqual(STEP_MS + msPerRow);
    });

  it('in blocking mode (the benchmark) draws the pass in one band', () => {
    expect(runBands(128, 3, true)).toEqual([{ x: 0, y: 0, width: 64, height: 128 }]);
  });
});
