/**
 * The parameters of <pbr-ibl> as a src/state schema: one description per parameter (attribute,
 * label, range, default), from which its attribute, property, control and validation derive.
 * The material pickers reuse <pbr-material>'s entries (the same attribute reads the same way on
 * every widget); the defaults are those of three.js's MeshStandardMaterial (height-correlated
 * Smith, compensated), so its view is a like-for-like peer.
 */
import { MATERIAL_SCHEMA } from './material';
import type { BooleanParam, EnumParam, NumberParam, Schema, Values } from './schema';
import { ENVIRONMENTS, type EnvironmentId } from '../gl/ibl/environmentList';

const num = (p: Omit<NumberParam, 'type'>): NumberParam => ({ type: 'number', ...p });
const bool = (p: Omit<BooleanParam, 'type'>): BooleanParam => ({ type: 'boolean', ...p });
function choice<const T extends string>(p: Omit<EnumParam<T>, 'type'>): EnumParam<T> {
  return { type: 'enum', ...p };
}

/** Sample-count parameters move in powers of two on their sliders (the attribute takes any integer). */
export const SAMPLE_PARAMS = ['prefilterSamples', 'irradianceSamples', 'groundTruthSamples'] as const;

export const IBL_SCHEMA = {
  environment: choice<EnvironmentId>({
    name: 'environment',
    attribute: 'environment',
    label: 'Environment',
    unit: '',
    default: 'studio',
    options: ENVIRONMENTS.map((e) => ({ value: e.id, label: e.label })),
  }),
  scene: choice({
    name: 'scene',
    attribute: 'scene',
    label: 'Scene',
    unit: '',
    default: 'sphere',
    options: [
      { value: 'sphere', label: 'Sphere' },
      { value: 'floor', label: 'Floor at a grazing angle' },
    ],
    help: 'The floor is seen 8 degrees above its plane: where n = v = r is furthest from the truth.',
  }),
  albedo: { ...MATERIAL_SCHEMA.albedo, default: '#e8d4b0' },
  metallic: { ...MATERIAL_SCHEMA.metallic, default: 1 },
  roughness: { ...MATERIAL_SCHEMA.roughness, default: 0.3 },
  geometry: { ...MATERIAL_SCHEMA.geometry, default: 'smith-height-correlated' },
  multiScatter: { ...MATERIAL_SCHEMA.multiScatter, default: true },
  irradiance: choice({
    name: 'irradiance',
    attribute: 'irradiance',
    label: 'Diffuse irradiance',
    unit: '',
    default: 'sh',
    options: [
      { value: 'sh', label: '9 SH coefficients' },
      { value: 'convolution', label: 'Cosine convolution' },
    ],
  }),
  dominantDirection: bool({
    name: 'dominantDirection',
    attribute: 'dominant-direction',
    label: 'Bend R toward n (dominant direction)',
    unit: '',
    default: true,
    help: "Read the prefiltered map along mix(R, n, t), with t fitted per n·v and roughness so the prefilter's lobe best matches the BRDF's (Filament and three.js use t = alpha² at every view).",
  }),
  strategy: choice({
    name: 'strategy',
    attribute: 'strategy',
    label: 'Prefilter sampling',
    unit: '',
    default: 'vndf',
    options: [
      { value: 'vndf', label: 'GGX visible normals (VNDF)' },
      { value: 'ndf', label: 'GGX normals (NDF)' },
    ],
  }),
  fis: bool({
    name: 'fis',
    attribute: 'fis',
    label: 'Filtered importance sampling',
    unit: '',
    default: true,
    help: 'Krivanek and Colbert 2008: each sample reads the mip matching its solid angle.',
  }),
  prefilterSamples: num({
    name: 'prefilterSamples',
    attribute: 'prefilter-samples',
    label: 'Prefilter samples',
    unit: '',
    default: 128,
    min: 1,
    max: 4096,
    step: 1,
    digits: 0,
    integer: true,
    help: 'GGX samples per texel of mip 1; each rougher mip gets 4 times as many (up to 4096), so each mip costs the same.',
  }),
  irradianceSamples: num({
    name: 'irradianceSamples',
    attribute: 'irradiance-samples',
    label: 'Convolution samples',
    unit: '',
    default: 64,
    min: 1,
    max: 4096,
    step: 1,
    digits: 0,
    integer: true,
    help: 'Cosine samples per texel of the irradiance cube.',
  }),
  groundTruthSamples: num({
    name: 'groundTruthSamples',
    attribute: 'ground-truth-samples',
    label: 'Ground-truth samples',
    unit: '',
    default: 512,
    min: 1,
    max: 16384,
    step: 1,
    digits: 0,
    integer: true,
    help: 'Monte Carlo samples per pixel of the reference.',
  }),
  compare: choice({
    name: 'compare',
    attribute: 'compare',
    label: 'Split view',
    unit: '',
    default: 'split-sum/ground-truth',
    options: [
      { value: 'split-sum/ground-truth', label: 'Split sum | ground truth' },
      { value: 'three/ground-truth', label: 'three.js | ground truth' },
      { value: 'split-sum/three', label: 'Split sum | three.js' },
    ],
  }),
  split: num({ name: 'split', attribute: 'split', label: 'Split line', unit: '%', default: 50, min: 0, max: 100, step: 1, digits: 0 }),
  difference: choice({
    name: 'difference',
    attribute: 'difference',
    label: 'Heat map of',
    unit: '',
    default: 'split-sum',
    options: [
      { value: 'split-sum', label: '|split sum − ground truth|' },
      { value: 'three', label: '|three.js − ground truth|' },
    ],
  }),
  exposure: { ...MATERIAL_SCHEMA.exposure, help: 'Added to the environment’s own exposure.' },
  toneMapping: MATERIAL_SCHEMA.toneMapping,
} as const satisfies Schema;

export type IblSchema = typeof IBL_SCHEMA;
export type IblParams = Values<IblSchema>;
export type IblParamName = keyof IblSchema;

export const IBL_CONTROL_GROUPS: Readonly<Record<string, readonly IblParamName[]>> = {
  scene: ['environment', 'scene', 'exposure', 'toneMapping'],
  material: ['albedo', 'metallic', 'roughness', 'geometry', 'multiScatter'],
  splitSum: ['strategy', 'fis', 'prefilterSamples', 'irradiance', 'irradianceSamples', 'dominantDirection'],
  reference: ['groundTruthSamples', 'compare', 'split', 'difference'],
};

export const IBL_GROUP_LABELS: Readonly<Record<string, string>> = {
  scene: 'Environment and view',
  material: 'Material',
  splitSum: 'Split sum: precomputation',
  reference: 'Ground truth and comparison',
};
