/**
 * The IBL programs (shaders/ibl/*.frag on shaders/fullscreen.vert) as three.js RawShaderMaterials,
 * built on first use and cached per page, keyed by entry and geometry model (the only discrete
 * choice: the shaders include the BRDF library, whose G must match the LUT's). Everything else
 * (sample counts, strategy, FIS, modes) is a uniform, so a slider never compiles a program; and
 * nothing here is compiled until a <pbr-ibl> has an environment to draw.
 *
 * `drawPass` renders one program over a whole target (or a cube face at a mip level) with a
 * single triangle: the one three.js scene and camera every pass shares.
 */
import * as THREE from 'three';
import type { GeometryModel } from '../../brdf/index';
import { buildShader, type BuiltShader } from '../core/shaderLoader';
import { makeVariant, variantDefines } from '../material/variants';
import { glslFloat, glslInt } from '../core/glslConstants';
import { TONE_MAPPING_DEFINES } from '../material/programs';
import { PCG_DEFINES } from '../furnace/estimator';
import { hexToSrgb } from '../../color/srgb';
import {
  CUBE_SUPERSAMPLE, DIFFUSE_FRESNEL_TABLE_SIZE, ENV_CUBE_SIZE, FIS_LOD_BIAS, HEAT_RAMP_HEX, LUMA_B, LUMA_G, LUMA_R,
  PREFILTER_MAX_LOD, SH_K00, SH_K1, SH_K2, SH_K20, SH_K22,
} from './constants';

export const IBL_ENTRIES = {
  equirectToCube: 'ibl/equirectToCube.frag',
  downsample: 'ibl/downsample.frag',
  prefilter: 'ibl/prefilter.frag',
  irradiance: 'ibl/irradiance.frag',
  iblShade: 'ibl/iblShade.frag',
  groundTruth: 'ibl/groundTruth.frag',
  display: 'ibl/display.frag',
  prefilterReference: 'ibl/prefilterReference.frag',
  cubeProbe: 'ibl/cubeProbe.frag',
} as const;
export type IblProgram = keyof typeof IBL_ENTRIES;

/** What display.frag draws (uMode); the ids are generated defines, DISPLAY_<NAME>. */
export const DISPLAY_MODES = [
  'compare', 'heat', 'cube', 'cube-irradiance', 'sh', 'irradiance-difference', 'equirect', 'lut',
] as const;
export type DisplayMode = (typeof DISPLAY_MODES)[number];

export function displayModeId(mode: DisplayMode): number {
  return DISPLAY_MODES.indexOf(mode);
}

export function rampColours(): THREE.Vector3[] {
  return HEAT_RAMP_HEX.map((hex) => new THREE.Vector3(...hexToSrgb(hex)));
}

/**
 * The constants every IBL shader gets (src/gl/ibl/constants.ts), the tone-mapping ids and the
 * PCG hash's constants (src/gl/furnace/estimator.ts, for shaders/brdf/integrate/random.glsl).
 */
export function iblDefines(): Record<string, string> {
  return {
    IBL_ENV_CUBE_SIZE: glslFloat(ENV_CUBE_SIZE),
    IBL_PREFILTER_MAX_LOD: glslFloat(PREFILTER_MAX_LOD),
    IBL_FIS_LOD_BIAS: glslFloat(FIS_LOD_BIAS),
    IBL_CUBE_SUPERSAMPLE: glslInt(CUBE_SUPERSAMPLE),
    IBL_DIFFUSE_FRESNEL_SIZE: glslInt(DIFFUSE_FRESNEL_TABLE_SIZE),
    IBL_LUMA_R: glslFloat(LUMA_R),
    IBL_LUMA_G: glslFloat(LUMA_G),
    IBL_LUMA_B: glslFloat(LUMA_B),
    SH_K00: glslFloat(SH_K00),
    SH_K1: glslFloat(SH_K1),
    SH_K2: glslFloat(SH_K2),
    SH_K20: glslFloat(SH_K20),
    SH_K22: glslFloat(SH_K22),
    ...TONE_MAPPING_DEFINES,
    ...PCG_DEFINES,
  };
}

function displayDefines(): Record<string, string> {
  const out: Record<string, string> = { DISPLAY_RAMP_STOPS: String(HEAT_RAMP_HEX.length) };
  DISPLAY_MODES.forEach((m, id) => (out[`DISPLAY_${m.toUpperCase().replace(/-/g, '_')}`] = String(id)));
  return out;
}

/** Defines of every IBL program: the BRDF variant (Schlick F, Lambert, no MS lobe), IBL constants, display ids. */
export function iblProgramDefines(geometry: GeometryModel): Record<string, string> {
  const variant = makeVariant({ geometry, fresnel: 'schlick', diffuse: 'lambert', multiScatter: false });
  return { ...variantDefines(variant), ...iblDefines(), ...displayDefines() };
}

/** Both stages, as the loader builds them (also compiled by glslangValidator in tests/unit). */
export function buildIblShaders(program: IblProgram, geometry: GeometryModel): { vertex: BuiltShader; fragment: BuiltShader } {
  return {
    vertex: buildShader('fullscreen.vert', { stage: 'vertex' }),
    fragment: buildShader(IBL_ENTRIES[program], { stage: 'fragment', defines: iblProgramDefines(geometry) }),
  };
}

const v3 = () => ({ value: new THREE.Vector3() });
const tex = () => ({ value: null as THREE.Texture | null });
const num = (x = 0) => ({ value: x });

