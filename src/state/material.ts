/**
 * The parameters of <pbr-material>: one schema, from which its attributes, properties, controls
 * and validation derive (see schema.ts). Roughness is perceptual (what the slider shows);
 * alpha = roughness^2 is what D and G take. The discrete parameters, which choose a shader
 * variant, come from VARIANT_TABLE below, with their GLSL defines; the rest are uniforms.
 */
import type { BooleanParam, ColorParam, EnumParam, NumberParam, Schema, Values } from './schema';

const num = (p: Omit<NumberParam, 'type'>): NumberParam => ({ type: 'number', ...p });
const bool = (p: Omit<BooleanParam, 'type'>): BooleanParam => ({ type: 'boolean', ...p });
const color = (p: Omit<ColorParam, 'type'>): ColorParam => ({ type: 'color', ...p });
function choice<const T extends string>(p: Omit<EnumParam<T>, 'type'>): EnumParam<T> {
  return { type: 'enum', ...p };
}

/** Terms an equation can link to (data-term): the BRDF terms plus the denominator 4 n.l n.v. */
export const LINKABLE_TERMS = ['D', 'G', 'F', 'denominator', 'diffuse', 'specular'] as const;
export type LinkableTerm = (typeof LINKABLE_TERMS)[number];

export const TERM_NAMES: Readonly<Record<LinkableTerm, string>> = {
  D: 'D, the normal distribution',
  G: 'G, masking and shadowing',
  F: 'F, Fresnel',
  denominator: 'the denominator 4 (n·l)(n·v)',
  diffuse: 'the diffuse term',
  specular: 'the specular term',
};

/**
 * How a discrete parameter of <pbr-material> reaches the GPU: each one picks a shader variant
 * (src/gl/material/variants.ts), never a uniform.
 * - 'enum': `#define <define> <symbols>_<VALUE>`, the symbols numbered in option order and
 *   defined in every shader, so GLSL reads `#if BRDF_GEOMETRY == GEOMETRY_SCHLICK_GGX`;
 * - 'flag': `#define <define> 0|1`;
 * - 'precision': the fragment stage's default float precision, not a define.
 */
export type VariantRow =
  | { readonly kind: 'enum'; readonly define: string; readonly symbols: string; readonly param: EnumParam }
  | { readonly kind: 'flag'; readonly define: string; readonly param: BooleanParam }
  | { readonly kind: 'precision'; readonly param: EnumParam<'highp' | 'mediump'> };

const enumRow = <const P extends EnumParam>(define: string, symbols: string, param: P) => ({ kind: 'enum', define, symbols, param }) as const;
const flagRow = <const P extends BooleanParam>(define: string, param: P) => ({ kind: 'flag', define, param }) as const;
const precisionRow = <const P extends EnumParam<'highp' | 'mediump'>>(param: P) => ({ kind: 'precision', param }) as const;

/**
 * The variant table: one row per discrete parameter of <pbr-material>, giving its schema entry
 * (attribute, property, control, validation, default), its field of MaterialVariant and its
 * GLSL define. Like three.js's one `parameterNames` list (WebGLPrograms.js), it is the only
 * list: the variant type, its defaults, validation, define set and cache key, and the mapping
 * from parameters all derive from it (src/gl/material/variants.ts). A new switch is one row
 * here and one `#if` branch in GLSL. Each key is its parameter's name, and the model rows list
 * src/brdf's GEOMETRY_MODELS, FRESNEL_MODELS and DIFFUSE_MODELS in their order
 * (tests/unit/gl/material/variants.test.ts checks both).
 */
