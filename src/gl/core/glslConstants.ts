/**
 * The one route by which TS constants reach GLSL: generated `#define`s, written by the loader
 * (src/gl/core/shaderLoader.ts) into the header of every shader it builds, in the groups below.
 * Each value is defined once, in TS, in the module a group names; this file only says which
 * GLSL name and type it gets. No GLSL file repeats one of these numbers as a literal
 * (tests/unit/gl/core/constants.test.ts scans shaders/ for them), nor defines one of these names.
 *
 * - src/brdf/constants.ts: every numeric export, under its own name, a float unless named in
 *   INT_CONSTANTS (a new constant appears in GLSL with no edit here; a non-numeric one fails loudly);
 * - the variant vocabulary (GEOMETRY_SCHLICK_GGX ...) of VARIANT_TABLE, src/state/material.ts;
 * - the ids of enumerations a uniform selects from (TONE_MAPPING_*, DISPLAY_*, IBL_SCENE_*,
 *   FURNACE_VIEW_*): `<PREFIX>_<VALUE>` = the value's index;
 * - the named constants of the material, IBL, furnace and hash code (MATERIAL_MAX_LIGHTS,
 *   IBL_*, SH_K*, DISPLAY_RAMP_STOPS, FURNACE_*, PCG_*, SOBOL_BITS).
 *
 * What differs between programs of one scene (the variant, a LUT's size and rule) is not a
 * constant: it is a build define (BuildOptions.defines).
 */
import * as constants from '../../brdf/constants';
import { PCG_INCREMENT, PCG_MULTIPLIER, PCG_OUTPUT_MULTIPLIER } from '../../brdf/integrate/random';
import { SOBOL_BITS } from '../furnace/estimator';
import { FURNACE_VIEW_MODES, HEAT_STOP_COUNT } from '../furnace/heatmap';
import { FURNACE_MAX_COLUMNS, FURNACE_MAX_ROWS, FURNACE_SPHERE_MARGIN } from '../furnace/layout';
import * as ibl from '../ibl/constants';
import { MAX_LIGHTS } from '../material/constants';
import { VARIANT_VOCABULARY_DEFINES } from '../material/variants';
import { glslFloat, glslInt, glslSymbol, glslUint } from './glslLiterals';
import { TONE_MAPPINGS } from './toneMapping';

export { glslFloat, glslInt, glslSymbol, glslUint };

/** Constants of src/brdf/constants.ts that GLSL uses as integers (texture sizes, loop bounds). */
export const INT_CONSTANTS: ReadonlySet<string> = new Set([
  'ENERGY_LUT_SIZE',
  'SPLIT_SUM_HORIZON_STEPS',
  'DOMINANT_DIRECTION_ORDER',
  'DOMINANT_DIRECTION_SCAN',
  'DOMINANT_DIRECTION_STEPS',
]);

export interface GlslConstantGroup {
  /** The TS module that defines the values (in the generated header and in errors). */
  readonly origin: string;
  /** name -> GLSL literal, in the order written. */
  readonly defines: Readonly<Record<string, string>>;
  /** The numbers behind the defines that no shader may repeat as a literal (ids and symbols excluded). */
  readonly values: Readonly<Record<string, number>>;
}

type Typed = readonly ['float' | 'int' | 'uint', number];
const LITERAL = { float: glslFloat, int: glslInt, uint: glslUint } as const;

/** A group of named numbers. */
function named(origin: string, entries: Readonly<Record<string, Typed>>): GlslConstantGroup {
  const defines: Record<string, string> = {};
  const values: Record<string, number> = {};
  for (const [name, [type, value]] of Object.entries(entries)) {
    defines[name] = LITERAL[type](value);
    values[name] = value;
  }
  return { origin, defines, values };
}

/** `<PREFIX>_<VALUE>` = index, for each value of an enumeration that a uniform takes as an int. */
function ids(origin: string, prefix: string, list: readonly string[], symbols: (value: string) => string = glslSymbol): GlslConstantGroup {
  return { origin, defines: Object.fromEntries(list.map((value, id) => [`${prefix}_${symbols(value)}`, String(id)])), values: {} };
}

