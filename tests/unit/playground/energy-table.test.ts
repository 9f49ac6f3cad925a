/**
 * The energy-gain overlay's table (src/gl/playground/energy-table.ts) on the TS reference as the
 * "GPU": a white Lambert is exactly 1 at every node and never marked, the reference at the
 * playground's default material stays below 1, three times the reference is marked, and the
 * lookup interpolates the nodes as the composite does.
 */
import { describe, expect, it } from 'vitest';
import type { Material, Vec3 } from '../../../src/brdf/index';
import { INV_PI } from '../../../src/brdf/index';
import { hexToLinear } from '../../../src/color/srgb';
import { referenceEvaluator } from '../../../src/gl/playground/check-inputs';
import { ENERGY_TABLE_SIZE, energyAt, energyTableNdotV, gainsEnergy } from '../../../src/gl/playground/energy-lookup';
import { energyTable } from '../../../src/gl/playground/energy-table';
import { PLAYGROUND_SCHEMA } from '../../../src/state/playground';

const white: Material = { albedo: [1, 1, 1], metallic: 0, roughness: 0.4 };
const defaults: Material = {
  albedo: hexToLinear(PLAYGROUND_SCHEMA.albedo.default),
  metallic: PLAYGROUND_SCHEMA.metallic.default,
  roughness: PLAYGROUND_SCHEMA.roughness.default,
};

const scale = (v: Vec3, k: number): Vec3 => [v[0] * k, v[1] * k, v[2] * k];
/** A reader's "white Lambert": f = albedo / pi where the BRDF is defined, no specular lobe. */
const lambert = referenceEvaluator({
  brdf: (s, ref) => ({ ...ref, diffuse: scale(s.material.albedo, ref.valid ? INV_PI : 0), specular: [0, 0, 0] }),
});
const tripled = referenceEvaluator({ brdf: (_, ref) => ({ ...ref, diffuse: scale(ref.diffuse, 3), specular: scale(ref.specular, 3) }) });

describe('the energy table', () => {
  it('of a white Lambert is 1 at every node to 1e-12, far inside the limit, at any roughness', async () => {
    for (const roughness of [0, 0.4, 1]) {
      const table = await energyTable(lambert, { ...white, roughness });
      // The rule over half vectors integrates n.l / pi exactly up to float64 rounding (1e-12 covers the sum of ~6,000 nodes).
      for (const E of table) expect(Math.abs(E - 1)).toBeLessThan(1e-12);
      for (let k = 0; k < ENERGY_TABLE_SIZE; k++) expect(gainsEnergy(table, energyTableNdotV(k))).toBe(false);
    }
  });

  it("of the reference at the playground's default material stays below 1 (nothing marked); three times it is marked at every n.v", async () => {
    const reference = await energyTable(referenceEvaluator(), defaults);
    expect(Math.max(...reference)).toBeLessThan(1);
    const three = await energyTable(tripled, defaults);
    for (let k = 0; k < ENERGY_TABLE_SIZE; k++) {
      expect(three[k]).toBeCloseTo(3 * reference[k]!, 6);
      expect(gainsEnergy(three, energyTableNdotV(k))).toBe(true);
    }
  });

  it('of the reference on a smooth white dielectric exceeds 1 toward grazing: specular F plus a diffuse weighted by 1 - F(v.h), not 1 - F(n.v)', async () => {
    const table = await energyTable(referenceEvaluator(), { ...white, roughness: 0.05 });
    // Measured 1.53 at n.v = 0.1 (F(0.1) = 0.6 reflected specularly, the diffuse still near 1 where v.h is large).
    expect(energyAt(table, 0.1)).toBeGreaterThan(1.2);
    expect(energyAt(table, 1)).toBeLessThan(1);
  });
});

describe('energyAt', () => {
  const ramp = Float32Array.from({ length: ENERGY_TABLE_SIZE }, (_, k) => k);
  it('returns a node at its n.v and interpolates linearly in sqrt(n.v) between nodes', () => {
    expect(energyAt(ramp, energyTableNdotV(5))).toBeCloseTo(5, 5);
    const mid = ((Math.sqrt(energyTableNdotV(5)) + Math.sqrt(energyTableNdotV(6))) / 2) ** 2;
    expect(energyAt(ramp, mid)).toBeCloseTo(5.5, 5);
    expect(energyAt(ramp, 1)).toBe(ENERGY_TABLE_SIZE - 1);
    expect(energyAt(ramp, -0.2)).toBe(0);
  });
});
