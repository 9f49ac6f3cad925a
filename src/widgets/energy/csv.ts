/** The numbers <pbr-energy> plots, as CSV (src/plots/csv.ts): one row per curve node, both panels. */
import { ENERGY_GEOMETRIES } from '../../plots/energy';
import type { CsvTable } from '../../plots/csv';
import type { EnergyReadout } from './readout';

/** Panel codes of the `panel` column. */
const PANELS = ['albedo', 'average'] as const;

export function energyCsv(r: EnergyReadout): CsvTable {
  const rows: number[][] = [];
  PANELS.forEach((panel, p) => {
    for (const curve of r[panel]) {
      const g = ENERGY_GEOMETRIES.indexOf(curve.geometry);
      for (const pt of curve.points) rows.push([p, g, curve.multiScatter ? 1 : 0, pt.x, pt.y]);
    }
  });
  return {
    meta: {
      widget: 'pbr-energy',
      roughness: String(r.roughness),
      panel: '0 = directional albedo E(n.v) at this roughness (x = n.v); 1 = average E_avg (x = roughness)',
      geometry: ENERGY_GEOMETRIES.map((g, i) => `${i} = ${g}`).join('; '),
      multi_scatter: '1 = with multiple-scattering compensation',
    },
    columns: ['panel', 'geometry', 'multi_scatter', 'x', 'E'],
    rows,
  };
}
