/**
 * The ray labels of the polar lobe plot (src/plots/polar.ts placeRayLabels): at a view straight down
 * the normal the v, mirror and peak rays coincide, and their labels must not be drawn over each
 * other; apart, each sits at its own ray.
 */
import { describe, expect, it } from 'vitest';
import { CLOSE_RAYS_RAD, LOBE_FRAME, placeRayLabels, polarPoint } from '../../../src/plots/polar';

const F = LOBE_FRAME;
const R = F.radius + 36;
const DEG = Math.PI / 180;
/** The layout's own estimate of a label's width (7.5 px a character at 12 px bold). */
const width = (text: string) => text.length * 7.5;

describe('placeRayLabels', () => {
  it('lays coinciding rays out in one row, left to right, without overlap, centred on the ray', () => {
    const labels = [
      { t: 0, text: 'v' },
      { t: 0, text: 'mirror' },
      { t: 0, text: 'peak' },
    ];
    const p = placeRayLabels(labels, R, -F.cx, F.width - F.cx);
    for (let i = 1; i < p.length; i++) {
      expect(p[i]!.y).toBe(p[0]!.y);
      expect(p[i]!.x).toBeGreaterThanOrEqual(p[i - 1]!.x + width(labels[i - 1]!.text));
    }
    const left = p[0]!.x;
    const right = p[2]!.x + width('peak');
    // Centred on the 0 degree ray (x = 0) to a float's rounding.
    expect((left + right) / 2).toBeCloseTo(0, 9);
  });

  it('keeps a row inside the plot near the horizon', () => {
    const labels = [
      { t: 88 * DEG, text: 'mirror' },
      { t: 89 * DEG, text: 'peak' },
    ];
    const p = placeRayLabels(labels, R, -F.cx, F.width - F.cx);
    expect(p[1]!.x + width('peak')).toBeLessThanOrEqual(F.width - F.cx);
  });

  it('leaves rays further apart than the threshold at their own angle', () => {
    const t = [-30 * DEG, 30 * DEG, 30 * DEG + 2 * CLOSE_RAYS_RAD];
    const p = placeRayLabels(
      t.map((a, i) => ({ t: a, text: `r${i}` })),
      R,
      -F.cx,
      F.width - F.cx,
    );
    t.forEach((a, i) => {
      const [x, y] = polarPoint(a, R);
      expect(p[i]).toEqual({ x, y, anchor: a < 0 ? 'end' : 'start' });
    });
  });
});
