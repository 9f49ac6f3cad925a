/**
 * Schlick's Fresnel approximation, one channel.
 * Schlick 1994, "An Inexpensive BRDF Model for Physically-based Rendering", eq. 15:
 * F = F0 + (F90 - F0) (1 - cos)^5.
 */
export function F_Schlick(VdotH: number, F0: number, F90 = 1): number {
  const x = 1 - VdotH;
  const x2 = x * x;
  return F0 + (F90 - F0) * x2 * x2 * x;
}

/** Hemispherical cosine-weighted average of Schlick's F with F90 = 1: (1 + 20 F0) / 21. */
export function F_avg_Schlick(F0: number): number {
  return F0 + (1 - F0) / 21;
}
