/** The furnace's table as CSV (src/plots/csv.ts): one row per sphere, the ground truth and the fast path. */
import type { CsvTable } from '../../plots/csv';
import type { FurnaceReadout } from './readout';

export function furnaceCsv(r: FurnaceReadout): CsvTable {
  return {
    meta: {
      widget: 'pbr-furnace',
      geometry: r.geometry,
      samples: `${r.samples} of ${r.targetSamples}${r.converged ? ' (converged)' : ' (still converging)'}`,
      albedo: r.spheres.map((s) => s.albedo).join(' '),
      energy: 'reflected energy for incoming radiance 1: centre pixel (n.v = 1), and min and max over the sphere',
    },
    columns: ['roughness', 'metallic', 'compensated', 'truth_centre', 'truth_min', 'truth_max', 'fast_centre', 'fast_min', 'fast_max'],
    rows: r.spheres.map((s) => [
      s.roughness,
      s.metallic,
      s.compensated ? 1 : 0,
      s.truth.centre,
      s.truth.min,
      s.truth.max,
      s.fast.centre,
      s.fast.min,
      s.fast.max,
    ]),
  };
}
