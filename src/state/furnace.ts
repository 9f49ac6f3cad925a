/**
 * The parameters of <pbr-furnace> (src/state/schema.ts): single values, and two number lists
 * (roughness: the columns, metallic: the rows), each element checked as a single value would be.
 */
import { GEOMETRY_MODELS, type GeometryModel } from '../brdf/index';
import type { BooleanParam, ColorParam, EnumParam, ListParam, NumberParam, Schema, Values } from './schema';
import { FURNACE_MAX_COLUMNS, FURNACE_MAX_ROWS } from '../gl/furnace/layout';

const GEOMETRY_LABELS: Readonly<Record<GeometryModel, string>> = {
  'schlick-ggx': 'Schlick-GGX',
  'smith-separable': 'Smith, separable',
  'smith-height-correlated': 'Smith, height-correlated',
};

export const FURNACE_SCHEMA = {
  roughness: {
    type: 'list',
    name: 'roughness',
    attribute: 'roughness',
    label: 'Roughness values',
    unit: '',
    default: [0.05, 0.25, 0.5, 0.75, 1],
    maxCount: FURNACE_MAX_COLUMNS,
    element: { type: 'number', name: 'roughness', attribute: 'roughness', label: 'Roughness', unit: '', default: 0.5, min: 0, max: 1, step: 0.01, digits: 2 },
  } satisfies ListParam,
  metallic: {
    type: 'list',
    name: 'metallic',
    attribute: 'metallic',
    label: 'Metallic values',
    unit: '',
    default: [1],
    maxCount: FURNACE_MAX_ROWS,
    element: { type: 'number', name: 'metallic', attribute: 'metallic', label: 'Metallic', unit: '', default: 1, min: 0, max: 1, step: 0.01, digits: 2 },
  } satisfies ListParam,
  albedo: {
    type: 'color',
    name: 'albedo',
    attribute: 'albedo',
    label: 'Albedo',
    unit: '',
    default: '#ffffff',
    help: 'Base colour of every sphere (sRGB); white metal reflects everything it does not lose.',
  } satisfies ColorParam,
  geometry: {
    type: 'enum',
    name: 'geometry',
    attribute: 'geometry',
    label: 'Geometry term G',
    unit: '',
    default: 'schlick-ggx',
    options: GEOMETRY_MODELS.map((g) => ({ value: g, label: GEOMETRY_LABELS[g] })),
  } satisfies EnumParam<GeometryModel>,
  multiScatter: {
    type: 'boolean',
    name: 'multiScatter',
    attribute: 'multi-scatter',
    label: 'Multiple-scattering compensation',
    unit: '',
    default: false,
    help: 'Kulla and Conty 2017: adds back the energy single scattering loses.',
  } satisfies BooleanParam,
  view: {
    type: 'enum',
    name: 'view',
    attribute: 'view',
    label: 'View',
    unit: '',
    default: 'image',
    options: [
      { value: 'image', label: 'Image' },
      { value: 'heat-map', label: 'Heat map of |1 − L|' },
    ],
  } satisfies EnumParam<'image' | 'heat-map'>,
  samples: {
    type: 'number',
    name: 'samples',
    attribute: 'samples',
    label: 'Ground-truth samples per pixel',
    unit: '',
    default: 1024,
    min: 16,
    max: 16384,
    step: 16,
    digits: 0,
    integer: true,
    help: 'Sample pairs (one specular, one cosine-weighted) per pixel before the ground truth stops refining.',
  } satisfies NumberParam,
  resolution: {
    type: 'number',
    name: 'resolution',
    attribute: 'resolution',
    label: 'Pixels across a sphere',
    unit: 'px',
    default: 49,
    min: 9,
    max: 161,
    step: 2,
    digits: 0,
    integer: true,
    help: 'Size of each sphere in the float images that are integrated and read back (odd sizes keep a centre pixel).',
  } satisfies NumberParam,
} as const satisfies Schema;

export type FurnaceSchema = typeof FURNACE_SCHEMA;
export type FurnaceScalars = Values<FurnaceSchema>;
export type FurnaceScalarName = keyof FurnaceSchema;
