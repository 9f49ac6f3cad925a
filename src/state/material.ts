/**
 * The parameters of <pbr-material>: one schema, from which its attributes, properties, controls
 * and validation derive (see schema.ts). Roughness is perceptual (what the slider shows);
 * alpha = roughness^2 is what D and G take.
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

export const MATERIAL_SCHEMA = {
  albedo: color({ name: 'albedo', attribute: 'albedo', label: 'Albedo', unit: '', default: '#c4704a',
    help: 'Base colour, picked in sRGB and converted to linear before shading.' }),
  metallic: num({ name: 'metallic', attribute: 'metallic', label: 'Metallic', unit: '', default: 0,
    min: 0, max: 1, step: 0.01, digits: 2 }),
  roughness: num({ name: 'roughness', attribute: 'roughness', label: 'Roughness', unit: '', default: 0.4,
    min: 0, max: 1, step: 0.01, digits: 2,
    help: 'Perceptual roughness; D and G take alpha = roughness². Below 0.01 the minimum applies.' }),
  lightIntensity: num({ name: 'lightIntensity', attribute: 'light-intensity', label: 'Light intensity', unit: 'W/m²',
    default: 3, min: 0, max: 20, step: 0.1, digits: 1,
    help: 'Irradiance the key light delivers to a surface facing it.' }),
  lightAzimuth: num({ name: 'lightAzimuth', attribute: 'light-azimuth', label: 'Light azimuth', unit: '°',
    default: 40, min: -180, max: 180, step: 1, digits: 0 }),
  lightElevation: num({ name: 'lightElevation', attribute: 'light-elevation', label: 'Light elevation', unit: '°',
    default: 35, min: -90, max: 90, step: 1, digits: 0 }),
  lights: num({ name: 'lights', attribute: 'lights', label: 'Number of lights', unit: '', default: 1,
    min: 1, max: 3, step: 1, digits: 0, integer: true,
    help: 'The key light (draggable) plus up to two fixed fill and rim lights.' }),
  exposure: num({ name: 'exposure', attribute: 'exposure', label: 'Exposure', unit: 'EV', default: 0,
    min: -6, max: 6, step: 0.1, digits: 1 }),
  toneMapping: choice({ name: 'toneMapping', attribute: 'tone-mapping', label: 'Tone mapping', unit: '', default: 'aces',
    options: [
      { value: 'none', label: 'None (clip)' },
      { value: 'reinhard', label: 'Reinhard' },
      { value: 'aces', label: 'ACES' },
    ] }),
  cameraAzimuth: num({ name: 'cameraAzimuth', attribute: 'camera-azimuth', label: 'Camera azimuth', unit: '°',
    default: 0, min: -180, max: 180, step: 1, digits: 0 }),
  cameraElevation: num({ name: 'cameraElevation', attribute: 'camera-elevation', label: 'Camera elevation', unit: '°',
    default: 0, min: -85, max: 85, step: 1, digits: 0 }),
  surface: choice({ name: 'surface', attribute: 'surface', label: 'Surface', unit: '', default: 'sphere',
    options: [{ value: 'sphere', label: 'Sphere' }, { value: 'plane', label: 'Plane' }] }),
  shading: choice({ name: 'shading', attribute: 'shading', label: 'Shading model', unit: '', default: 'cook-torrance',
    options: [{ value: 'cook-torrance', label: 'Cook-Torrance' }, { value: 'blinn-phong', label: 'Blinn-Phong' }] }),
  geometry: choice({ name: 'geometry', attribute: 'geometry', label: 'Geometry term G', unit: '', default: 'schlick-ggx',
    options: [
      { value: 'schlick-ggx', label: 'Schlick-GGX' },
      { value: 'smith-separable', label: 'Smith, separable' },
      { value: 'smith-height-correlated', label: 'Smith, correlated' },
    ] }),
  fresnel: choice({ name: 'fresnel', attribute: 'fresnel', label: 'Fresnel F', unit: '', default: 'schlick',
    options: [{ value: 'schlick', label: 'Schlick' }, { value: 'exact', label: 'Exact' }] }),
  diffuse: choice({ name: 'diffuse', attribute: 'diffuse', label: 'Diffuse model', unit: '', default: 'lambert',
    options: [{ value: 'lambert', label: 'Lambert' }, { value: 'burley', label: 'Burley' }] }),
  multiScatter: bool({ name: 'multiScatter', attribute: 'multi-scatter', label: 'Multiple scattering', unit: '', default: false,
    help: 'Kulla and Conty 2017 energy compensation.' }),
  precision: choice({ name: 'precision', attribute: 'precision', label: 'Shader precision', unit: '', default: 'highp',
    options: [{ value: 'highp', label: 'highp' }, { value: 'mediump', label: 'mediump' }] }),
  termD: bool({ name: 'termD', attribute: 'term-d', label: 'D (distribution)', unit: '', default: true }),
  termG: bool({ name: 'termG', attribute: 'term-g', label: 'G (geometry)', unit: '', default: true }),
  termF: bool({ name: 'termF', attribute: 'term-f', label: 'F (Fresnel)', unit: '', default: true }),
  termDiffuse: bool({ name: 'termDiffuse', attribute: 'term-diffuse', label: 'Diffuse', unit: '', default: true }),
  termSpecular: bool({ name: 'termSpecular', attribute: 'term-specular', label: 'Specular', unit: '', default: true }),
  view: choice({ name: 'view', attribute: 'view', label: 'Show alone', unit: '', default: 'none',
    options: [
      { value: 'none', label: 'Full BRDF' },
      { value: 'D', label: 'D alone' },
      { value: 'G', label: 'G alone' },
      { value: 'F', label: 'F alone' },
      { value: 'diffuse', label: 'Diffuse alone' },
      { value: 'specular', label: 'Specular alone' },
    ] }),
  mistakeLinearRoughness: bool({ name: 'mistakeLinearRoughness', attribute: 'mistake-linear-roughness',
    label: 'Mistake: alpha = roughness (no square)', unit: '', default: false }),
  mistakeNoFresnel: bool({ name: 'mistakeNoFresnel', attribute: 'mistake-no-fresnel',
    label: 'Mistake: no Fresnel (F = F0)', unit: '', default: false }),
  mistakeZeroF0: bool({ name: 'mistakeZeroF0', attribute: 'mistake-zero-f0',
    label: 'Mistake: F0 = 0 for dielectrics', unit: '', default: false }),
  mistakeBakedLighting: bool({ name: 'mistakeBakedLighting', attribute: 'mistake-baked-lighting',
    label: 'Mistake: lighting baked into the albedo', unit: '', default: false }),
  normalMap: choice({ name: 'normalMap', attribute: 'normal-map', label: 'Normal map', unit: '', default: 'none',
    options: [
      { value: 'none', label: 'None' },
      { value: 'tangent', label: 'Tangent space' },
      { value: 'wrong-space', label: 'Wrong space' },
    ] }),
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
