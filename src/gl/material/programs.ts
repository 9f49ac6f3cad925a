/**
 * Material programs for three.js: the API the site renderer and <pbr-material> use. Stable:
 *
 *   import { getMaterialProgram, setMaterialUniforms, installShaderErrorReporting } from './programs';
 *   installShaderErrorReporting(renderer);          // once per THREE.WebGLRenderer
 *   const material = getMaterialProgram(variant);    // THREE.ShaderMaterial (a RawShaderMaterial)
 *   mesh.material = material;                        // THREE.SphereGeometry or PlaneGeometry (needs normal, uv)
 *   setMaterialUniforms(material, { albedo, metallic, roughness, lights, exposure, toneMapping });
 *   renderer.render(scene, camera);                  // the shader writes sRGB display values
 *
 * - getMaterialProgram(variant) is cached by variantKey(variant): widgets with equal variants share
 *   one material object (one compiled program). Call setMaterialUniforms right before each
 *   widget's draw; it only writes uniform values and never causes a compile.
 * - Every continuous value is a uniform (albedo, metallic, roughness, lights, exposure and also
 *   the tone-mapping curve); only the discrete choices of MaterialVariant select a program.
 * - The energy texture of multi-scatter variants is set here (src/gl/material/energyTexture.ts).
 * - Lights are directional: `direction` points towards the light (world space, any length),
 *   irradiance at normal incidence = color x intensity, so L_out = sum f_r E (n.l).
 *   Exposure is in EV: the image is scaled by 2^exposure before tone mapping.
 * - Geometry: world-space shading with cameraPosition; the model matrix must scale uniformly.
 *
 * Why RawShaderMaterial: ShaderMaterial makes three.js prepend its own prelude (precision
 * statements from the renderer, ~40 lines of defines and colour-space helpers, a line count that
 * depends on renderer state) and would fight our `precision mediump float` variant. With
 * RawShaderMaterial + glslVersion GLSL3, three.js prepends exactly `#version 300 es` and two
 * `#define SHADER_*` lines, so we hand it the loader's `body` (the source without #version).
 * Error lines do not depend on that prelude: the loader emits `#line N <file id>` directives,
 * and installShaderErrorReporting rewrites three.js's error log to shaders/<file>:<line>.
 */
import * as THREE from 'three';
import type { GeometryModel, Vec3 } from '../../brdf/index';
import { energyTable, lookupEnergyLost } from '../../brdf/index';
import type { BuiltShader } from '../core/shaderLoader';
import { buildShader, shaderCompileError, translateShaderLog, SHADER_HEADER_MARKER } from '../core/shaderLoader';
import type { MaterialVariant } from './variants';
import { variantBuildOptions, variantKey, validateVariant } from './variants';
import { getEnergyTexture } from './energyTexture';

/** Most directional lights one material draw takes. */
export const MAX_LIGHTS = 4;

export type ToneMapping = 'none' | 'reinhard' | 'aces';
/** Tone-mapping curves in id order (uToneMapping holds the index). */
export const TONE_MAPPINGS: readonly ToneMapping[] = ['none', 'reinhard', 'aces'];
/**
 * TONE_MAPPING_<NAME> = id of each curve: the names shaders/color/toneMapping.glsl compares
 * uToneMapping with, in the defines of every program that includes it (material, furnace, IBL).
 */
export const TONE_MAPPING_DEFINES: Readonly<Record<string, string>> = Object.freeze(
  Object.fromEntries(TONE_MAPPINGS.map((name, id) => [`TONE_MAPPING_${name.toUpperCase()}`, String(id)])),
);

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

/** Names the site's src/gl/materialApi.ts uses for the same types. */
export type MaterialUniformValues = MaterialUniforms;
export type LightUniform = DirectionalLight;

/** A neutral starting point: grey dielectric, one white light from the upper left front. */
export const DEFAULT_MATERIAL_UNIFORMS: MaterialUniforms = Object.freeze({
  albedo: [0.8, 0.8, 0.8] as Vec3,
  metallic: 0,
  roughness: 0.5,
  lights: [{ direction: [-1, 1, 1] as Vec3, color: [1, 1, 1] as Vec3, intensity: Math.PI }],
  exposure: 0,
  toneMapping: 'aces' as ToneMapping,
});

/** Defines every material shader gets besides the variant's. */
function materialDefines(): Record<string, string> {
  return { MATERIAL_MAX_LIGHTS: String(MAX_LIGHTS), ...TONE_MAPPING_DEFINES };
}

/**
 * Both stages of a variant's material program, as the loader builds them (also used by
 * tests/glsl). `overrides` replaces defines (tests inject deliberate errors with it).
 */
export function buildMaterialShaders(variant: MaterialVariant, overrides: Readonly<Record<string, string>> = {}): { vertex: BuiltShader; fragment: BuiltShader } {
  const { defines, precision } = variantBuildOptions(validateVariant(variant));
  return {
    vertex: buildShader('material.vert', { stage: 'vertex' }),
    fragment: buildShader('material.frag', { stage: 'fragment', precision, defines: { ...defines, ...materialDefines(), ...overrides } }),
  };
}

const cache = new Map<string, THREE.RawShaderMaterial>();

