/**
 * The parameters of <pbr-playground> as a src/state schema: the material and light sliders are
 * <pbr-material>'s entries (same attribute, same range, same words), so the reader's sphere and
 * the reference are lit and shaded with the values the lessons use; plus what the picture shows
 * beside the reader's sphere and whether the overlays mark bad pixels. Pure (unit-tested in Node).
 */
import { MATERIAL_SCHEMA } from './material';
import type { BooleanParam, EnumParam, Schema, Values } from './schema';

function choice<const T extends string>(p: Omit<EnumParam<T>, 'type'>): EnumParam<T> {
  return { type: 'enum', ...p };
}
const bool = (p: Omit<BooleanParam, 'type'>): BooleanParam => ({ type: 'boolean', ...p });

export const PLAYGROUND_SCHEMA = {
  albedo: MATERIAL_SCHEMA.albedo,
  metallic: MATERIAL_SCHEMA.metallic,
  roughness: MATERIAL_SCHEMA.roughness,
  lightIntensity: MATERIAL_SCHEMA.lightIntensity,
  lightAzimuth: MATERIAL_SCHEMA.lightAzimuth,
  lightElevation: MATERIAL_SCHEMA.lightElevation,
  exposure: MATERIAL_SCHEMA.exposure,
  toneMapping: MATERIAL_SCHEMA.toneMapping,
  compare: choice({
    name: 'compare',
    attribute: 'compare',
    label: 'Right-hand sphere',
    unit: '',
    default: 'reference',
    options: [
      { value: 'reference', label: 'The reference' },
      { value: 'difference', label: 'Difference from the reference' },
    ],
    help: 'Beside your sphere: the reference BRDF, or |yours − reference| in false colour.',
  }),
  overlay: bool({
    name: 'overlay',
    attribute: 'overlay',
    label: 'Mark NaN, negative and energy-gaining pixels',
    unit: '',
    default: true,
    help: 'On your sphere: magenta where a value is NaN or infinite, cyan where one is negative, yellow stripes where it reflects more light than arrives (a white furnace at the pixel’s n·v).',
  }),
} as const satisfies Schema;

export type PlaygroundSchema = typeof PLAYGROUND_SCHEMA;
export type PlaygroundParams = Values<PlaygroundSchema>;
export type PlaygroundParamName = keyof PlaygroundSchema & string;

export const PLAYGROUND_CONTROL_GROUPS: Readonly<Record<string, readonly PlaygroundParamName[]>> = {
  material: ['albedo', 'metallic', 'roughness'],
  light: ['lightIntensity', 'lightAzimuth', 'lightElevation', 'exposure', 'toneMapping'],
  picture: ['compare', 'overlay'],
};

export const PLAYGROUND_GROUP_LABELS: Readonly<Record<string, string>> = {
  material: 'Material',
  light: 'Light and exposure',
  picture: 'Picture',
};

export const PLAYGROUND_DEFAULT_CONTROLS = ['material', 'light', 'picture'] as const;
