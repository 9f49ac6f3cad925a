/** pickRadiance (src/widgets/material/pick.ts): L_out = sum_i f_r E_i (n.l_i), as shaders/material.frag sums it. */
import { describe, expect, it } from 'vitest';
import type { BrdfValue, Vec3 } from '../../../src/brdf/index';
import { pickRadiance } from '../../../src/widgets/material/pick';

const n: Vec3 = [0, 0, 1];
/** A white Lambertian surface: f_r = 1 / pi, all of it diffuse. */
const lambert = (): BrdfValue => ({ diffuse: [1 / Math.PI, 1 / Math.PI, 1 / Math.PI], specular: [0, 0, 0] });
const white: Vec3 = [1, 1, 1];

describe('pickRadiance', () => {
  it('a white Lambertian surface facing a light of intensity pi reads 1 (the shader header)', () => {
    const L = pickRadiance(lambert, n, [{ direction: [0, 0, 1], color: white, intensity: Math.PI }]);
    for (const c of L) expect(c).toBeCloseTo(1, 14);
  });

  it('weights each light by its colour, its intensity and n.l, and sums the lights', () => {
    const tilt = Math.PI / 3; // n.l = cos 60 degrees = 1/2
    const L = pickRadiance(lambert, n, [
      { direction: [0, 0, 2], color: [1, 0.5, 0], intensity: Math.PI },
      { direction: [Math.sin(tilt), 0, Math.cos(tilt)], color: white, intensity: 2 * Math.PI },
    ]);
    const want = [1 + 1, 0.5 + 1, 0 + 1];
    for (let c = 0; c < 3; c++) expect(L[c]).toBeCloseTo(want[c]!, 14);
  });

  it('a light at or below the horizon adds nothing, whatever the BRDF says there', () => {
    const L = pickRadiance(lambert, n, [
      { direction: [1, 0, 0], color: white, intensity: 5 },
      { direction: [0, 0, -1], color: white, intensity: 5 },
    ]);
    expect(L).toEqual([0, 0, 0]);
  });
});