/** The shared material of a variant (built on first use, then cached by variantKey). */
export function getMaterialProgram(variant: MaterialVariant): THREE.ShaderMaterial {
  const key = variantKey(variant);
  const hit = cache.get(key);
  if (hit) return hit;
  const { vertex, fragment } = buildMaterialShaders(variant);
  const uniforms: Record<string, THREE.IUniform> = {
    uAlbedo: { value: new THREE.Vector3() },
    uMetallic: { value: 0 },
    uRoughness: { value: 0 },
    uLightCount: { value: 0 },
    uLightDirection: { value: Array.from({ length: MAX_LIGHTS }, () => new THREE.Vector3(0, 0, 1)) },
    uLightIrradiance: { value: Array.from({ length: MAX_LIGHTS }, () => new THREE.Vector3()) },
    uExposure: { value: 0 },
    uToneMapping: { value: 0 },
  };
  if (variant.multiScatter) {
    uniforms.uEnergyTable = { value: getEnergyTexture(variant.geometry) };
    uniforms.uEnergyLossAvg = { value: 0 };
  }
  const material = new THREE.RawShaderMaterial({
    name: `pbr-material ${key}`,
    glslVersion: THREE.GLSL3,
    vertexShader: vertex.body,
    fragmentShader: fragment.body,
    uniforms,
  });
  material.userData.geometry = variant.geometry;
  cache.set(key, material);
  setMaterialUniforms(material, DEFAULT_MATERIAL_UNIFORMS);
  return material;
}

/** Programs built so far (for tests and diagnostics). */
export function cachedMaterialCount(): number {
  return cache.size;
}

function finite(name: string, x: number): number {
  if (typeof x !== 'number' || !Number.isFinite(x)) throw new RangeError(`${name}: expected a finite number, got ${String(x)}`);
  return x;
}
function vec3(name: string, v: Vec3): Vec3 {
  if (!Array.isArray(v) || v.length !== 3) throw new RangeError(`${name}: expected [x, y, z]`);
  v.forEach((x, i) => finite(`${name}[${i}]`, x));
  return v;
}

/**
 * Write a widget's values into a material's uniforms. Throws a RangeError (naming the field) on
 * a non-finite number, more than MAX_LIGHTS lights, a zero light direction or an unknown curve;
 * the caller's schema clamps and validates first, this is the last guard before the GPU.
 */
export function setMaterialUniforms(material: THREE.ShaderMaterial, values: MaterialUniforms): void {
  const u = material.uniforms;
  if (!u.uAlbedo || !u.uLightDirection) throw new TypeError('setMaterialUniforms: not a material from getMaterialProgram');
  const albedo = vec3('albedo', values.albedo);
  if (values.lights.length > MAX_LIGHTS) throw new RangeError(`lights: at most ${MAX_LIGHTS}, got ${values.lights.length}`);
  const curve = TONE_MAPPINGS.indexOf(values.toneMapping);
  if (curve < 0) throw new RangeError(`toneMapping: "${String(values.toneMapping)}" is not one of ${TONE_MAPPINGS.join(', ')}`);
  (u.uAlbedo.value as THREE.Vector3).set(albedo[0], albedo[1], albedo[2]);
  u.uMetallic!.value = finite('metallic', values.metallic);
  u.uRoughness!.value = finite('roughness', values.roughness);
  // 1 - E_avg, once per draw (the shader's BRDF_ENERGY_LOSS_UNIFORM), from the same table it reads.
  if (u.uEnergyLossAvg) u.uEnergyLossAvg.value = lookupEnergyLost(energyTable(material.userData.geometry as GeometryModel), Math.min(1, Math.max(0, values.roughness)));
  u.uExposure!.value = finite('exposure', values.exposure);
  u.uToneMapping!.value = curve;
  u.uLightCount!.value = values.lights.length;
  const directions = u.uLightDirection.value as THREE.Vector3[];
  const irradiance = u.uLightIrradiance!.value as THREE.Vector3[];
  values.lights.forEach((light, i) => {
    const d = vec3(`lights[${i}].direction`, light.direction);
    if (d[0] === 0 && d[1] === 0 && d[2] === 0) throw new RangeError(`lights[${i}].direction: zero vector`);
    const c = vec3(`lights[${i}].color`, light.color);
    const k = finite(`lights[${i}].intensity`, light.intensity);
    directions[i]!.set(d[0], d[1], d[2]);
    irradiance[i]!.set(c[0] * k, c[1] * k, c[2] * k);
  });
  for (let i = values.lights.length; i < MAX_LIGHTS; i++) irradiance[i]!.set(0, 0, 0);
}

/**
 * Make a renderer report GLSL compile errors of loader-built shaders as shaders/<file>:<line>
 * (three.js would print lines of the concatenated source). Shaders not built by the loader are
 * reported with their raw log. `report` defaults to console.error.
 */
export function installShaderErrorReporting(renderer: THREE.WebGLRenderer, report: (message: string, error?: Error) => void = (m) => console.error(m)): void {
  renderer.debug.checkShaderErrors = true;
  renderer.debug.onShaderError = (gl, program, vertexShader, fragmentShader) => {
    for (const shader of [vertexShader, fragmentShader]) {
      if (gl.getShaderParameter(shader, gl.COMPILE_STATUS)) continue;
      const log = gl.getShaderInfoLog(shader) ?? '';
      const source = gl.getShaderSource(shader) ?? '';
      const marker = source.split('\n').find((line) => line.startsWith(SHADER_HEADER_MARKER));
      if (marker === undefined) {
        report(`three.js shader failed to compile:\n${log}`);
        continue;
      }
      const error = shaderCompileError(marker.slice(SHADER_HEADER_MARKER.length).trim(), log);
      report(error.message, error);
    }
    if (!gl.getProgramParameter(program, gl.LINK_STATUS)) {
      const log = gl.getProgramInfoLog(program) ?? '';
      if (log.trim()) report(`program failed to link:\n${translateShaderLog(log)}`);
    }
  };
}
