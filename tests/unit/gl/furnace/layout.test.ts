/**
 * The furnace's pixel geometry, readout statistics, canvas layout, attribute lists and heat-map
 * scale (src/gl/furnace/layout.ts, src/state/furnace.ts, src/gl/furnace/heatmap.ts): the numbers the
 * readout reports are taken from the pixels they claim, and bad lists are clamped or refused.
 */
import { describe, expect, it } from 'vitest';
import {
  FURNACE_SPHERE_MARGIN,
  canvasLayout,
  cellRect,
  cellSize,
  centrePixel,
  chooseArrangement,
  MIN_SIDE_BY_SIDE_CELL_PX,
  sphereRadius,
  spherePixels,
  sphereStats,
  sphereValues,
  targetSize,
  texelOffset,
} from '../../../../src/gl/furnace/layout';
import { FURNACE_SCHEMA } from '../../../../src/state/furnace';
import { check } from '../../../../src/state/schema';
import { INFERNO, INFERNO_PROJECTOR } from '../../../../src/color/colorMaps';
import { HEAT_STOP_COUNT, heatColour, heatMap, heatPosition, heatTicks } from '../../../../src/gl/furnace/heatmap';

describe('sphere pixels', () => {
  it('cells are odd, so the centre pixel sits on the sphere centre with n.v = 1', () => {
    for (const r of [9, 48, 49, 160]) {
      const cell = cellSize(r);
      expect(cell % 2).toBe(1);
      const c = centrePixel(cell);
      const centre = spherePixels(cell).find((p) => p.x === c && p.y === c)!;
      expect(centre.NdotV).toBe(1);
      expect(centre.n).toEqual([0, 0, 1]);
    }
  });

  it('every pixel has a unit normal with n.v = n.z in (0, 1], and the count is the disc area', () => {
    const cell = cellSize(49);
    const pixels = spherePixels(cell);
    for (const p of pixels) {
      expect(Math.hypot(...p.n)).toBeCloseTo(1, 12);
      expect(p.NdotV).toBe(p.n[2]);
      expect(p.NdotV > 0 && p.NdotV <= 1).toBe(true);
    }
    // Pixel centres inside a disc of radius R: pi R^2 up to the perimeter, |error| < 2 pi R + 4 (Gauss circle bound).
    const R = sphereRadius(cell);
    expect(Math.abs(pixels.length - Math.PI * R * R)).toBeLessThan(2 * Math.PI * R + 4);
    expect(R).toBe(cell / 2 - FURNACE_SPHERE_MARGIN);
    // The rim is sampled: some pixel sees the surface at a grazing angle (n.v < 0.3, 73 degrees).
    expect(Math.min(...pixels.map((p) => p.NdotV))).toBeLessThan(0.3);
  });

  it('the readout takes centre, min and max from the sphere pixels of the right cell, bottom row first', () => {
    const t = targetSize(3, 2, cellSize(9));
    const data = new Float32Array(t.width * t.height * 4).fill(1); // the environment
    // Sphere (column 2, row 1): luminance = its pixel's n.v; every other sphere 0.5.
    for (let row = 0; row < 2; row++)
      for (let column = 0; column < 3; column++)
        for (const p of spherePixels(t.cell)) {
          const o = texelOffset(t, column, row, p.x, p.y);
          const y = column === 2 && row === 1 ? p.NdotV : 0.5;
          data.set([y, y, y], o);
        }
    const stats = sphereStats(data, t, 2, 1, 1);
    const nv = spherePixels(t.cell).map((p) => p.NdotV);
    expect(stats.centre).toBeCloseTo(1, 6);
    expect(stats.max).toBeCloseTo(1, 6);
    expect(stats.min).toBeCloseTo(Math.min(...nv), 6);
    expect(sphereStats(data, t, 0, 0, 1)).toEqual({ centre: 0.5, min: 0.5, max: 0.5 });
    // Luminance of grey y is y (the Rec. 709 weights sum to 1), to float64 rounding; scale applies.
    for (const [k, y] of sphereValues(data, t, 2, 1, 2).entries()) expect(y / 2).toBeCloseTo(Math.fround(nv[k]!), 12);
    // Metallic row 0 is the top of the image: the highest rows of a bottom-first buffer.
    expect(texelOffset(t, 0, 0, 0, 0)).toBe(t.cell * t.width * 4);
    expect(texelOffset(t, 0, 1, 0, 0)).toBe(0);
  });
});

