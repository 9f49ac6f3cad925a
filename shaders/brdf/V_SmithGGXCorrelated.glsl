// Height-correlated Smith masking-shadowing and its visibility. Twin of src/brdf/V_SmithGGXCorrelated.ts.
// G = 1 / (1 + Lambda(v) + Lambda(l)): Heitz 2014, "Understanding the Masking-Shadowing Function
// in Microfacet-Based BRDFs", eq. 99. Stable visibility (Lagarde and de Rousiers 2014, "Moving
// Frostbite to PBR", eq. 3; Filament V_SmithGGXCorrelated):
// V = 0.5 / (n.l sqrt(n.v^2 (1 - a^2) + a^2) + n.v sqrt(n.l^2 (1 - a^2) + a^2)).
#include "brdf/Lambda_GGX.glsl"

// #region V_SmithGGXCorrelated
float G_SmithHeightCorrelated(float NdotV, float NdotL, float alpha) {
  return 1.0 / (1.0 + Lambda_GGX(NdotV, alpha) + Lambda_GGX(NdotL, alpha));
}

float V_SmithGGXCorrelated(float NdotV, float NdotL, float alpha) {
  float a2 = alpha * alpha;
  float lambdaV = NdotL * sqrt(NdotV * NdotV * (1.0 - a2) + a2);
  float lambdaL = NdotV * sqrt(NdotL * NdotL * (1.0 - a2) + a2);
  return 0.5 / (lambdaV + lambdaL);
}
// #endregion V_SmithGGXCorrelated