const SCENE_UNIFORMS = () => ({
  uCameraPosition: v3(), uCameraRight: v3(), uCameraUp: v3(), uCameraForward: v3(),
  uTanHalfFov: num(), uViewSize: { value: new THREE.Vector2(1, 1) }, uScene: num(), uFloorHalfSize: num(),
});
const MATERIAL_UNIFORMS = () => ({
  uAlbedo: v3(), uMetallic: num(), uRoughness: num(), uMultiScatter: { value: false },
  uIblEnergyTable: tex(), uEnergyLossAvg: num(),
});

function uniformsFor(program: IblProgram): Record<string, THREE.IUniform> {
  switch (program) {
    case 'equirectToCube':
      return { uEquirect: tex(), uFace: num(), uSize: num() };
    case 'downsample':
      return { uSource: tex(), uFace: num(), uSourceSize: num(), uFactor: num(1) };
    case 'prefilter':
      return { uEnvironment: tex(), uFace: num(), uSize: num(), uRoughness: num(), uSamples: num(1), uVndf: { value: false }, uFis: { value: true } };
    case 'irradiance':
      return { uEnvironment: tex(), uFace: num(), uSize: num(), uSamples: num(1), uFis: { value: true } };
    case 'iblShade':
      return {
        ...SCENE_UNIFORMS(), ...MATERIAL_UNIFORMS(),
        uPrefiltered: tex(), uIrradianceCube: tex(), uIrradianceFromSH: { value: true }, uDominantDirection: { value: true },
        uSH: { value: Array.from({ length: 9 }, () => new THREE.Vector3()) },
        uDfgLut: tex(), uDfgLutSize: num(1), uDiffuseFresnel: tex(),
      };
    case 'groundTruth':
      return {
        ...SCENE_UNIFORMS(), ...MATERIAL_UNIFORMS(),
        uPrevious: tex(), uSampleStart: num(), uSampleCount: num(), uSeed: num(),
        uEquirect: tex(), uMarginalCdf: tex(), uConditionalCdf: tex(), uEnvNorm: num(1),
      };
    case 'prefilterReference':
      return { uDirections: tex(), uSamples: num(1), uEquirect: tex(), uMarginalCdf: tex(), uConditionalCdf: tex(), uEnvNorm: num(1) };
    case 'cubeProbe':
      return { uCube: tex(), uDirections: tex(), uLodScale: num(1) };
    case 'display':
      return {
        ...SCENE_UNIFORMS(),
        uMode: num(), uBackground: v3(), uExposure: num(), uToneMapping: num(),
        uImageA: tex(), uScaleA: num(1), uImageB: tex(), uScaleB: num(1), uMask: tex(), uSplit: num(0.5), uHeatMax: num(1),
        uRamp: { value: rampColours() }, uCube: tex(), uLod: num(), uSH: { value: Array.from({ length: 9 }, () => new THREE.Vector3()) },
        uEquirect: tex(), uLut: tex(), uLutSize: num(1),
      };
  }
}

const cache = new Map<string, THREE.RawShaderMaterial>();

/** The shared material of a program (its uniforms are set right before each pass). */
export function iblMaterial(program: IblProgram, geometry: GeometryModel): THREE.RawShaderMaterial {
  const key = `${program}/${geometry}`;
  let material = cache.get(key);
  if (!material) {
    const { vertex, fragment } = buildIblShaders(program, geometry);
    material = new THREE.RawShaderMaterial({
      name: `pbr-ibl ${key}`,
      glslVersion: THREE.GLSL3,
      vertexShader: vertex.body,
      fragmentShader: fragment.body,
      uniforms: uniformsFor(program),
      depthTest: false,
      depthWrite: false,
    });
    cache.set(key, material);
  }
  return material;
}

// ---- the fullscreen pass -------------------------------------------------------------------

let passScene: THREE.Scene | null = null;
let passMesh: THREE.Mesh | null = null;
const passCamera = new THREE.OrthographicCamera(-1, 1, 1, -1, 0, 1);

function pass(): { scene: THREE.Scene; mesh: THREE.Mesh } {
  if (!passScene || !passMesh) {
    // shaders/fullscreen.vert places the vertices from gl_VertexID; the attribute only tells
    // three.js how many there are.
    const geometry = new THREE.BufferGeometry();
    geometry.setAttribute('position', new THREE.BufferAttribute(new Float32Array(9), 3));
    passMesh = new THREE.Mesh(geometry);
    passMesh.frustumCulled = false;
    passScene = new THREE.Scene();
    passScene.add(passMesh);
  }
  return { scene: passScene, mesh: passMesh };
}

export interface PassTarget {
  target: THREE.WebGLRenderTarget | null;
  face?: number;
  level?: number;
  /** Viewport size in pixels of the level written (default: the target's size >> level). */
  size?: [number, number];
}

/**
 * Draw `material` over the whole of a target (null: the current viewport of the canvas). The
 * previous render target is restored afterwards.
 */
export function drawPass(renderer: THREE.WebGLRenderer, material: THREE.Material, where: PassTarget): void {
  const { scene, mesh } = pass();
  mesh.material = material;
  const previous = renderer.getRenderTarget();
  const previousFace = renderer.getActiveCubeFace();
  const previousLevel = renderer.getActiveMipmapLevel();
  const autoClear = renderer.autoClear;
  renderer.autoClear = false; // every pass writes every pixel
  const t = where.target;
  if (t) {
    const level = where.level ?? 0;
    const [w, h] = where.size ?? [Math.max(1, t.width >> level), Math.max(1, t.height >> level)];
    t.viewport.set(0, 0, w, h);
    t.scissorTest = false;
    renderer.setRenderTarget(t, where.face ?? 0, level);
  }
  renderer.render(scene, passCamera);
  if (t) renderer.setRenderTarget(previous, previousFace, previousLevel);
  renderer.autoClear = autoClear;
}
