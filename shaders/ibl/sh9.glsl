// Irradiance from nine spherical-harmonic coefficients (Ramamoorthi and Hanrahan 2001, "An
// Efficient Representation for Irradiance Environment Maps"): the environment's radiance is
// projected onto the real SH of bands 0..2 (L_lm, eq. 2, summed over the equirect's texels in
// src/gl/ibl/sh9.ts), each band convolved with the clamped cosine, E_lm = A_l L_lm
// (eq. 7, A0 = pi, A1 = 2 pi / 3, A2 = pi / 4, eq. 9), and E(n) = sum E_lm Y_lm(n) (eq. 10).
// The coefficients arrive already multiplied by A_l (irradiance, not irradiance / pi); the basis
// constants SH_K* are generated from src/gl/ibl/constants.ts. Order: 00, 1-1, 10, 11, 2-2, 2-1,
// 20, 21, 22; world axes (y up), the same as the projection.

// #region shIrradiance
vec3 shIrradiance(vec3 E[9], vec3 n) {
  return E[0] * SH_K00
    + E[1] * (SH_K1 * n.y) + E[2] * (SH_K1 * n.z) + E[3] * (SH_K1 * n.x)
    + E[4] * (SH_K2 * n.x * n.y) + E[5] * (SH_K2 * n.y * n.z)
    + E[6] * (SH_K20 * (3.0 * n.z * n.z - 1.0))
    + E[7] * (SH_K2 * n.x * n.z) + E[8] * (SH_K22 * (n.x * n.x - n.y * n.y));
}
// #endregion shIrradiance
