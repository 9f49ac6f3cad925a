import { describe, expect, test } from 'vitest';
import { parseCsv, toCsv } from '../../../src/plots/csv';
import { buildLobePlot, lobeCsv, LOBE_CSV_COLUMNS } from '../../../src/plots/lobe-plot';
import { lobeModel } from '../../../src/plots/lobe';

const plot = buildLobePlot({
  material: { albedo: [0.95, 0.64, 0.54], metallic: 1, roughness: 0.27 },
  lobe: lobeModel({ geometry: 'smith-height-correlated' }),
  compare: lobeModel({ geometry: 'schlick-ggx', fresnel: 'exact' }),
  thetaDeg: 63.5,
  phiDeg: 12,
  quantity: 'fr-cos',
  channel: 'luminance',
});

describe('CSV', () => {
  test('round-trips every plotted number exactly', () => {
    const table = lobeCsv(plot);
    const back = parseCsv(toCsv(table));
    expect(back.columns).toEqual([...LOBE_CSV_COLUMNS, 'compare_diffuse', 'compare_specular', 'compare_total']);
    expect(back.meta).toEqual(table.meta);
    expect(back.rows.length).toBe(plot.main.samples.length);
    back.rows.forEach((row, i) => {
      const s = plot.main.samples[i]!;
      const c = plot.compare!.samples[i]!;
      // Object.is: bit-exact, -0 included; String(x) is the shortest round-tripping decimal.
      expect(row.map((x) => (Object.is(x, 0) ? 0 : x))).toEqual(
        [s.t * (180 / Math.PI), s.l[0], s.l[1], s.l[2], s.diffuse, s.specular, s.total, c.diffuse, c.specular, c.total].map((x) => (Object.is(x, 0) ? 0 : x)),
      );
    });
  });

  test('records the parameters that made the plot', () => {
    const meta = lobeCsv(plot).meta;
    expect(meta.theta_v_deg).toBe('63.5');
    expect(meta.phi_deg).toBe('12');
    expect(meta.roughness).toBe('0.27');
    expect(meta.compare_model).toContain('Schlick-GGX');
  });

  test('refuses text that would break the format', () => {
    expect(() => toCsv({ meta: {}, columns: ['a,b'], rows: [] })).toThrow();
    expect(() => toCsv({ meta: { k: 'x\ny' }, columns: ['a'], rows: [] })).toThrow();
    expect(() => toCsv({ meta: {}, columns: ['a', 'b'], rows: [[1]] })).toThrow();
    expect(() => parseCsv('a,b\n1\n')).toThrow();
  });

  test('keeps extreme values', () => {
    const rows = [[Number.MIN_VALUE, 1e308, -0.1 - 0.2, 1 / 3]];
    expect(parseCsv(toCsv({ meta: {}, columns: ['a', 'b', 'c', 'd'], rows })).rows).toEqual(rows);
  });
});
