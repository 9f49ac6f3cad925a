// Smith's auxiliary function for GGX. Twin of src/brdf/Lambda_GGX.ts.
// Heitz 2014, "Understanding the Masking-Shadowing Function in Microfacet-Based BRDFs", eq. 72:
// Lambda = (-1 + sqrt(1 + a^2 tan^2 theta)) / 2 = (sqrt(a^2 + (1 - a^2) mu^2) / mu - 1) / 2.

// #region Lambda_GGX
float Lambda_GGX(float NdotX, float alpha) {
  float a2 = alpha * alpha;
  return (sqrt(a2 + (1.0 - a2) * NdotX * NdotX) / NdotX - 1.0) * 0.5;
}
// #endregion Lambda_GGX
