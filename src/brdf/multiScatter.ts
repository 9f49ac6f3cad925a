import { INV_PI } from './constants';
import { F_avg_Schlick } from './F_Schlick';

/**
 * Kulla and Conty 2017, "Revisiting Physically Based Shading at Imageworks" (SIGGRAPH course
 * notes), sec. "Multiple scattering", eq. for f_ms: the energy lost by single scattering,
 *   f_ms = (1 - E(v)) (1 - E(l)) / (pi (1 - E_avg)),
 * which is reciprocal and integrates (with cosine) to exactly 1 - E(v). E is the directional
 * albedo with F = 1. The arguments are the losses lossV = 1 - E(v), lossL = 1 - E(l) and
 * lossAvg = 1 - E_avg, passed directly so they keep their digits as E -> 1 (the GLSL twin,
 * shaders/brdf/multiScatter.glsl, reads them from a texture that stores 1 - E for that reason).
 * Zero when single scattering loses nothing.
 */
export function f_ms_KullaConty(lossV: number, lossL: number, lossAvg: number): number {
  return lossAvg > 0 ? (lossV * lossL * INV_PI) / lossAvg : 0;
}

/**
 * Kulla and Conty 2017, ibid., the Fresnel of the multiply scattered light:
 * F_ms = F_avg^2 E_avg / (1 - F_avg (1 - E_avg)), = 1 when F_avg = 1. F_avg is Schlick's
 * hemispherical average (1 + 20 F0) / 21 for both Fresnel models (a second-order effect in an
 * already approximate term).
 */
export function F_ms_KullaConty(F0: number, Eavg: number): number {
  const Favg = F_avg_Schlick(F0);
  return (Favg * Favg * Eavg) / (1 - Favg * (1 - Eavg));
}