export const VARIANT_TABLE = {
  surface: enumRow(
    'SURFACE',
    'SURFACE',
    choice({
      name: 'surface',
      attribute: 'surface',
      label: 'Surface',
      unit: '',
      default: 'sphere',
      options: [
        { value: 'sphere', label: 'Sphere' },
        { value: 'plane', label: 'Plane' },
      ],
    }),
  ),
  shading: enumRow(
    'SHADING',
    'SHADING',
    choice({
      name: 'shading',
      attribute: 'shading',
      label: 'Shading model',
      unit: '',
      default: 'cook-torrance',
      options: [
        { value: 'cook-torrance', label: 'Cook-Torrance' },
        { value: 'blinn-phong', label: 'Blinn-Phong' },
      ],
    }),
  ),
  geometry: enumRow(
    'BRDF_GEOMETRY',
    'GEOMETRY',
    choice({
      name: 'geometry',
      attribute: 'geometry',
      label: 'Geometry term G',
      unit: '',
      default: 'schlick-ggx',
      options: [
        { value: 'schlick-ggx', label: 'Schlick-GGX' },
        { value: 'smith-separable', label: 'Smith, separable' },
        { value: 'smith-height-correlated', label: 'Smith, correlated' },
      ],
    }),
  ),
  fresnel: enumRow(
    'BRDF_FRESNEL',
    'FRESNEL',
    choice({
      name: 'fresnel',
      attribute: 'fresnel',
      label: 'Fresnel F',
      unit: '',
      default: 'schlick',
      options: [
        { value: 'schlick', label: 'Schlick' },
        { value: 'exact', label: 'Exact' },
      ],
    }),
  ),
  diffuse: enumRow(
    'BRDF_DIFFUSE',
    'DIFFUSE',
    choice({
      name: 'diffuse',
      attribute: 'diffuse',
      label: 'Diffuse model',
      unit: '',
      default: 'lambert',
      options: [
        { value: 'lambert', label: 'Lambert' },
        { value: 'burley', label: 'Burley' },
      ],
    }),
  ),
  multiScatter: flagRow(
    'BRDF_MULTI_SCATTER',
    bool({
      name: 'multiScatter',
      attribute: 'multi-scatter',
      label: 'Multiple scattering',
      unit: '',
      default: false,
      help: 'Kulla and Conty 2017 energy compensation.',
    }),
  ),
  precision: precisionRow(
    choice({
      name: 'precision',
      attribute: 'precision',
      label: 'Shader precision',
      unit: '',
      default: 'highp',
      options: [
        { value: 'highp', label: 'highp' },
        { value: 'mediump', label: 'mediump' },
      ],
    }),
  ),
  termD: flagRow('BRDF_TERM_D', bool({ name: 'termD', attribute: 'term-d', label: 'D (distribution)', unit: '', default: true })),
  termG: flagRow('BRDF_TERM_G', bool({ name: 'termG', attribute: 'term-g', label: 'G (geometry)', unit: '', default: true })),
  termF: flagRow('BRDF_TERM_F', bool({ name: 'termF', attribute: 'term-f', label: 'F (Fresnel)', unit: '', default: true })),
  termDiffuse: flagRow('BRDF_TERM_DIFFUSE', bool({ name: 'termDiffuse', attribute: 'term-diffuse', label: 'Diffuse', unit: '', default: true })),
  termSpecular: flagRow('BRDF_TERM_SPECULAR', bool({ name: 'termSpecular', attribute: 'term-specular', label: 'Specular', unit: '', default: true })),
  view: enumRow(
    'DEBUG_VIEW',
    'DEBUG',
    choice({
      name: 'view',
      attribute: 'view',
      label: 'Show alone',
      unit: '',
      default: 'none',
      options: [
        { value: 'none', label: 'Full BRDF' },
        { value: 'D', label: 'D alone' },
        { value: 'G', label: 'G alone' },
        { value: 'F', label: 'F alone' },
        { value: 'diffuse', label: 'Diffuse alone' },
        { value: 'specular', label: 'Specular alone' },
      ],
    }),
  ),
  mistakeLinearRoughness: flagRow(
    'MISTAKE_LINEAR_ROUGHNESS',
    bool({ name: 'mistakeLinearRoughness', attribute: 'mistake-linear-roughness', label: 'Mistake: alpha = roughness (no square)', unit: '', default: false }),
  ),
  mistakeNoFresnel: flagRow(
    'MISTAKE_NO_FRESNEL',
    bool({ name: 'mistakeNoFresnel', attribute: 'mistake-no-fresnel', label: 'Mistake: no Fresnel (F = F0)', unit: '', default: false }),
  ),
  mistakeZeroF0: flagRow(
    'MISTAKE_ZERO_F0',
    bool({ name: 'mistakeZeroF0', attribute: 'mistake-zero-f0', label: 'Mistake: F0 = 0 for dielectrics', unit: '', default: false }),
  ),
  mistakeBakedLighting: flagRow(
    'MISTAKE_BAKED_LIGHTING',
    bool({ name: 'mistakeBakedLighting', attribute: 'mistake-baked-lighting', label: 'Mistake: lighting baked into the albedo', unit: '', default: false }),
  ),
  normalMap: enumRow(
    'NORMAL_MAP',
    'NORMAL_MAP',
    choice({
      name: 'normalMap',
      attribute: 'normal-map',
      label: 'Normal map',
      unit: '',
      default: 'none',
      options: [
        { value: 'none', label: 'None' },
        { value: 'tangent', label: 'Tangent space' },
        { value: 'wrong-space', label: 'Wrong space' },
      ],
    }),
  ),
} as const satisfies Readonly<Record<string, VariantRow>>;

export type VariantTable = typeof VARIANT_TABLE;
export type VariantParamName = keyof VariantTable;
type VariantSchema = { readonly [K in VariantParamName]: VariantTable[K]['param'] };

