/**
 * From a <pbr-material>'s parameters to what the GPU needs: the define set (variant: which
 * program) and the uniforms (continuous values). A slider that only changes uniforms never
 * changes the variant, so it never compiles anything.
 */
import type { Material, ResolvedModel } from '../../brdf/index';
import { hexToLinear } from '../../color/srgb';
import type { MaterialParams } from '../../state/material';
import type { MaterialUniformValues } from './programs';
import type { MaterialVariant } from './variants';
import { sceneLights } from './view';

export type DebugView = MaterialVariant['debugView'];

/** The define set of a widget; `override` is a transient debug view (equation hover). */
export function variantFromParams(p: MaterialParams, override: DebugView | null = null): MaterialVariant {
  return {
    geometry: p.geometry,
    fresnel: p.fresnel,
    diffuse: p.diffuse,
    multiScatter: p.multiScatter,
    terms: { D: p.termD, G: p.termG, F: p.termF, diffuse: p.termDiffuse, specular: p.termSpecular },
    debugView: override ?? p.view,
    shading: p.shading,
    precision: p.precision,
    mistakes: {
      linearRoughness: p.mistakeLinearRoughness,
      noFresnel: p.mistakeNoFresnel,
      zeroF0: p.mistakeZeroF0,
      bakedLighting: p.mistakeBakedLighting,
      normalMap: p.normalMap,
    },
    surface: p.surface,
  };
}

export function uniformsFromParams(p: MaterialParams): MaterialUniformValues {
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
