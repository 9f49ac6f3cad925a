// Schlick's approximation of Smith G1, fitted to GGX. Twin of src/brdf/G_SchlickGGX.ts.
// Karis 2013, "Real Shading in Unreal Engine 4", eq. 4: G1(mu) = mu / (mu (1 - k) + k),
// k = alpha / 2 (Karis' choice for IBL; with it Schlick-GGX equals separable Smith at alpha = 1).

// #region G_SchlickGGX
float G1_SchlickGGX(float NdotX, float k) {
  return NdotX / (NdotX * (1.0 - k) + k);
}

float k_SchlickGGX(float alpha) {
  return alpha * 0.5;
}

float G_SchlickGGX(float NdotV, float NdotL, float alpha) {
  float k = k_SchlickGGX(alpha);
  return G1_SchlickGGX(NdotV, k) * G1_SchlickGGX(NdotL, k);
}

// V = G / (4 n.v n.l) with the cosines cancelled: 1 / (4 (n.v (1 - k) + k) (n.l (1 - k) + k)).
float V_SchlickGGX(float NdotV, float NdotL, float alpha) {
  float k = k_SchlickGGX(alpha);
  float gv = NdotV * (1.0 - k) + k;
  float gl = NdotL * (1.0 - k) + k;
  return 1.0 / (4.0 * (gv * gl));
}
// #endregion G_SchlickGGX
