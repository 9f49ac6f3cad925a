/** The materials and lobe parameters the 2D and 3D lobe tests share. */
import type { Material } from '../../../src/brdf';
import { lobeModel, type LobeParams } from '../../../src/plots/lobe';

export const DEG = Math.PI / 180;
export const gold: Material = { albedo: [1, 0.78, 0.34], metallic: 1, roughness: 0.4 };
export const plastic: Material = { albedo: [0.2, 0.5, 0.8], metallic: 0, roughness: 0.5 };

/** Gold, height-correlated Smith, 40 degrees from the normal, f_r cos in luminance, with overrides. */
export function params(over: Partial<LobeParams> = {}): LobeParams {
  return {
    material: gold,
    lobe: lobeModel({ geometry: 'smith-height-correlated' }),
    thetaV: 40 * DEG,
    phi: 0,
    quantity: 'fr-cos',
    channel: 'luminance',
    ...over,
  };
}
