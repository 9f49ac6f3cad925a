/**
 * The shipped energy tables (src/brdf/data/energyTables.json) equal a fresh quadrature build.
 * With UPDATE_TABLES=1 (`npm run gen:tables`) the file is rewritten instead.
 */
import { expect, test } from 'vitest';
import { writeFileSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { GEOMETRY_MODELS, ENERGY_LUT_SIZE, ENERGY_U_WARP, MIN_ROUGHNESS, energyTable } from '../../../src/brdf/index';
import { buildEnergyTable } from '../../../src/brdf/integrate/energy';

const file = fileURLToPath(new URL('../../../src/brdf/data/energyTables.json', import.meta.url));

test.each(GEOMETRY_MODELS)('%s: shipped table = quadrature build (to the 15 digits stored)', (geometry) => {
  const built = buildEnergyTable(geometry);
  if (process.env.UPDATE_TABLES) return;
  const shipped = energyTable(geometry);
  expect(shipped.size).toBe(ENERGY_LUT_SIZE);
  for (let k = 0; k < built.E.length; k++) expect(Math.abs(shipped.E[k]! - built.E[k]!)).toBeLessThan(1e-14);
});

if (process.env.UPDATE_TABLES) {
  test('rewrite src/brdf/data/energyTables.json', () => {
    const tables = Object.fromEntries(GEOMETRY_MODELS.map((g) => [g, Array.from(buildEnergyTable(g).E, (x) => Number(x.toPrecision(15)))]));
    writeFileSync(file, `${JSON.stringify({ size: ENERGY_LUT_SIZE, uWarp: ENERGY_U_WARP, minRoughness: MIN_ROUGHNESS, tables })}\n`);
  });
}
