/**
 * From a <pbr-material>'s parameters to what the GPU needs: the define set (variant: which
 * program) and the uniforms (continuous values). A slider that only changes uniforms never
 * changes the variant, so it never compiles anything.
 */
import type { Material, ResolvedModel } from '../../brdf/index';
import { hexToLinear } from '../../color/srgb';
import type { MaterialParams } from '../../state/material';
import type { MaterialUniforms } from './programs';
import { pickVariant, type DebugView, type MaterialVariant } from './variants';
import { sceneLights } from './view';

export type { DebugView };

/** The define set of a widget (the variant table's parameters); `override` is a transient debug view (equation hover). */
export function variantFromParams(p: MaterialParams, override: DebugView | null = null): MaterialVariant {
  const variant = pickVariant(p);
  if (override) variant.view = override;
  return variant;
}

export function uniformsFromParams(p: MaterialParams): MaterialUniforms {
  return {
    albedo: hexToLinear(p.albedo),
    metallic: p.metallic,
    roughness: p.roughness,
    lights: sceneLights({ azimuth: p.lightAzimuth, elevation: p.lightElevation, intensity: p.lightIntensity, count: p.lights }),
    exposure: p.exposure,
    toneMapping: p.toneMapping,
  };
}

/** The reference material (linear albedo), as src/brdf takes it. */
export function materialFromParams(p: MaterialParams): Material {
  return { albedo: hexToLinear(p.albedo), metallic: p.metallic, roughness: p.roughness };
}

/** The reference model of the widget's pickers. */
export function modelFromParams(p: MaterialParams): ResolvedModel {
  return { geometry: p.geometry, fresnel: p.fresnel, diffuse: p.diffuse, multiScatter: p.multiScatter };
}
