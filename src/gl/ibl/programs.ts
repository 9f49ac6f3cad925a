/**
 * The IBL programs (shaders/ibl/*.frag on shaders/fullscreen.vert), built on first use in the
 * page's program cache, keyed by entry and geometry model (the only discrete choice: the
 * shaders include the BRDF library, whose G must match the LUT's). Everything else (sample
 * counts, strategy, FIS, modes) is a uniform, so a slider never compiles a program; and nothing
 * here is compiled until a <pbr-ibl> has an environment to draw. Each pass draws with the
 * page's one fullscreen triangle (src/gl/core/fullscreenPass.ts).
 */
import type { GeometryModel } from '../../brdf/index';
import { createProgram, programCache, type Program } from '../core/programs';
import { buildShader, type BuiltShader } from '../core/shaderLoader';
import { bool, defineUniforms, float, int, texture, uint, vec2, vec3, vec3Array, type UniformBlock } from '../core/uniforms';
import { makeVariant, variantDefines } from '../material/variants';
import { DISPLAY_MODES, HEAT_RAMP, type DisplayMode } from './constants';

export const IBL_ENTRIES = {
  equirectToCube: 'ibl/equirectToCube.frag',
  downsample: 'ibl/downsample.frag',
  prefilter: 'ibl/prefilter.frag',
  irradiance: 'ibl/irradiance.frag',
  iblShade: 'ibl/iblShade.frag',
  groundTruth: 'ibl/groundTruth.frag',
  display: 'ibl/iblDisplay.frag',
  prefilterReference: 'ibl/prefilterReference.frag',
  cubeProbe: 'ibl/cubeProbe.frag',
} as const;
export type IblProgram = keyof typeof IBL_ENTRIES;

export function displayModeId(mode: DisplayMode): number {
  return DISPLAY_MODES.indexOf(mode);
}

/** Defines of every IBL program: the BRDF variant (Schlick F, Lambert, no MS lobe). The IBL constants are generated (src/gl/core/glslConstants.ts). */
export function iblProgramDefines(geometry: GeometryModel): Record<string, string> {
  return variantDefines(makeVariant({ geometry, fresnel: 'schlick', diffuse: 'lambert', multiScatter: false }));
}

/** Both stages, as the loader builds them (also compiled by glslangValidator in tests/glsl). */
export function buildIblShaders(
  program: IblProgram,
  geometry: GeometryModel,
  extra: Record<string, string> = {},
): { vertex: BuiltShader; fragment: BuiltShader } {
  return {
    vertex: buildShader('fullscreen.vert', { stage: 'vertex' }),
    fragment: buildShader(IBL_ENTRIES[program], { stage: 'fragment', defines: { ...iblProgramDefines(geometry), ...extra } }),
  };
}

/** The display pass's defines for one mode: DISPLAY_ONLY is its DISPLAY_<MODE> id. */
export function displayDefines(mode: DisplayMode): Record<string, string> {
  return { DISPLAY_ONLY: String(displayModeId(mode)) };
}

/** shaders/ibl/scene.glsl: the camera and the scene traced (src/gl/ibl/scene.ts sets them). */
export const IBL_SCENE_UNIFORMS = {
  uCameraPosition: vec3(),
  uCameraRight: vec3(),
  uCameraUp: vec3(),
  uCameraForward: vec3(),
  uTanHalfFov: float(),
  uViewSize: vec2(1, 1),
  uScene: int(),
  uFloorHalfSize: float(),
};
/** The material of iblShade.frag and groundTruth.frag (src/gl/ibl/comparison.ts sets them). */
export const IBL_MATERIAL_UNIFORMS = {
  uAlbedo: vec3(),
  uMetallic: float(),
  uRoughness: float(),
  uMultiScatter: bool(),
  uIblEnergyTable: texture(),
  uEnergyLossAvg: float(),
};
/** shaders/ibl/envSampling.glsl: the equirect and its importance-sampling tables. */
const ENV_SAMPLING = { uEquirect: texture(), uMarginalCdf: texture(), uConditionalCdf: texture(), uEnvNorm: float(1) };
const SH = () => vec3Array(9);

