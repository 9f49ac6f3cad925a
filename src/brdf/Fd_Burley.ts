import { INV_PI } from './constants';
import { F_Schlick } from './F_Schlick';

/**
 * Disney diffuse. Burley 2012, "Physically-Based Shading at Disney", sec. 5.3, eq. in the
 * "Diffuse" paragraph: f_d = (1 / pi) (1 + (F_D90 - 1)(1 - n.l)^5)(1 + (F_D90 - 1)(1 - n.v)^5),
 * F_D90 = 0.5 + 2 roughness (l.h)^2, with the perceptual roughness. Symmetric in v and l.
 * It carries its own grazing retro-reflection, so it is not multiplied by (1 - F).
 */
export function Fd_Burley(NdotV: number, NdotL: number, LdotH: number, roughness: number): number {
  const F90 = 0.5 + 2 * roughness * LdotH * LdotH;
  return F_Schlick(NdotL, 1, F90) * F_Schlick(NdotV, 1, F90) * INV_PI;
}
