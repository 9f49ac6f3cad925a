/**
 * Shader variants: the discrete choices of a material (which model, which terms, which debug
 * view, which lesson mistake) as one flat object, mapped to a GLSL define set and a cache key.
 * Every field, its values, default and define come from one table, VARIANT_TABLE in
 * src/state/material.ts; nothing here names a field. Continuous values (albedo, roughness,
 * metallic, lights, exposure) are uniforms and never part of a variant, so a slider never
 * compiles a program.
 *
 * GLSL sees each choice as `#define NAME SYMBOL` (BRDF_GEOMETRY GEOMETRY_SMITH_HEIGHT_CORRELATED)
 * with the symbols of VARIANT_VOCABULARY_DEFINES, which the loader writes into every shader, so
 * shaders test `#if BRDF_GEOMETRY == GEOMETRY_SCHLICK_GGX` and the cache key stays readable.
 */
import type { Model, ResolvedModel } from '../../brdf/index';
import { resolveModel } from '../../brdf/index';
import { glslSymbol } from '../core/glslLiterals';
import type { MaterialParams, VariantParamName, VariantRow } from '../../state/material';
import { VARIANT_TABLE } from '../../state/material';

/** A material's variant: the table's parameters, with their schema types. */
export type MaterialVariant = Pick<MaterialParams, VariantParamName>;

export type DebugView = MaterialVariant['view'];
export type TermName = Exclude<DebugView, 'none'>;
export type Shading = MaterialVariant['shading'];
export type VariantPrecision = MaterialVariant['precision'];
export type NormalMapMode = MaterialVariant['normalMap'];
export type Surface = MaterialVariant['surface'];

type Row = VariantRow & { readonly param: { readonly name: VariantParamName } };
/** The rows in table order. */
export const VARIANT_ROWS: readonly Row[] = Object.values(VARIANT_TABLE) as readonly Row[];

/** The values a row's parameter takes, in id order (options of an enum, false/true of a flag). */
export function rowValues(row: VariantRow): readonly (string | boolean)[] {
  return row.kind === 'flag' ? [false, true] : row.param.options.map((o) => o.value);
}

const enumValues = <K extends VariantParamName>(name: K) => rowValues(VARIANT_TABLE[name]) as readonly MaterialVariant[K][];
export const DEBUG_VIEWS: readonly DebugView[] = enumValues('view');
export const TERM_NAMES: readonly TermName[] = DEBUG_VIEWS.filter((v): v is TermName => v !== 'none');
export const SHADINGS: readonly Shading[] = enumValues('shading');
export const PRECISIONS: readonly VariantPrecision[] = enumValues('precision');
export const NORMAL_MAP_MODES: readonly NormalMapMode[] = enumValues('normalMap');
export const SURFACES: readonly Surface[] = enumValues('surface');

/** The reference material: every parameter at its schema default (the TS DEFAULT_MODEL, every term on, no view, no mistake). */
export const DEFAULT_VARIANT: Readonly<MaterialVariant> = Object.freeze(
  Object.fromEntries(VARIANT_ROWS.map((row) => [row.param.name, row.param.default])) as unknown as MaterialVariant,
);

/** 'smith-height-correlated' of BRDF_GEOMETRY -> GEOMETRY_SMITH_HEIGHT_CORRELATED. */
const enumSymbol = (row: Extract<VariantRow, { kind: 'enum' }>, value: string): string => `${row.symbols}_${glslSymbol(value)}`;

/** `#define GEOMETRY_SCHLICK_GGX 0` ...: the symbols a variant define can take, in every shader. */
export const VARIANT_VOCABULARY_DEFINES: Readonly<Record<string, string>> = Object.freeze(
  Object.fromEntries(VARIANT_ROWS.flatMap((row) => (row.kind === 'enum' ? row.param.options.map((o, id) => [enumSymbol(row, o.value), String(id)]) : []))),
);

/** Throw a RangeError naming the field if the object is not a valid variant (it may come from HTML). */
export function validateVariant(v: MaterialVariant): MaterialVariant {
  if (typeof v !== 'object' || v === null) throw new RangeError('variant: expected an object');
  for (const row of VARIANT_ROWS) {
    const name = row.param.name;
    const value: unknown = v[name];
    if (row.kind === 'flag') {
      if (typeof value !== 'boolean') throw new RangeError(`variant.${name}: expected a boolean, got ${JSON.stringify(value)}`);
    } else if (!rowValues(row).includes(value as string)) {
      throw new RangeError(`variant.${name}: "${String(value)}" is not one of ${rowValues(row).join(', ')}`);
    }
  }
  return v;
}

/**
 * The define set of a variant (every define always present, so equal variants give equal sets).
 * Precision is not a define but the stage's `precision` statement: see variantBuildOptions.
 */
export function variantDefines(v: MaterialVariant): Record<string, string> {
  validateVariant(v);
  const out: Record<string, string> = {};
  for (const row of VARIANT_ROWS) {
    const value = v[row.param.name];
    if (row.kind === 'enum') out[row.define] = enumSymbol(row, value as string);
    else if (row.kind === 'flag') out[row.define] = value ? '1' : '0';
  }
  return out;
}

/** What the loader needs for the fragment stage of a variant. */
export function variantBuildOptions(v: MaterialVariant): { defines: Record<string, string>; precision: VariantPrecision } {
  return { defines: variantDefines(v), precision: v.precision };
}

/** A canonical string for a variant: equal variants give equal keys, different ones different keys. */
export function variantKey(v: MaterialVariant): string {
  const defines = variantDefines(v);
  const parts = Object.keys(defines)
    .sort()
    .map((name) => `${name}=${defines[name]}`);
  return `${parts.join(';')};precision=${v.precision}`;
}

/** The variant fields of any object that has them (a widget's parameters), nothing else. */
export function pickVariant(values: MaterialVariant): MaterialVariant {
  return Object.fromEntries(VARIANT_ROWS.map((row) => [row.param.name, values[row.param.name]])) as unknown as MaterialVariant;
}

/** A mutable copy. */
export function cloneVariant(v: MaterialVariant): MaterialVariant {
  return { ...v };
}

/** A variant from a partial one, defaults filled in (for fields missing or undefined). */
export function makeVariant(partial: Partial<MaterialVariant> = {}): MaterialVariant {
  const given = Object.entries(partial).filter(([, value]) => value !== undefined);
  return validateVariant({ ...DEFAULT_VARIANT, ...Object.fromEntries(given) });
}

/** DEFAULT_VARIANT (or `base`) with the model fields of a TS Model: the variant the probe tests. */
export function variantFromModel(model?: Model, base: MaterialVariant = DEFAULT_VARIANT): MaterialVariant {
  const m = resolveModel(model);
  return { ...base, geometry: m.geometry, fresnel: m.fresnel, diffuse: m.diffuse, multiScatter: m.multiScatter };
}

/** The TS Model a variant evaluates (its terms, mistakes and views aside). */
export function variantModel(v: MaterialVariant): ResolvedModel {
  return { geometry: v.geometry, fresnel: v.fresnel, diffuse: v.diffuse, multiScatter: v.multiScatter };
}
