/** Where <pbr-energy>'s "lost: 1 − E" label goes: inside the band, clear of every line, or nowhere. */
import { describe, expect, test } from 'vitest';
import { LOST_LABEL_PAD, placeLostLabel, segmentToRect, type Polyline } from '../../../src/widgets/energy/lost-label';

const PLOT = { left: 0, top: 0, right: 200, bottom: 100 };
const SIZE = { width: 40, height: 10 };
/** E = 1 at y = 10; a curve falling from y = 20 (left) to y = 90 (right). */
const TOP = 10;
const BAND: Polyline = [
  [0, 20],
  [200, 90],
];
const TOP_LINE: Polyline = [
  [0, TOP],
  [200, TOP],
];

function boxAt([x, y]: readonly [number, number]) {
  return { left: x - SIZE.width / 2, right: x + SIZE.width / 2, top: y - SIZE.height / 2, bottom: y + SIZE.height / 2 };
}

describe('placeLostLabel', () => {
  test('inside the band, at least the pad away from the curve, the top line and a crossing line', () => {
    // A second curve crossing the band's widest part, as the Schlick-GGX curve does at roughness 1.
    const crossing: Polyline = [
      [100, 10],
      [200, 60],
    ];
    const at = placeLostLabel({ size: SIZE, band: BAND, top: TOP, obstacles: [BAND, TOP_LINE, crossing], plot: PLOT });
    expect(at).not.toBeNull();
    const box = boxAt(at!);
    for (const line of [BAND, TOP_LINE, crossing]) {
      for (let i = 1; i < line.length; i++) expect(segmentToRect([line[i - 1]!, line[i]!], box)).toBeGreaterThanOrEqual(LOST_LABEL_PAD);
    }
    expect(box.top).toBeGreaterThan(TOP);
  });

  test('no place when the band is thinner than the label', () => {
    const thin: Polyline = [
      [0, 14],
      [200, 16],
    ];
    expect(placeLostLabel({ size: SIZE, band: thin, top: TOP, obstacles: [thin, TOP_LINE], plot: PLOT })).toBeNull();
  });
});

describe('segmentToRect', () => {
  const box = { left: 0, top: 0, right: 10, bottom: 10 };
  test('0 for a segment through the box, the gap otherwise', () => {
    expect(
      segmentToRect(
        [
          [-5, 5],
          [15, 5],
        ],
        box,
      ),
    ).toBe(0);
    expect(
      segmentToRect(
        [
          [13, -5],
          [13, 15],
        ],
        box,
      ),
    ).toBe(3);
    expect(
      segmentToRect(
        [
          [13, 14],
          [20, 20],
        ],
        box,
      ),
    ).toBe(5);
  });
});
