import { INV_PI } from './constants';

/**
 * GGX / Trowbridge-Reitz normal distribution function.
 * Walter, Marschner, Li, Torrance 2007, "Microfacet Models for Refraction through Rough
 * Surfaces", eq. 33: D = a^2 / (pi ((n.h)^2 (a^2 - 1) + 1)^2).
 *
 * Written in the Lagrange form used by Filament (shaders/src/brdf.fs, D_GGX): with
 * s = |n x h|^2 = 1 - (n.h)^2, the denominator (n.h)^2 (a^2 - 1) + 1 equals s + (n.h)^2 a^2, and
 * D = (a / (s + (n.h)^2 a^2))^2 / pi. Passing s from a cross product avoids the cancellation of
 * 1 - (n.h)^2 near the peak, which destroys the textbook form in fp16 (see precision.ts).
 *
 * @param NdotH cosine between the normal and the half vector
 * @param NxH2 |n x h|^2 (= 1 - NdotH^2 in exact arithmetic)
 * @param alpha GGX width, roughness^2
 */
export function D_GGX(NdotH: number, NxH2: number, alpha: number): number {
  if (NdotH <= 0) return 0;
  const k = alpha / (NxH2 + NdotH * NdotH * alpha * alpha);
  return k * k * INV_PI;
}
