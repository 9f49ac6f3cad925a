/**
 * Material programs for three.js: the API <pbr-material> (src/gl/material/view.ts) and the GPU
 * goldens (tests/gpu/material.ts) use.
 *
 *   installShaderErrorReporting(renderer);          // once per THREE.WebGLRenderer (src/gl/core/programs.ts)
 *   const material = getMaterialProgram(variant);    // THREE.ShaderMaterial (a RawShaderMaterial)
 *   mesh.material = material;                        // THREE.SphereGeometry or PlaneGeometry (needs normal, uv)
 *   setMaterialUniforms(material, { albedo, metallic, roughness, lights, exposure, toneMapping });
 *   renderer.render(scene, camera);                  // the shader writes sRGB display values
 *
 * - getMaterialProgram(variant) is cached by variantKey(variant) in the page's program cache:
 *   widgets with equal variants share one material object (one compiled program). Call
 *   setMaterialUniforms right before each widget's draw; it only writes uniform values and never
 *   causes a compile.
 * - Every continuous value is a uniform (albedo, metallic, roughness, lights, exposure and also
 *   the tone-mapping curve); only the discrete choices of MaterialVariant select a program.
 * - The energy texture of multi-scatter variants is set here (src/gl/material/energyTexture.ts).
 * - Lights are directional: `direction` points towards the light (world space, any length),
 *   irradiance at normal incidence = color x intensity, so L_out = sum f_r E (n.l).
 *   Exposure is in EV: the image is scaled by 2^exposure before tone mapping.
 * - Geometry: world-space shading with cameraPosition; the model matrix must scale uniformly.
 */
import type * as THREE from 'three';
import type { GeometryModel, Vec3 } from '../../brdf/index';
import { energyTable, lookupEnergyLost } from '../../brdf/index';
import { createProgram, programCache, type Program } from '../core/programs';
import type { BuiltShader } from '../core/shaderLoader';
import { buildShader } from '../core/shaderLoader';
import { toneMappingId, type ToneMapping } from '../core/toneMapping';
import { defineUniforms, float, int, texture, vec3, vec3Array } from '../core/uniforms';
import { MAX_LIGHTS } from './constants';
import { getEnergyTexture } from './energyTexture';
import type { MaterialVariant } from './variants';
import { variantBuildOptions, variantKey, validateVariant } from './variants';

export interface DirectionalLight {
  /** towards the light, world space (normalised by the shader; must not be zero) */
  direction: Vec3;
  /** linear RGB */
  color: Vec3;
  /** scales color: irradiance at normal incidence = color x intensity */
  intensity: number;
}

export interface MaterialUniforms {
  /** linear RGB, [0, 1] */
  albedo: Vec3;
  metallic: number;
  /** perceptual roughness, [0, 1] (the shader clamps alpha at MIN_ROUGHNESS^2) */
  roughness: number;
  /** up to MAX_LIGHTS */
  lights: readonly DirectionalLight[];
  /** EV: the image is multiplied by 2^exposure */
  exposure: number;
  toneMapping: ToneMapping;
}

/** A neutral starting point: grey dielectric, one white light from the upper left front. */
export const DEFAULT_MATERIAL_UNIFORMS: MaterialUniforms = Object.freeze({
  albedo: [0.8, 0.8, 0.8] as Vec3,
  metallic: 0,
  roughness: 0.5,
  lights: [{ direction: [-1, 1, 1] as Vec3, color: [1, 1, 1] as Vec3, intensity: Math.PI }],
  exposure: 0,
  toneMapping: 'aces' as ToneMapping,
});

/** The uniforms of shaders/material.frag. */
const MATERIAL_UNIFORMS = defineUniforms({
  uAlbedo: vec3(),
  uMetallic: float(),
  uRoughness: float(),
  uLightCount: int(),
  uLightDirection: vec3Array(MAX_LIGHTS, () => [0, 0, 1]),
  uLightIrradiance: vec3Array(MAX_LIGHTS),
  uExposure: float(),
  uToneMapping: int(),
});
/** ... and those of the multi-scatter lobe (shaders/brdf/evaluateBrdf.glsl, BRDF_MULTI_SCATTER). */
const MULTI_SCATTER_UNIFORMS = MATERIAL_UNIFORMS.extend({
  uEnergyTable: texture(),
  uEnergyLossAvg: float(),
});

/**
 * Both stages of a variant's material program, as the loader builds them (also used by
 * tests/glsl). `overrides` replaces defines, the generated constants included (tests inject
 * deliberate errors with it).
 */