function brdfConstants(): GlslConstantGroup {
  const entries: Record<string, Typed> = {};
  for (const [name, value] of Object.entries(constants).sort(([a], [b]) => (a < b ? -1 : a > b ? 1 : 0))) {
    if (typeof value !== 'number') throw new TypeError(`constants.ts export ${name} is not a number; give it a GLSL mapping`);
    entries[name] = [INT_CONSTANTS.has(name) ? 'int' : 'float', value];
  }
  for (const name of INT_CONSTANTS) if (!(name in entries)) throw new Error(`INT_CONSTANTS names ${name}, which constants.ts does not export`);
  return named('src/brdf/constants.ts', entries);
}

const BRDF_CONSTANTS = brdfConstants();

/** name -> GLSL literal, for every constant in src/brdf/constants.ts (sorted by name). */
export const GLSL_CONSTANT_DEFINES: Readonly<Record<string, string>> = Object.freeze(BRDF_CONSTANTS.defines);

/** Every group, in the order the loader writes them. */
export const GLSL_CONSTANT_GROUPS: readonly GlslConstantGroup[] = Object.freeze([
  BRDF_CONSTANTS,
  { origin: 'src/state/material.ts (VARIANT_TABLE)', defines: VARIANT_VOCABULARY_DEFINES, values: {} },
  ids('src/gl/core/toneMapping.ts', 'TONE_MAPPING', TONE_MAPPINGS),
  named('src/gl/material/constants.ts', { MATERIAL_MAX_LIGHTS: ['int', MAX_LIGHTS] }),
  named('src/gl/ibl/constants.ts', {
    IBL_ENV_CUBE_SIZE: ['float', ibl.ENV_CUBE_SIZE],
    IBL_PREFILTER_MAX_LOD: ['float', ibl.PREFILTER_MAX_LOD],
    IBL_FIS_LOD_BIAS: ['float', ibl.FIS_LOD_BIAS],
    IBL_CUBE_SUPERSAMPLE: ['int', ibl.CUBE_SUPERSAMPLE],
    IBL_DIFFUSE_FRESNEL_SIZE: ['int', ibl.DIFFUSE_FRESNEL_TABLE_SIZE],
    IBL_LUMA_R: ['float', ibl.LUMA_R],
    IBL_LUMA_G: ['float', ibl.LUMA_G],
    IBL_LUMA_B: ['float', ibl.LUMA_B],
    SH_K00: ['float', ibl.SH_K00],
    SH_K1: ['float', ibl.SH_K1],
    SH_K2: ['float', ibl.SH_K2],
    SH_K20: ['float', ibl.SH_K20],
    SH_K22: ['float', ibl.SH_K22],
    DISPLAY_RAMP_STOPS: ['int', ibl.HEAT_RAMP.stops.length],
  }),
  ids('src/gl/ibl/constants.ts', 'DISPLAY', ibl.DISPLAY_MODES),
  ids('src/gl/ibl/constants.ts', 'IBL_SCENE', ibl.IBL_SCENES),
  named('src/gl/furnace/layout.ts, heatmap.ts', {
    FURNACE_MAX_COLUMNS: ['int', FURNACE_MAX_COLUMNS],
    FURNACE_MAX_ROWS: ['int', FURNACE_MAX_ROWS],
    FURNACE_SPHERE_MARGIN: ['float', FURNACE_SPHERE_MARGIN],
    FURNACE_HEAT_STOPS: ['int', HEAT_STOP_COUNT],
  }),
  // 'heat-map' is FURNACE_VIEW_HEAT in shaders/furnace/display.frag.
  ids('src/gl/furnace/heatmap.ts', 'FURNACE_VIEW', FURNACE_VIEW_MODES, (v) => glslSymbol(v.replace(/-map$/, ''))),
  named('src/brdf/integrate/random.ts', {
    PCG_MULTIPLIER: ['uint', PCG_MULTIPLIER],
    PCG_INCREMENT: ['uint', PCG_INCREMENT],
    PCG_OUTPUT_MULTIPLIER: ['uint', PCG_OUTPUT_MULTIPLIER],
  }),
  named('src/gl/furnace/estimator.ts', { SOBOL_BITS: ['int', SOBOL_BITS] }),
]);
