import { MIN_ROUGHNESS } from './constants';

/**
 * The GGX width alpha of a perceptual roughness: alpha = r^2, with r floored at MIN_ROUGHNESS
 * (at r = 0 the GGX NDF is a delta, 0/0 at its peak; constants.ts says why 0.01). The one place
 * roughness becomes alpha; twin of alphaFromRoughness in shaders/brdf/roughness.glsl. `floor`
 * is the option the GPU's precision sets (MIN_ROUGHNESS_MEDIUMP under mediump, precision.glsl):
 * a read-out of a mediump picture evaluates the reference with that floor.
 * Burley 2012, "Physically-Based Shading at Disney", sec. 5.4 (alpha = roughness^2, which makes
 * the slider perceptually linear); Karis 2013, "Real Shading in Unreal Engine 4", "Specular D".
 */
export function alphaFromRoughness(roughness: number, floor = MIN_ROUGHNESS): number {
  const r = Math.max(roughness, floor);
  return r * r;
}