export function buildMaterialShaders(
  variant: MaterialVariant,
  overrides: Readonly<Record<string, string>> = {},
): { vertex: BuiltShader; fragment: BuiltShader } {
  const { defines, precision } = variantBuildOptions(validateVariant(variant));
  return {
    vertex: buildShader('material.vert', { stage: 'vertex' }),
    fragment: buildShader('material.frag', { stage: 'fragment', precision, defines, overrides }),
  };
}

const KEY_PREFIX = 'pbr-material ';

/** The shared material of a variant (built on first use, then cached by variantKey). */
export function getMaterialProgram(variant: MaterialVariant): THREE.ShaderMaterial {
  const key = `${KEY_PREFIX}${variantKey(variant)}`;
  return programCache.get(key, (name) => {
    const { vertex, fragment } = buildMaterialShaders(variant);
    let program: Program<(typeof MATERIAL_UNIFORMS)['specs']>;
    if (variant.multiScatter) {
      const ms = createProgram(name, { vertex, fragment, uniforms: MULTI_SCATTER_UNIFORMS });
      ms.uniforms.uEnergyTable.value = getEnergyTexture(variant.geometry);
      program = ms;
    } else {
      program = createProgram(name, { vertex, fragment, uniforms: MATERIAL_UNIFORMS });
    }
    program.material.userData.geometry = variant.geometry;
    setMaterialUniforms(program.material, DEFAULT_MATERIAL_UNIFORMS);
    return program;
  }).material;
}

/** Material programs built so far (for tests and diagnostics). */
export function cachedMaterialCount(): number {
  return programCache.count(KEY_PREFIX);
}

function finite(name: string, x: number): number {
  if (typeof x !== 'number' || !Number.isFinite(x)) throw new RangeError(`${name}: expected a finite number, got ${String(x)}`);
  return x;
}
function finite3(name: string, v: Vec3): Vec3 {
  if (!Array.isArray(v) || v.length !== 3) throw new RangeError(`${name}: expected [x, y, z]`);
  v.forEach((x, i) => {
    finite(`${name}[${i}]`, x);
  });
  return v;
}

/**
 * Write a widget's values into a material's uniforms. Throws a RangeError (naming the field) on
 * a non-finite number, more than MAX_LIGHTS lights, a zero light direction or an unknown curve,
 * and a TypeError for a material getMaterialProgram did not make; the caller's schema clamps
 * and validates first, this is the last guard before the GPU.
 */
export function setMaterialUniforms(material: THREE.ShaderMaterial, values: MaterialUniforms): void {
  const u = MATERIAL_UNIFORMS.of(material);
  if (values.lights.length > MAX_LIGHTS) throw new RangeError(`lights: at most ${MAX_LIGHTS}, got ${values.lights.length}`);
  const lights = values.lights.map((light, i) => {
    const d = finite3(`lights[${i}].direction`, light.direction);
    if (d[0] === 0 && d[1] === 0 && d[2] === 0) throw new RangeError(`lights[${i}].direction: zero vector`);
    const c = finite3(`lights[${i}].color`, light.color);
    const k = finite(`lights[${i}].intensity`, light.intensity);
    return { direction: d, irradiance: [c[0] * k, c[1] * k, c[2] * k] as const };
  });
  MATERIAL_UNIFORMS.set(u, {
    uAlbedo: finite3('albedo', values.albedo),
    uMetallic: finite('metallic', values.metallic),
    uRoughness: finite('roughness', values.roughness),
    uExposure: finite('exposure', values.exposure),
    uToneMapping: toneMappingId(values.toneMapping),
    uLightCount: lights.length,
    uLightIrradiance: lights.map((l) => l.irradiance),
  });
  // Directions past the count keep their last value (the shader reads only uLightCount of them).
  lights.forEach((l, i) => {
    u.uLightDirection.value[i]!.set(l.direction[0], l.direction[1], l.direction[2]);
  });
  if (MULTI_SCATTER_UNIFORMS.declares(material.uniforms)) {
    // 1 - E_avg, once per draw (the shader's BRDF_ENERGY_LOSS_UNIFORM), from the same table it reads.
    const roughness = Math.min(1, Math.max(0, values.roughness));
    MULTI_SCATTER_UNIFORMS.of(material).uEnergyLossAvg.value = lookupEnergyLost(energyTable(material.userData.geometry as GeometryModel), roughness);
  }
}
