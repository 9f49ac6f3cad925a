// Exact unpolarised Fresnel reflectance of a dielectric. Twin of src/brdf/F_Dielectric.ts.
// Born and Wolf 1999, "Principles of Optics", sec. 1.5.2; Pharr, Jakob, Humphreys 2023,
// "Physically Based Rendering" 4th ed., eq. 9.5 and 9.6 (FrDielectric):
// r_par = (eta c_i - c_t) / (eta c_i + c_t), r_perp = (c_i - eta c_t) / (c_i + eta c_t),
// F = (r_par^2 + r_perp^2) / 2; total internal reflection gives 1.
//
// TS returns eta = Infinity for F0 = 1 (an infinitely dense medium, F = 1). GLSL has no portable
// infinity, so etaFromF0 returns MEDIUMP_FLT_MAX there (and caps larger eta at it) and
// F_Dielectric reads eta >= MEDIUMP_FLT_MAX as infinite. The cap is reached only for
// F0 > 1 - 4 / MEDIUMP_FLT_MAX = 0.99994, where it moves F by less than 6.1e-5.

// #region F_Dielectric
float F_Dielectric(float cosTheta, float eta) {
  if (eta >= MEDIUMP_FLT_MAX) return 1.0;
  float ci = clamp(cosTheta, 0.0, 1.0);
  float sin2t = (1.0 - ci * ci) / (eta * eta);
  if (sin2t >= 1.0) return 1.0;
  float ct = sqrt(1.0 - sin2t);
  float rPar = (eta * ci - ct) / (eta * ci + ct);
  float rPerp = (ci - eta * ct) / (ci + eta * ct);
  return 0.5 * (rPar * rPar + rPerp * rPerp);
}

// F0 = ((eta - 1) / (eta + 1))^2, so eta = (1 + sqrt(F0)) / (1 - sqrt(F0)).
float etaFromF0(float F0) {
  float s = sqrt(clamp(F0, 0.0, 1.0));
  if (s >= 1.0) return MEDIUMP_FLT_MAX;
  return min((1.0 + s) / (1.0 - s), MEDIUMP_FLT_MAX);
}
// #endregion F_Dielectric
