/** <pbr-ibl>'s error table as CSV (src/plots/csv.ts): each method against the ground truth. */
import type { CsvTable } from '../../plots/csv';
import type { IblReadout } from './readout';

/** Method codes of the `method` column, in the readout's names. */
const METHODS = ['split-sum', 'three-pmrem'] as const;

export function iblCsv(r: IblReadout): CsvTable {
  const meta: Record<string, string> = {
    widget: 'pbr-ibl',
    environment: r.environment.id,
    method: METHODS.map((m, i) => `${i} = ${m}`).join('; '),
    ground_truth_samples: `${r.groundTruth.samples} of ${r.groundTruth.target}`,
    pixels: String(r.pixels),
  };
  for (const [key, value] of Object.entries(r.params)) meta[key] = String(value);
  return {
    meta,
    columns: ['method', 'rmse', 'max_abs_error', 'precompute_ms'],
    rows: r.modes.map((m) => [METHODS.indexOf(m.name), m.rmse, m.maxAbsError, m.precomputeMs]),
  };
}
