/**
 * The parameters of <pbr-lobe> as a src/state schema (one description per parameter:
 * attribute, label, range, default), plus the parser of the lobe's composite
 * `compare` attribute. Pure, so it is unit-tested in Node. The model pickers reuse
 * <pbr-material>'s entries, so the same attribute reads the same way on every widget.
 */
import { DIFFUSE_MODELS, FRESNEL_MODELS, GEOMETRY_MODELS, type Model } from '../brdf';
import { MATERIAL_SCHEMA } from './material';
import type { EnumParam, NumberParam, Schema, Values } from './schema';
import { quoted } from '../format';
import type { LobeShading } from '../plots/lobe';

const num = (p: Omit<NumberParam, 'type'>): NumberParam => ({ type: 'number', ...p });
function choice<const T extends string>(p: Omit<EnumParam<T>, 'type'>): EnumParam<T> {
  return { type: 'enum', ...p };
}

/** Largest view angle the lobe takes: at 90 deg n.v = 0 and the BRDF is zero by definition. */
export const MAX_VIEW_ANGLE_DEG = 89;

export const LOBE_SCHEMA = {
  albedo: MATERIAL_SCHEMA.albedo,
  metallic: MATERIAL_SCHEMA.metallic,
  roughness: MATERIAL_SCHEMA.roughness,
  theta: num({
    name: 'theta',
    attribute: 'theta',
    label: 'View angle θv',
    unit: '°',
    default: 45,
    min: 0,
    max: MAX_VIEW_ANGLE_DEG,
    step: 1,
    digits: 1,
    help: 'Angle between the normal and the direction to the viewer, in the plane of incidence.',
  }),
  phi: num({
    name: 'phi',
    attribute: 'phi',
    label: 'Slice φ',
    unit: '°',
    default: 0,
    min: 0,
    max: 90,
    step: 1,
    digits: 0,
    help: 'Azimuth of the plotted plane from the plane of incidence (0: the plane of incidence).',
  }),
  shading: MATERIAL_SCHEMA.shading,
  geometry: MATERIAL_SCHEMA.geometry,
  fresnel: MATERIAL_SCHEMA.fresnel,
  diffuse: MATERIAL_SCHEMA.diffuse,
  multiScatter: MATERIAL_SCHEMA.multiScatter,
  quantity: choice({
    name: 'quantity',
    attribute: 'quantity',
    label: 'Plot',
    unit: '',
    default: 'fr-cos',
    options: [
      { value: 'fr-cos', label: 'f_r cos θl' },
      { value: 'fr', label: 'f_r alone' },
    ],
  }),
  scale: choice({
    name: 'scale',
    attribute: 'scale',
    label: 'Radial scale',
    unit: '',
    default: 'linear',
    options: [
      { value: 'linear', label: 'Linear' },
      { value: 'log', label: 'Logarithmic' },
    ],
  }),
  channel: choice({
    name: 'channel',
    attribute: 'channel',
    label: 'Channel',
    unit: '',
    default: 'luminance',
    options: [
      { value: 'luminance', label: 'Luminance (Rec. 709)' },
      { value: 'r', label: 'Red' },
      { value: 'g', label: 'Green' },
      { value: 'b', label: 'Blue' },
    ],
  }),
} as const satisfies Schema;

export type LobeSchema = typeof LOBE_SCHEMA;
export type LobeValues = Values<LobeSchema>;

export const SHADINGS: readonly LobeShading[] = ['cook-torrance', 'blinn-phong'];

/** What a `compare` attribute asks for: overrides of the main model, and the shading. */
export interface CompareSpec {
  shading: LobeShading | null;
  model: Model;
}

export interface ParsedCompare {
  value: CompareSpec | null;
  /** why (part of) the attribute was not used, or null */
  message: string | null;
}

const COMPARE_KEYS: Record<string, readonly string[]> = {
  geometry: GEOMETRY_MODELS,
  fresnel: FRESNEL_MODELS,
  diffuse: DIFFUSE_MODELS,
  'multi-scatter': ['true', 'false'],
  shading: SHADINGS,
};

/**
 * `compare="geometry:smith-height-correlated fresnel:exact"`: space- or comma-separated key:value
 * pairs (keys geometry, fresnel, diffuse, multi-scatter, shading) applied over the main model.
 * Empty or missing: no comparison. A bad pair is dropped with a message; the others still apply.
 */
export function parseCompare(raw: string | null): ParsedCompare {
  if (raw === null || raw.trim() === '') return { value: null, message: null };
  const spec: CompareSpec = { shading: null, model: {} };
  const bad: string[] = [];
  for (const pair of raw.trim().split(/[\s,]+/)) {
    const [key, value, ...rest] = pair.split(':');
    const allowed = key !== undefined ? COMPARE_KEYS[key] : undefined;
    if (!allowed || value === undefined || rest.length > 0 || !allowed.includes(value)) {
      bad.push(pair);
      continue;
    }
    if (key === 'geometry') spec.model.geometry = value as Model['geometry'];
    else if (key === 'fresnel') spec.model.fresnel = value as Model['fresnel'];
    else if (key === 'diffuse') spec.model.diffuse = value as Model['diffuse'];
    else if (key === 'multi-scatter') spec.model.multiScatter = value === 'true';
    else spec.shading = value as LobeShading;
  }
  const empty = spec.shading === null && Object.keys(spec.model).length === 0;
  const message = bad.length ? `compare: ignored ${bad.map(quoted).join(', ')} (use key:value pairs with keys ${Object.keys(COMPARE_KEYS).join(', ')}).` : null;
  return { value: empty ? null : spec, message };
}

/** The compare attribute text of a spec (for the preset picker). */
export function formatCompare(spec: CompareSpec | null): string {
  if (!spec) return '';
  const parts: string[] = [];
  if (spec.shading) parts.push(`shading:${spec.shading}`);
  if (spec.model.geometry) parts.push(`geometry:${spec.model.geometry}`);
  if (spec.model.fresnel) parts.push(`fresnel:${spec.model.fresnel}`);
  if (spec.model.diffuse) parts.push(`diffuse:${spec.model.diffuse}`);
  if (spec.model.multiScatter !== undefined) parts.push(`multi-scatter:${spec.model.multiScatter}`);
  return parts.join(' ');
}
