/**
 * Exact unpolarised Fresnel reflectance of a dielectric interface (light arriving from the side
 * with index 1, relative index eta = n_t / n_i).
 * Born and Wolf 1999, "Principles of Optics", sec. 1.5.2 (Fresnel equations); as in
 * Pharr, Jakob, Humphreys 2023, "Physically Based Rendering" 4th ed., eq. 9.5 and 9.6
 * (FrDielectric): r_par = (eta c_i - c_t) / (eta c_i + c_t), r_perp = (c_i - eta c_t) /
 * (c_i + eta c_t), F = (r_par^2 + r_perp^2) / 2; total internal reflection gives 1.
 *
 * @param cosTheta cosine of the incidence angle, clamped to [0, 1] (the incident side is fixed)
 * @param eta relative index of refraction (> 0; eta < 1 can reflect totally)
 */
export function F_Dielectric(cosTheta: number, eta: number): number {
  if (!Number.isFinite(eta)) return 1; // an infinitely dense medium reflects everything
  const ci = Math.min(1, Math.max(0, cosTheta));
  const sin2i = 1 - ci * ci;
  const sin2t = sin2i / (eta * eta);
  if (sin2t >= 1) return 1;
  const ct = Math.sqrt(1 - sin2t);
  const rPar = (eta * ci - ct) / (eta * ci + ct);
  const rPerp = (ci - eta * ct) / (ci + eta * ct);
  return (rPar * rPar + rPerp * rPerp) / 2;
}

/**
 * The relative index that gives a normal-incidence reflectance F0:
 * F0 = ((eta - 1) / (eta + 1))^2, so eta = (1 + sqrt(F0)) / (1 - sqrt(F0)).
 * F0 = 1 gives Infinity (F_Dielectric then returns 1 at every angle).
 */
export function etaFromF0(F0: number): number {
  const s = Math.sqrt(Math.min(1, Math.max(0, F0)));
  return s >= 1 ? Infinity : (1 + s) / (1 - s);
}
