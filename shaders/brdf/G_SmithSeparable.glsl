// Separable Smith masking-shadowing G = G1(v) G1(l). Twin of src/brdf/G_SmithSeparable.ts.
// Heitz 2014, "Understanding the Masking-Shadowing Function in Microfacet-Based BRDFs", eq. 98.
#include "brdf/G1_Smith.glsl"

// #region G_SmithSeparable
float G_SmithSeparable(float NdotV, float NdotL, float alpha) {
  return G1_Smith(NdotV, alpha) * G1_Smith(NdotL, alpha);
}

// V = G / (4 n.v n.l), cosines cancelled: G1(mu) / (2 mu) = 1 / (mu + sqrt(a^2 + (1 - a^2) mu^2)).
float V_SmithSeparable(float NdotV, float NdotL, float alpha) {
  float a2 = alpha * alpha;
  float gv = NdotV + sqrt(a2 + (1.0 - a2) * NdotV * NdotV);
  float gl = NdotL + sqrt(a2 + (1.0 - a2) * NdotL * NdotL);
  return 1.0 / (gv * gl);
}
// #endregion G_SmithSeparable
