/**
 * The parameters of <pbr-furnace>: a schema (src/state/schema.ts) for the single values, and two
 * number lists (roughness, metallic) checked element by element against their own NumberParam,
 * so that a list is clamped or refused with a message exactly as a single value would be.
 */
import { GEOMETRY_MODELS, type GeometryModel } from '../brdf/index';
import type { BooleanParam, Checked, ColorParam, EnumParam, NumberParam, Schema, Values } from '../state/schema';
import { check } from '../state/schema';
import { FURNACE_MAX_COLUMNS, FURNACE_MAX_ROWS } from './furnace-layout';

const GEOMETRY_LABELS: Readonly<Record<GeometryModel, string>> = {
  'schlick-ggx': 'Schlick-GGX',
  'smith-separable': 'Smith, separable',
  'smith-height-correlated': 'Smith, height-correlated',
};

export const FURNACE_SCHEMA = {
  albedo: { type: 'color', name: 'albedo', attribute: 'albedo', label: 'Albedo', unit: '', default: '#ffffff',
    help: 'Base colour of every sphere (sRGB); white metal reflects everything it does not lose.' } satisfies ColorParam,
  geometry: { type: 'enum', name: 'geometry', attribute: 'geometry', label: 'Geometry term G', unit: '', default: 'schlick-ggx',
    options: GEOMETRY_MODELS.map((g) => ({ value: g, label: GEOMETRY_LABELS[g] })) } satisfies EnumParam<GeometryModel>,
  multiScatter: { type: 'boolean', name: 'multiScatter', attribute: 'multi-scatter', label: 'Multiple-scattering compensation', unit: '',
    default: false, help: 'Kulla and Conty 2017: adds back the energy single scattering loses.' } satisfies BooleanParam,
  view: { type: 'enum', name: 'view', attribute: 'view', label: 'View', unit: '', default: 'image',
    options: [{ value: 'image', label: 'Image' }, { value: 'heat-map', label: 'Heat map of |1 − L|' }] } satisfies EnumParam<'image' | 'heat-map'>,
  samples: { type: 'number', name: 'samples', attribute: 'samples', label: 'Ground-truth samples per pixel', unit: '',
    default: 1024, min: 16, max: 16384, step: 16, digits: 0, integer: true,
    help: 'Sample pairs (one specular, one cosine-weighted) per pixel before the ground truth stops refining.' } satisfies NumberParam,
  resolution: { type: 'number', name: 'resolution', attribute: 'resolution', label: 'Pixels across a sphere', unit: 'px',
    default: 49, min: 9, max: 161, step: 2, digits: 0, integer: true,
    help: 'Size of each sphere in the float images that are integrated and read back (odd sizes keep a centre pixel).' } satisfies NumberParam,
} as const satisfies Schema;

export type FurnaceSchema = typeof FURNACE_SCHEMA;
export type FurnaceScalars = Values<FurnaceSchema>;
export type FurnaceScalarName = keyof FurnaceSchema;

export interface ListSpec {
  /** Attribute and property (both the same single word). */
  name: 'roughness' | 'metallic';
  label: string;
  element: NumberParam;
  maxCount: number;
  default: readonly number[];
}

export const FURNACE_LISTS: Readonly<Record<'roughness' | 'metallic', ListSpec>> = {
  roughness: {
    name: 'roughness', label: 'Roughness values', maxCount: FURNACE_MAX_COLUMNS, default: [0.05, 0.25, 0.5, 0.75, 1],
    element: { type: 'number', name: 'roughness', attribute: 'roughness', label: 'Roughness', unit: '', default: 0.5, min: 0, max: 1, step: 0.01, digits: 2 },
  },
  metallic: {
    name: 'metallic', label: 'Metallic values', maxCount: FURNACE_MAX_ROWS, default: [1],
    element: { type: 'number', name: 'metallic', attribute: 'metallic', label: 'Metallic', unit: '', default: 1, min: 0, max: 1, step: 0.01, digits: 2 },
  },
};

/**
 * Check a list input: a string of numbers separated by spaces or commas, or an array. Each
 * element is clamped like a single value; a list longer than maxCount keeps its first maxCount;
 * an empty list or one with an unreadable element is refused (the previous list stays).
 */
export function checkList(spec: ListSpec, raw: unknown, previous: readonly number[]): Checked<number[]> {
  const kept = previous.join(' ');
  const tokens = Array.isArray(raw) ? raw : typeof raw === 'string' ? raw.split(/[\s,]+/).filter(Boolean) : null;
  if (!tokens || tokens.length === 0)
    return { ok: false, message: `${spec.name}=${JSON.stringify(raw ?? '')} is not a list of numbers like "0.25 0.5 1"; kept "${kept}".` };
  const values: number[] = [];
  const notes: string[] = [];
  for (const token of tokens) {
    const r = check(spec.element, token, spec.element.default);
    if (!r.ok) return { ok: false, message: `${spec.name}: ${JSON.stringify(token)} is not a number; kept "${kept}".` };
    if (r.message) notes.push(`${token} clamped to ${r.value}`);
    values.push(r.value);
  }
  let message = notes.length ? `${spec.name}: outside [${spec.element.min}, ${spec.element.max}]: ${notes.join(', ')}.` : undefined;
  if (values.length > spec.maxCount) {
    const extra = `${spec.name}: at most ${spec.maxCount} values; kept the first ${spec.maxCount}.`;
    message = message ? `${message} ${extra}` : extra;
    values.length = spec.maxCount;
  }
  return message ? { ok: true, value: values, message } : { ok: true, value: values };
}
