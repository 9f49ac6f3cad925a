// The directional-albedo (energy) table E(n.v, roughness) of the Kulla-Conty compensation and
// the exact average of its interpolant. Twin of src/brdf/integrate/energy.ts (energyU, energyMu,
// energyY, lookupEnergy as lookupEnergyAndLoss, lookupEnergyLost).
//
// Texture (src/gl/material/energyTexture.ts): ENERGY_LUT_SIZE^2 RG32F, texel (i, j) = (E, 1 - E), both
// from the float64 table, at u_i = i / (N - 1) on the warped n.v axis
// u = mu (1 + w) / (mu + w), w = ENERGY_U_WARP alpha, and roughness row j (energyRowRoughness).
// The loss 1 - E is stored, not recomputed: at low roughness it falls below what an fp32 E near 1
// resolves (spacing 6e-8), and f_ms is a product of two losses.
// Bilinear interpolation by hand with texelFetch between integer nodes clamped to the edge,
// exactly energy.ts's nodeAxis(), independent of the texture's filter mode. The n.v axis is laid
// out with energyAlpha (brdf/roughness.glsl).
#include "brdf/roughness.glsl"

// #region lookupEnergy
float energyU(float NdotV, float alpha) {
  float mu = clamp(NdotV, 0.0, 1.0);
  float w = alpha * ENERGY_U_WARP;
  return mu * (1.0 + w) / (mu + w);
}

// 1 - u = w (1 - mu) / (mu + w), without forming u: above mu ~ 1e-3 at low roughness u is within
// 1e-4 of 1, and the interpolation weight of the last node would come from 1 - u.
float energyUComplement(float NdotV, float alpha) {
  float mu = clamp(NdotV, 0.0, 1.0);
  float w = alpha * ENERGY_U_WARP;
  return w * (1.0 - mu) / (mu + w);
}

float energyMu(float u, float alpha) {
  float w = alpha * ENERGY_U_WARP;
  return w * u / (1.0 + w - u);
}

float energyY(float roughness) {
  return (clamp(roughness, MIN_ROUGHNESS, 1.0) - MIN_ROUGHNESS) / (1.0 - MIN_ROUGHNESS);
}

// Integer node and fraction of x in [0, 1] on an N-node axis, clamped to the edges.
void energyAxis(float x, out int i0, out int i1, out float t) {
  float p = clamp(x, 0.0, 1.0) * float(ENERGY_LUT_SIZE - 1);
  i0 = min(ENERGY_LUT_SIZE - 2, int(floor(p)));
  i1 = i0 + 1;
  t = p - float(i0);
}

// (E, 1 - E) at (n.v, roughness): bilinear in (u, y) between nodes. Along u the position is
// measured from the top node, q = (N - 1)(1 - u) (the same nodes and weights as energy.ts's
// nodeAxis(u), which measures from the bottom), so the weights keep their digits where u -> 1.
vec2 lookupEnergyAndLoss(highp sampler2D table, float NdotV, float roughness) {
  float q = clamp(energyUComplement(NdotV, energyAlpha(roughness)), 0.0, 1.0) * float(ENERGY_LUT_SIZE - 1);
  int k0 = min(ENERGY_LUT_SIZE - 2, int(floor(q)));
  int i1 = ENERGY_LUT_SIZE - 1 - k0;
  int i0 = i1 - 1;
  float tx = q - float(k0); // weight of node i0
  int j0, j1;
  float ty;
  energyAxis(energyY(roughness), j0, j1, ty);
  vec2 top = texelFetch(table, ivec2(i0, j0), 0).xy * tx + texelFetch(table, ivec2(i1, j0), 0).xy * (1.0 - tx);
  vec2 bottom = texelFetch(table, ivec2(i0, j1), 0).xy * tx + texelFetch(table, ivec2(i1, j1), 0).xy * (1.0 - tx);
  return top * (1.0 - ty) + bottom * ty;
}
// #endregion lookupEnergy

// #region lookupEnergyLost
// x - ln(1 + x), without the cancellation of the direct form for small x: below 0.1 its Taylor
// series (alternating, x^2/2 - x^3/3 + ...; the first omitted term, x^9/9, is below 2e-8 of the
// sum), above it the direct form loses at most 20x fp32's rounding.
float xMinusLog1p(float x) {
  if (x >= 0.1) return x - log(1.0 + x);
  float x2 = x * x;
  return x2 * (1.0 / 2.0 - x * (1.0 / 3.0 - x * (1.0 / 4.0 - x * (1.0 / 5.0 - x * (1.0 / 6.0 - x * (1.0 / 7.0 - x * (1.0 / 8.0)))))));
}

// 1 - E_avg at a roughness, E_avg = 2 integral_0^1 E_table(mu) mu dmu, the exact integral of the
// interpolated table (energy.ts lookupEnergyLost): on segment i, 1 - E = c + s u, and
// (1 - E) mu = P mu + Q mu / (mu + w), P = c + s (1 + w), Q = -s w (1 + w).
// Same values, written for fp32 (TS's float64 form would lose digits here at low roughness):
// - P = l0 (1 - k) + l1 k with k = (1 + w - u0) / du = (N - 1 - i) + w (N - 1): on the last
//   segment c and s (1 + w) are large and cancel to a small P, while both terms of this form are small;
// - integral mu / (mu + w) = (m1 - m0) - w ln((m1 + w) / (m0 + w)) written
//   (m1 - m0) m0 / (m0 + w) + w g(x), g = xMinusLog1p, x = (m1 - m0) / (m0 + w): two positive
//   terms, no cancellation on short segments; and m1^2 - m0^2 = (m1 - m0)(m1 + m0).
float lookupEnergyLost(highp sampler2D table, float roughness) {
  int j0, j1;
  float ty;
  energyAxis(energyY(roughness), j0, j1, ty);
  float alpha = energyAlpha(roughness);
  float w = alpha * ENERGY_U_WARP;
  float du = 1.0 / float(ENERGY_LUT_SIZE - 1);
  float l0 = texelFetch(table, ivec2(0, j0), 0).y * (1.0 - ty) + texelFetch(table, ivec2(0, j1), 0).y * ty;
  float m0 = 0.0;
  float sum = 0.0;
  for (int i = 0; i + 1 < ENERGY_LUT_SIZE; i++) {
    float u1 = float(i + 1) * du;
    float l1 = texelFetch(table, ivec2(i + 1, j0), 0).y * (1.0 - ty) + texelFetch(table, ivec2(i + 1, j1), 0).y * ty;
    float k = float(ENERGY_LUT_SIZE - 1 - i) + w * float(ENERGY_LUT_SIZE - 1);
    float P = l0 * (1.0 - k) + l1 * k;
    float Q = -(l1 - l0) / du * w * (1.0 + w);
    float m1 = energyMu(u1, alpha);
    float dm = m1 - m0;
    float x = dm / (m0 + w);
    sum += P * dm * (m1 + m0) * 0.5 + Q * (dm * m0 / (m0 + w) + w * xMinusLog1p(x));
    l0 = l1;
    m0 = m1;
  }
  return 2.0 * sum;
}
// #endregion lookupEnergyLost
