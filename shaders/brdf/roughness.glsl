// The GGX width alpha of a perceptual roughness, alpha = r^2. Twin of src/brdf/roughness.ts.
// Burley 2012, "Physically-Based Shading at Disney", sec. 5.4 (alpha = roughness^2, which makes
// the slider perceptually linear); Karis 2013, "Real Shading in Unreal Engine 4", "Specular D".
#include "brdf/precision.glsl"

// #region alphaFromRoughness
// alpha = max(roughness, MIN_ROUGHNESS)^2: the one place roughness becomes alpha
// (MIN_ROUGHNESS_MEDIUMP in mediump, see precision.glsl).
float alphaFromRoughness(float roughness) {
  float r = max(roughness, MIN_ROUGHNESS_FOR_PRECISION);
  return r * r;
}
// #endregion alphaFromRoughness

// The energy table's own alpha (TS alphaFromRoughness exactly, the MIN_ROUGHNESS floor in every
// precision): the table's nodes were laid out with it (brdf/integrate/energy.glsl).
float energyAlpha(float roughness) {
  float r = max(roughness, MIN_ROUGHNESS);
  return r * r;
}