describe('canvas layout', () => {
  it('panels and cells lie inside the canvas and do not overlap, in both arrangements', () => {
    for (const arrangement of ['side-by-side', 'stacked'] as const) {
      const L = canvasLayout(5, 2, arrangement);
      const rects = [0, 1].flatMap((k) => [0, 1].flatMap((row) => [0, 1, 2, 3, 4].map((col) => cellRect(L, k, col, row))));
      for (const r of rects) {
        expect(r.x >= 0 && r.y >= 0 && r.x + r.w <= L.width + 1e-9 && r.y + r.h <= L.height + 1e-9).toBe(true);
      }
      for (let i = 0; i < rects.length; i++)
        for (let j = i + 1; j < rects.length; j++) {
          const a = rects[i]!;
          const b = rects[j]!;
          const overlap = a.x < b.x + b.w && b.x < a.x + a.w && a.y < b.y + b.h && b.y < a.y + a.h;
          expect(overlap, `cells ${i} and ${j} (${arrangement})`).toBe(false);
        }
    }
  });

  it('side by side only when each sphere gets at least MIN_SIDE_BY_SIDE_CELL_PX CSS pixels', () => {
    const width = canvasLayout(5, 1, 'side-by-side').width;
    expect(chooseArrangement(5, width * MIN_SIDE_BY_SIDE_CELL_PX + 0.01)).toBe('side-by-side');
    expect(chooseArrangement(5, width * MIN_SIDE_BY_SIDE_CELL_PX - 1)).toBe('stacked');
  });
});

describe('attribute lists', () => {
  const R = FURNACE_SCHEMA.roughness;
  it('reads spaces and commas; the default is the issue row 0.05 .. 1', () => {
    expect(R.default).toEqual([0.05, 0.25, 0.5, 0.75, 1]);
    expect(check(R, '0.1, 0.2  0.3', [])).toEqual({ ok: true, value: [0.1, 0.2, 0.3] });
  });
  it('clamps out-of-range values and says which', () => {
    const r = check(R, '-0.5 0.5 2', [0.3]);
    expect(r.ok && r.value).toEqual([0, 0.5, 1]);
    expect(r.message).toMatch(/-0\.5 clamped to 0, 2 clamped to 1/);
  });
  it('refuses an unreadable list and keeps the previous one', () => {
    const r = check(R, '0.5 rough', [0.3, 0.6]);
    expect(r.ok).toBe(false);
    expect(r.message).toMatch(/"rough" is not a number; kept "0.3 0.6"/);
    expect(check(R, '   ', [0.3]).ok).toBe(false);
  });
  it('keeps at most maxCount values', () => {
    const r = check(FURNACE_SCHEMA.metallic, '0 0.2 0.4 0.6 0.8 1', [1]);
    expect(r.ok && r.value).toEqual([0, 0.2, 0.4, 0.6]);
    expect(r.message).toMatch(/at most 4 values/);
  });
});

describe('heat map scale', () => {
  it('maps |1 - L| logarithmically from 1e-4 (darkest) to 1 (brightest), clamped', () => {
    expect(heatPosition(1e-4)).toBeCloseTo(0, 12);
    expect(heatPosition(1e-2)).toBeCloseTo(0.5, 12);
    expect(heatPosition(1)).toBeCloseTo(1, 12);
    expect(heatPosition(0)).toBe(0);
    expect(heatPosition(-0.5)).toBeCloseTo(heatPosition(0.5), 12);
    const stops = heatMap().stops;
    expect(stops).toHaveLength(HEAT_STOP_COUNT);
    expect(heatColour(0)).toEqual(stops[0]);
    expect(heatColour(1)).toEqual(stops[stops.length - 1]);
    expect(heatTicks().map((t) => t.label)).toEqual(['10⁻⁴', '10⁻³', '10⁻²', '10⁻¹', '1']);
  });
  it.each([
    ['default', INFERNO],
    ['projector', INFERNO_PROJECTOR],
  ])('is monotonic in brightness (sum of sRGB channels) in the %s mode, so more error never looks darker', (_mode, map) => {
    let previous = -1;
    for (let t = 0; t <= 1; t += 1 / 64) {
      const c = heatColour(t, map);
      const b = c[0] + c[1] + c[2];
      expect(b).toBeGreaterThan(previous);
      previous = b;
    }
  });
});
