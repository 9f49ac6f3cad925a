/**
 * The one definition of every constant of the IBL pipeline. Pure: no three.js. GLSL gets the
 * ones its shaders read as generated defines (IBL_*, SH_K*, DISPLAY_*: src/gl/core/glslConstants.ts
 * names them); no shader repeats one of these numbers as a literal.
 */
import { ERROR_RAMP, colorMapCss, type ColorMap } from '../../color/colorMaps';
import { canvasTheme } from '../core/canvasTheme';
import { REC709_LUMINANCE } from '../../color/luminance';

/** Side of a face of the environment cube map, level 0 (a 512 x 256 map has about as many texels). */
export const ENV_CUBE_SIZE = 128;

/**
 * Levels of the specular prefiltered chain: 128, 64, ..., 4 texels a side. Level m holds
 * roughness r_m = 1 - sqrt(1 - m / L), L = PREFILTER_LEVELS - 1 (shaders/ibl/common.glsl).
 */
export const PREFILTER_LEVELS = 6;
export const PREFILTER_MAX_LOD = PREFILTER_LEVELS - 1;

/**
 * Roughness of mip m of the prefiltered chain, r_m = 1 - sqrt(1 - m / L), the inverse of
 * roughnessToLod (twins of lodToRoughness / roughnessToLod in shaders/ibl/common.glsl).
 */
export function levelRoughness(level: number): number {
  return 1 - Math.sqrt(Math.max(0, 1 - level / PREFILTER_MAX_LOD));
}

/** lod = L r (2 - r) (Filament, perceptualRoughnessToLod). */
export function roughnessToLod(roughness: number): number {
  const r = Math.min(1, Math.max(0, roughness));
  return PREFILTER_MAX_LOD * r * (2 - r);
}

/**
 * Prefilter samples per texel grow by this factor per mip (capped at PREFILTER_MAX_SAMPLES): mip
 * m has a quarter of the texels of mip m - 1, so every mip costs about the same, and the rough
 * mips, whose wide lobes need the most samples, get them. The sample-count setting is mip 1's.
 */
export const PREFILTER_SAMPLE_GROWTH = 4;
export const PREFILTER_MAX_SAMPLES = 4096;

/** Samples per texel of mip `level`: 1 for the mirror, then samples x GROWTH^(level - 1), capped. */
export function prefilterSamplesAt(level: number, samples: number): number {
  if (level === 0) return 1;
  return Math.max(1, Math.min(PREFILTER_MAX_SAMPLES, Math.round(samples * PREFILTER_SAMPLE_GROWTH ** (level - 1))));
}

/** Side of a face of the cosine-convolved irradiance cube (irradiance is smooth: 32 is plenty). */
export const IRRADIANCE_CUBE_SIZE = 32;

/** Filtered importance sampling: Filament's cmgen bias (+1 level) on Krivanek and Colbert's lod. */
export const FIS_LOD_BIAS = 1;

/** Nearest-texel samples per cube texel along each axis when the equirect is resampled (box filter). */
export const CUBE_SUPERSAMPLE = 4;

/** Nodes of the diffuse Fresnel table c(n.v) (src/gl/ibl/diffuseFresnel.ts). */
export const DIFFUSE_FRESNEL_TABLE_SIZE = 64;

/** Side of the float images the split sum, three.js and the ground truth are rendered and compared at. */
export const COMPARE_SIZE = 160;

/** Size of the analytic environments (the same as the EXRs of @pmndrs/assets). */
export const ANALYTIC_ENV_WIDTH = 512;
export const ANALYTIC_ENV_HEIGHT = 256;

/** Rec. 709 luminance weights (src/color/luminance.ts): importance of a texel to sample. */
export const [LUMA_R, LUMA_G, LUMA_B] = REC709_LUMINANCE;

/**
 * Real spherical harmonics normalisation constants, bands 0..2 (Ramamoorthi and Hanrahan 2001,
 * "An Efficient Representation for Irradiance Environment Maps", eq. 3):
 * Y00 = K00, Y1m = K1 (y, z, x), Y2-2 = K2 xy, Y2-1 = K2 yz, Y20 = K20 (3 z^2 - 1),
 * Y21 = K2 xz, Y22 = K22 (x^2 - y^2).
 */
export const SH_K00 = 0.5 * Math.sqrt(1 / Math.PI);
export const SH_K1 = Math.sqrt(3 / (4 * Math.PI));
export const SH_K2 = 0.5 * Math.sqrt(15 / Math.PI);
export const SH_K20 = 0.25 * Math.sqrt(5 / Math.PI);
export const SH_K22 = 0.25 * Math.sqrt(15 / Math.PI);

/**
 * The clamped-cosine kernel's SH coefficients per band, A_l (Ramamoorthi and Hanrahan 2001,
 * eq. 8-9): E_lm = A_l L_lm, A0 = pi, A1 = 2 pi / 3, A2 = pi / 4. Irradiance, not irradiance / pi.
 */
export const SH_A0 = Math.PI;
export const SH_A1 = (2 * Math.PI) / 3;
export const SH_A2 = Math.PI / 4;

/**
 * The heat-map ramp of the comparisons: the canvas theme's error map (src/gl/core/canvasTheme.ts:
 * src/color/colorMaps.ts ERROR_RAMP, or its projector respacing). The shader gets its stops as a
 * uniform array (set at each display, src/gl/ibl/display.ts) and the legend as a CSS gradient
 * (heatRampCss), from the same map. HEAT_RAMP is the default mode's; every mode's ramp has its
 * number of stops (the shader's array length).
 */
export const HEAT_RAMP: ColorMap = ERROR_RAMP;

export function heatRampCss(map: ColorMap = canvasTheme().error): string {
  return colorMapCss(map);
}

/** What shaders/ibl/iblDisplay.frag draws (uMode); GLSL compares it with DISPLAY_<MODE>. */
export const DISPLAY_MODES = ['compare', 'heat', 'cube', 'cube-irradiance', 'sh', 'irradiance-difference', 'equirect', 'lut'] as const;
export type DisplayMode = (typeof DISPLAY_MODES)[number];

/** The scenes shaders/ibl/scene.glsl traces (uScene); GLSL compares it with IBL_SCENE_<SCENE>. */
export const IBL_SCENES = ['sphere', 'floor'] as const;
export type IblScene = (typeof IBL_SCENES)[number];
