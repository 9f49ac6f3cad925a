import { describe, expect, test } from 'vitest';
import { angleTicks, polarPoint, radialAxis, radialPath } from '../../../src/plots/polar';
import { pathPoints as parsePathPoints } from '../../e2e/helpers/svg';

describe('radial axis', () => {
  test('linear: the outer tick is at or beyond the maximum, ticks increase outward', () => {
    const axis = radialAxis('linear', 3.7, 200);
    expect(axis.domain[0]).toBe(0);
    expect(axis.domain[1]).toBeGreaterThanOrEqual(3.7);
    expect(axis.toRadius(axis.domain[1])).toBeCloseTo(200, 12);
    expect(axis.toRadius(3.7)).toBeLessThanOrEqual(200);
    expect(axis.ticks.length).toBeGreaterThanOrEqual(2);
    for (let i = 1; i < axis.ticks.length; i++) expect(axis.ticks[i]!.r).toBeGreaterThan(axis.ticks[i - 1]!.r);
    for (const t of axis.ticks) expect(Number(t.label)).toBeCloseTo(t.value, 12);
    expect(axis.fromRadius(axis.toRadius(1.234))).toBeCloseTo(1.234, 12);
  });

  test('log: four decades ending at a power of ten, labelled at the decades, zero at the centre', () => {
    const axis = radialAxis('log', 37, 200);
    expect(axis.domain[1]).toBe(100);
    expect(axis.domain[0]).toBeCloseTo(0.01, 15);
    expect(axis.ticks.map((t) => t.value)).toEqual([0.01, 0.1, 1, 10, 100]);
    expect(axis.toRadius(0)).toBe(0);
    expect(axis.toRadius(1e-9)).toBe(0);
    // Equal ratios, equal steps: one decade is a quarter of the radius.
    expect(axis.toRadius(1) - axis.toRadius(0.1)).toBeCloseTo(50, 10);
  });

  test('an all-zero lobe still gets a usable axis', () => {
    const axis = radialAxis('linear', 0, 100);
    expect(axis.domain[1]).toBeGreaterThan(0);
    expect(Number.isFinite(axis.toRadius(0))).toBe(true);
  });
});

describe('paths', () => {
  test('the drawn vertices sit at radius toRadius(value) along angle t', () => {
    const axis = radialAxis('linear', 2, 200);
    const pts = Array.from({ length: 37 }, (_, i) => ({ t: (i - 18) * (Math.PI / 36), value: 1 + Math.cos(i) }));
    const drawn = parsePathPoints(radialPath(pts, axis));
    expect(drawn.length).toBe(pts.length);
    drawn.forEach(([x, y], i) => {
      const [ex, ey] = polarPoint(pts[i]!.t, axis.toRadius(pts[i]!.value));
      // d3-shape writes 3 decimals (line.digits default), so each coordinate is within 5e-4 px.
      expect(Math.abs(x - ex)).toBeLessThanOrEqual(5e-4 + 1e-9);
      expect(Math.abs(y - ey)).toBeLessThanOrEqual(5e-4 + 1e-9);
    });
  });

  test('angle spokes every 10 degrees, labels every 30, the normal straight up', () => {
    const ticks = angleTicks(100);
    expect(ticks.map((t) => t.deg)).toEqual(Array.from({ length: 19 }, (_, i) => -90 + 10 * i));
    expect(ticks.filter((t) => t.label).map((t) => t.label!.text)).toEqual(['90°', '60°', '30°', '0°', '30°', '60°', '90°']);
    const up = ticks.find((t) => t.deg === 0)!;
    expect(up.x).toBeCloseTo(0, 12);
    expect(up.y).toBeCloseTo(-100, 12);
  });
});
