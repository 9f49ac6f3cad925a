// Lambertian diffuse lobe, 1 / pi. Twin of src/brdf/Fd_Lambert.ts.
// Lambert 1760, "Photometria"; normalised so that albedo 1 reflects all the light.

// #region Fd_Lambert
float Fd_Lambert() {
  return INV_PI;
}
// #endregion Fd_Lambert
