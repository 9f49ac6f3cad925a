import type { Model } from './models';
import { resolveModel } from './models';
import { splitSumQuadrature, type SplitSum } from './integrate/splitSum';
import { energyTable, lookupEnergy } from './integrate/energy';
import { integrate1D } from './integrate/gaussLegendre';

/**
 * Split-sum scale and bias (Karis 2013): integral of f_spec cos = F0 scale + bias with F90 = 1.
 * Single scattering with the model's G; zero where the BRDF is (n.v <= 0).
 */
export function splitSum(NdotV: number, roughness: number, model?: Model): SplitSum {
  if (!(NdotV > 0)) return { scale: 0, bias: 0 };
  return splitSumQuadrature(Math.min(NdotV, 1), roughness, model);
}

/**
 * Directional albedo of the specular lobe with F = 1: integral f_spec cos dl.
 * With multiScatter, the Kulla-Conty lobe adds 1 - E_table(n.v) (its integral, exactly), so the
 * result is 1 up to the table's interpolation error.
 */
export function directionalAlbedo(NdotV: number, roughness: number, model?: Model): number {
  const resolved = resolveModel(model);
  const { scale, bias } = splitSum(NdotV, roughness, resolved);
  const single = scale + bias;
  if (!resolved.multiScatter || !(NdotV > 0)) return single;
  return single + 1 - lookupEnergy(energyTable(resolved.geometry), NdotV, roughness);
}

const AVERAGE_NODES = 48;

/** E_avg = 2 integral_0^1 E(mu) mu dmu, the cosine-weighted hemispherical albedo (Kulla-Conty 2017). */
export function averageAlbedo(roughness: number, model?: Model): number {
  return 2 * integrate1D((mu) => directionalAlbedo(mu, roughness, model) * mu, 0, 1, AVERAGE_NODES);
}