function variantSchema(table: VariantTable): VariantSchema {
  return Object.fromEntries(Object.entries(table).map(([name, row]) => [name, row.param])) as unknown as VariantSchema;
}

export const MATERIAL_SCHEMA = {
  albedo: color({
    name: 'albedo',
    attribute: 'albedo',
    label: 'Albedo',
    unit: '',
    default: '#c4704a',
    help: 'Base colour, picked in sRGB and converted to linear before shading.',
  }),
  metallic: num({ name: 'metallic', attribute: 'metallic', label: 'Metallic', unit: '', default: 0, min: 0, max: 1, step: 0.01, digits: 2 }),
  roughness: num({
    name: 'roughness',
    attribute: 'roughness',
    label: 'Roughness',
    unit: '',
    default: 0.4,
    min: 0,
    max: 1,
    step: 0.01,
    digits: 2,
    help: 'Perceptual roughness; D and G take alpha = roughness². Below 0.01 the minimum applies.',
  }),
  lightIntensity: num({
    name: 'lightIntensity',
    attribute: 'light-intensity',
    label: 'Light intensity',
    unit: 'W/m²',
    default: 3,
    min: 0,
    max: 20,
    step: 0.1,
    digits: 1,
    help: 'Irradiance the key light delivers to a surface facing it.',
  }),
  lightAzimuth: num({
    name: 'lightAzimuth',
    attribute: 'light-azimuth',
    label: 'Light azimuth',
    unit: '°',
    default: 40,
    min: -180,
    max: 180,
    step: 1,
    digits: 0,
  }),
  lightElevation: num({
    name: 'lightElevation',
    attribute: 'light-elevation',
    label: 'Light elevation',
    unit: '°',
    default: 35,
    min: -90,
    max: 90,
    step: 1,
    digits: 0,
  }),
  lights: num({
    name: 'lights',
    attribute: 'lights',
    label: 'Number of lights',
    unit: '',
    default: 1,
    min: 1,
    max: 3,
    step: 1,
    digits: 0,
    integer: true,
    help: 'The key light (draggable) plus up to two fixed fill and rim lights.',
  }),
  exposure: num({ name: 'exposure', attribute: 'exposure', label: 'Exposure', unit: 'EV', default: 0, min: -6, max: 6, step: 0.1, digits: 1 }),
  toneMapping: choice({
    name: 'toneMapping',
    attribute: 'tone-mapping',
    label: 'Tone mapping',
    unit: '',
    default: 'aces',
    options: [
      { value: 'none', label: 'None (clip)' },
      { value: 'reinhard', label: 'Reinhard' },
      { value: 'aces', label: 'ACES' },
    ],
  }),
  cameraAzimuth: num({
    name: 'cameraAzimuth',
    attribute: 'camera-azimuth',
    label: 'Camera azimuth',
    unit: '°',
    default: 0,
    min: -180,
    max: 180,
    step: 1,
    digits: 0,
  }),
  cameraElevation: num({
    name: 'cameraElevation',
    attribute: 'camera-elevation',
    label: 'Camera elevation',
    unit: '°',
    default: 0,
    min: -85,
    max: 85,
    step: 1,
    digits: 0,
  }),
  ...variantSchema(VARIANT_TABLE),
} as const satisfies Schema;

export type MaterialSchema = typeof MATERIAL_SCHEMA;
export type MaterialParams = Values<MaterialSchema>;
export type MaterialParamName = keyof MaterialSchema;

/**
 * Control groups, in the order they are laid out. The `controls` attribute lists group or
 * parameter names to show; without it DEFAULT_CONTROLS applies.
 */
export const CONTROL_GROUPS: Readonly<Record<string, readonly MaterialParamName[]>> = {
  material: ['albedo', 'metallic', 'roughness'],
  light: ['lightIntensity', 'exposure', 'toneMapping', 'lightAzimuth', 'lightElevation'],
  terms: ['termD', 'termG', 'termF', 'termDiffuse', 'termSpecular', 'view'],
  models: ['shading', 'geometry', 'fresnel', 'diffuse', 'multiScatter'],
  camera: ['cameraAzimuth', 'cameraElevation', 'surface', 'lights'],
  advanced: ['precision'],
  mistakes: ['mistakeLinearRoughness', 'mistakeNoFresnel', 'mistakeZeroF0', 'mistakeBakedLighting', 'normalMap'],
};

export const GROUP_LABELS: Readonly<Record<string, string>> = {
  material: 'Material',
  light: 'Light and exposure',
  terms: 'Terms',
  models: 'Models',
  camera: 'Camera and scene',
  advanced: 'Precision',
  mistakes: 'Common mistakes',
};

export const DEFAULT_CONTROLS = ['material', 'light', 'terms', 'models'] as const;
