// Smith masking function for GGX, G1 = 1 / (1 + Lambda). Twin of src/brdf/G1_Smith.ts.
// Heitz 2014, "Understanding the Masking-Shadowing Function in Microfacet-Based BRDFs", eq. 43
// with Lambda from eq. 72, closed form 2 mu / (mu + sqrt(a^2 + (1 - a^2) mu^2)).

// #region G1_Smith
float G1_Smith(float NdotX, float alpha) {
  float a2 = alpha * alpha;
  return 2.0 * NdotX / (NdotX + sqrt(a2 + (1.0 - a2) * NdotX * NdotX));
}
// #endregion G1_Smith
