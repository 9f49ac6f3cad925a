import { describe, expect, test } from 'vitest';
import { directionalAlbedo, averageAlbedo, GEOMETRY_MODELS } from '../../../src/brdf';
import { albedoCurve, averageCurve, averageCurveAsync, energyHeadline, interpolateCurve, energyKeys } from '../../../src/plots/energy';

describe('energy curves are the reference', () => {
  test('E(mu) nodes are directionalAlbedo at the same inputs', () => {
    for (const key of energyKeys()) {
      const curve = albedoCurve(0.7, key, 9);
      expect(curve[0]!.x).toBeGreaterThan(0);
      for (const p of curve) expect(p.y).toBe(directionalAlbedo(p.x, 0.7, key));
    }
  });

  test('E_avg nodes are averageAlbedo at the same inputs', () => {
    const key = { geometry: 'smith-height-correlated' as const, multiScatter: false };
    for (const p of averageCurve(key, 5)) expect(p.y).toBe(averageAlbedo(p.x, key));
  });

  test('interpolation returns the nodes and stays between them', () => {
    const curve = [
      { x: 0, y: 1 },
      { x: 0.5, y: 3 },
      { x: 1, y: 2 },
    ];
    expect(interpolateCurve(curve, 0.5)).toBe(3);
    expect(interpolateCurve(curve, 0.25)).toBe(2);
    expect(interpolateCurve(curve, -1)).toBe(1);
    expect(interpolateCurve(curve, 2)).toBe(2);
  });
});

describe('the lost energy the plot shows', () => {
  test('a rough white metal facing the viewer reflects 1 - ln 2 in every Smith model', () => {
    // Exact value of the single-scatter GGX albedo at alpha = 1, mu = 1 (REFERENCES: split sum,
    // "known values"); the reference's quadrature reaches it to ~1e-12, 1e-9 allows other node counts.
    for (const geometry of GEOMETRY_MODELS) {
      expect(energyHeadline(1, { geometry, multiScatter: false }).facing).toBeCloseTo(1 - Math.LN2, 9);
    }
  });

  test('and about 41% on cosine-weighted average (height-correlated)', () => {
    // "about 0.41" (Kulla and Conty 2017, fig. of E_avg for GGX); 0.005 is the precision of "about".
    const h = energyHeadline(1, { geometry: 'smith-height-correlated', multiScatter: false });
    expect(Math.abs(h.average - 0.41)).toBeLessThan(0.005);
    expect(h.lostAverage).toBeCloseTo(1 - h.average, 15);
  });

  test('single scattering loses more as roughness grows', () => {
    for (const geometry of GEOMETRY_MODELS) {
      const c = averageCurve({ geometry, multiScatter: false }, 9);
      for (let i = 1; i < c.length; i++) expect(c[i]!.y).toBeLessThan(c[i - 1]!.y + 1e-9);
      expect(c[0]!.y).toBeGreaterThan(0.99);
    }
  });

  test('with compensation a white metal keeps its energy (to the table interpolation error)', () => {
    // The Kulla-Conty lobe adds 1 - E_table(mu), so the residual is E - E_table: the
    // interpolation error of the 32 x 32 table, within the 0.01 furnace bar of issue 5.
    for (const geometry of GEOMETRY_MODELS) {
      for (const r of [0.05, 0.15, 0.5, 1]) {
        for (const p of albedoCurve(r, { geometry, multiScatter: true }, 33)) expect(Math.abs(p.y - 1)).toBeLessThan(0.01);
      }
    }
  });

  test('the two conventions differ at grazing: height-correlated keeps more energy', () => {
    // REFERENCES: at mu = 0.02, r = 1, about 0.92 (height-correlated) against 0.60 (separable).
    const hc = directionalAlbedo(0.02, 1, { geometry: 'smith-height-correlated' });
    const sep = directionalAlbedo(0.02, 1, { geometry: 'smith-separable' });
    expect(hc).toBeGreaterThan(sep + 0.25);
  });
});

describe('asynchronous E_avg curves', () => {
  test('equal the synchronous ones, and concurrent callers share one computation', async () => {
    const key = { geometry: 'smith-separable' as const, multiScatter: true };
    let pauses = 0;
    const pause = async () => {
      pauses++;
    };
    const [a, b] = await Promise.all([averageCurveAsync(key, 4, pause), averageCurveAsync(key, 4, pause)]);
    expect(a).toBe(b);
    expect(pauses).toBe(4);
    for (const p of a) expect(p.y).toBe(averageAlbedo(p.x, key));
    expect(a.map((p) => p.x)).toEqual([0, 1 / 3, 2 / 3, 1]);
  });
});