/** The uniforms of each program. */
export const IBL_UNIFORMS = {
  equirectToCube: defineUniforms({ uEquirect: texture(), uFace: int(), uSize: float() }),
  downsample: defineUniforms({ uSource: texture(), uFace: int(), uSourceSize: float(), uFactor: int(1) }),
  prefilter: defineUniforms({
    uEnvironment: texture(),
    uFace: int(),
    uSize: float(),
    uRoughness: float(),
    uSamples: int(1),
    uVndf: bool(),
    uFis: bool(true),
  }),
  irradiance: defineUniforms({ uEnvironment: texture(), uFace: int(), uSize: float(), uSamples: int(1), uFis: bool(true) }),
  iblShade: defineUniforms({
    ...IBL_SCENE_UNIFORMS,
    ...IBL_MATERIAL_UNIFORMS,
    uPrefiltered: texture(),
    uIrradianceCube: texture(),
    uIrradianceFromSH: bool(true),
    uDominantDirection: bool(true),
    uSH: SH(),
    uDfgLut: texture(),
    uDfgLutSize: float(1),
    uDiffuseFresnel: texture(),
  }),
  groundTruth: defineUniforms({
    ...IBL_SCENE_UNIFORMS,
    ...IBL_MATERIAL_UNIFORMS,
    ...ENV_SAMPLING,
    uPrevious: texture(),
    uSampleStart: int(),
    uSampleCount: int(),
    uSeed: uint(),
  }),
  prefilterReference: defineUniforms({ ...ENV_SAMPLING, uDirections: texture(), uSamples: int(1) }),
  cubeProbe: defineUniforms({ uCube: texture(), uDirections: texture(), uLodScale: float(1) }),
  display: defineUniforms({
    ...IBL_SCENE_UNIFORMS,
    uMode: int(),
    uBackground: vec3(),
    uExposure: float(),
    uToneMapping: int(),
    uImageA: texture(),
    uScaleA: float(1),
    uImageB: texture(),
    uScaleB: float(1),
    uMask: texture(),
    uSplit: float(0.5),
    uHeatMax: float(1),
    uRamp: vec3Array(HEAT_RAMP.stops.length, (i) => HEAT_RAMP.stops[i]!),
    uCube: texture(),
    uLod: float(),
    uSH: SH(),
    uEquirect: texture(),
    uLut: texture(),
    uLutSize: float(1),
  }),
} as const;
type IblSpecs<P extends IblProgram> = (typeof IBL_UNIFORMS)[P]['specs'];
export type IblProgramOf<P extends IblProgram> = Program<IblSpecs<P>>;

/**
 * The display pass of one mode (shaders/ibl/iblDisplay.frag with DISPLAY_ONLY): the other modes'
 * code is compiled out, which halves a picture's time on SwiftShader (the split view of a
 * comparison: 50 to 90 ms with every mode in one program, 25 to 37 ms alone).
 */
export function displayProgram(mode: DisplayMode): IblProgramOf<'display'> {
  return programCache.get(`pbr-ibl display/${mode}`, (name) => {
    const { vertex, fragment } = buildIblShaders('display', 'schlick-ggx', displayDefines(mode));
    return createProgram(name, { vertex, fragment, uniforms: IBL_UNIFORMS.display, pass: true });
  });
}

/** The shared program of an entry (its uniforms are set right before each pass). */
export function iblProgram<P extends IblProgram>(program: P, geometry: GeometryModel): IblProgramOf<P> {
  return programCache.get(`pbr-ibl ${program}/${geometry}`, (name) => {
    const { vertex, fragment } = buildIblShaders(program, geometry);
    const uniforms = IBL_UNIFORMS[program] as unknown as UniformBlock<IblSpecs<P>>;
    return createProgram(name, { vertex, fragment, uniforms, pass: true });
  });
}
