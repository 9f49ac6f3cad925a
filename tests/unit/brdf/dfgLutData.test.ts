/**
 * The shipped DFG LUTs (src/brdf/data/dfg-lut-<geometry>.bin, what a page loads instead of
 * drawing the LUT on the GPU: src/gl/lut/dfgLut.ts) against the float64 reference: scale and
 * bias by the split-sum quadrature (splitSumQuadrature, 1e-4 of brute force), t by
 * dominantDirectionMix, on the node layout of splitSumTable. With UPDATE_TABLES=1
 * (`npm run gen:tables`) the files are written instead (DFG_GEOMETRY=<model> for one model:
 * ~30 ms a texel, 8 minutes a model here).
 *
 * Tolerance: half a unorm16 step (UNORM16_MAX_ERROR = 7.6e-6) plus 1e-12 of float noise, the
 * rounding the format adds; the bar is 2e-4. Checked at 48 texels per model spread over
 * the table (every texel would take minutes), the edges included.
 */
import { existsSync, readFileSync, writeFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { expect, test } from 'vitest';
import { GEOMETRY_MODELS, type GeometryModel } from '../../../src/brdf/index';
import { DFG_LUT_CHANNELS, DFG_LUT_TABLE_SIZE, decodeDfgLut, dfgLutFileName, dfgLutTexel, encodeDfgLut } from '../../../src/brdf/data/dfgLut';
import { UNORM16_MAX_ERROR } from '../../../src/brdf/data/unorm16';

const fileOf = (g: GeometryModel) => fileURLToPath(new URL(`../../../src/brdf/data/${dfgLutFileName(g)}`, import.meta.url));
const models = process.env.DFG_GEOMETRY ? GEOMETRY_MODELS.filter((g) => g === process.env.DFG_GEOMETRY) : GEOMETRY_MODELS;
const size = DFG_LUT_TABLE_SIZE;

/** 48 texels: the four corners, and a fixed scatter over the rest (a 7 x 7 lattice, offset). */
function checkedTexels(): [number, number][] {
  const out: [number, number][] = [
    [0, 0],
    [size - 1, 0],
    [0, size - 1],
    [size - 1, size - 1],
  ];
  for (let a = 0; a < 7; a++) for (let b = 0; b < 7; b++) if (out.length < 48) out.push([(a * 19 + b * 5 + 3) % size, (b * 18 + a * 7 + 1) % size]);
  return out;
}

if (process.env.UPDATE_TABLES) {
  test.each(models)(
    'write src/brdf/data/ the LUT of %s',
    (geometry) => {
      const values = new Float64Array(size * size * DFG_LUT_CHANNELS);
      for (let j = 0; j < size; j++) for (let i = 0; i < size; i++) values.set(dfgLutTexel(i, j, geometry), (j * size + i) * DFG_LUT_CHANNELS);
      writeFileSync(fileOf(geometry), encodeDfgLut(values));
    },
    3_600_000,
  );
} else {
  test.each(models)('%s: shipped LUT = float64 quadrature within half a unorm16 step', (geometry) => {
    expect(existsSync(fileOf(geometry)), `${dfgLutFileName(geometry)}: run npm run gen:tables`).toBe(true);
    const shipped = decodeDfgLut(new Uint8Array(readFileSync(fileOf(geometry))));
    let worst = 0;
    for (const [i, j] of checkedTexels()) {
      const exact = dfgLutTexel(i, j, geometry);
      for (let c = 0; c < DFG_LUT_CHANNELS; c++) worst = Math.max(worst, Math.abs(shipped[(j * size + i) * DFG_LUT_CHANNELS + c]! - exact[c]!));
    }
    expect(worst).toBeLessThanOrEqual(UNORM16_MAX_ERROR + 1e-12);
    expect(worst).toBeLessThan(2e-4);
  });
}
