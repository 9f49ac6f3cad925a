/**
 * Shader variants: the discrete choices of a material (which model, which terms, which debug
 * view, which lesson mistake) as one typed object, mapped to a GLSL define set and a cache key.
 * Continuous values (albedo, roughness, metallic, lights, exposure) are uniforms and never part
 * of a variant, so a slider never compiles a program.
 *
 * GLSL sees each choice as `#define NAME SYMBOL` (BRDF_GEOMETRY GEOMETRY_SMITH_HEIGHT_CORRELATED)
 * with the symbols from VARIANT_VOCABULARY_DEFINES, which the loader writes into every shader,
 * so shaders test `#if BRDF_GEOMETRY == GEOMETRY_SCHLICK_GGX` and the cache key stays readable.
 */
import type { GeometryModel, Model, ResolvedModel } from '../../brdf/index';
import { DEFAULT_MODEL, DIFFUSE_MODELS, FRESNEL_MODELS, GEOMETRY_MODELS, resolveModel } from '../../brdf/index';

export type TermName = 'D' | 'G' | 'F' | 'diffuse' | 'specular';
export type DebugView = 'none' | TermName;
export type Shading = 'cook-torrance' | 'blinn-phong';
export type VariantPrecision = 'highp' | 'mediump';
export type NormalMapMode = 'none' | 'tangent' | 'wrong-space';
export type Surface = 'sphere' | 'plane';

export interface MaterialVariant {
  geometry: GeometryModel;
  fresnel: 'schlick' | 'exact';
  diffuse: 'lambert' | 'burley';
  multiScatter: boolean;
  /** A term switched off becomes its neutral factor: D, G, F -> 1; diffuse, specular -> 0. */
  terms: { D: boolean; G: boolean; F: boolean; diffuse: boolean; specular: boolean };
  /** Show one term alone (see shaders/material.frag for what each view displays). */
  debugView: DebugView;
  /** Cook-Torrance (the reference) or the legacy Blinn-Phong highlight (lessons 2 and 8). */
  shading: Shading;
  precision: VariantPrecision;
  /** Lesson 9/10 mistakes, each off in the reference. */
  mistakes: { linearRoughness: boolean; noFresnel: boolean; zeroF0: boolean; bakedLighting: boolean; normalMap: NormalMapMode };
  surface: Surface;
}

export const TERM_NAMES: readonly TermName[] = ['D', 'G', 'F', 'diffuse', 'specular'];
export const DEBUG_VIEWS: readonly DebugView[] = ['none', 'D', 'G', 'F', 'diffuse', 'specular'];
export const SHADINGS: readonly Shading[] = ['cook-torrance', 'blinn-phong'];
export const PRECISIONS: readonly VariantPrecision[] = ['highp', 'mediump'];
export const NORMAL_MAP_MODES: readonly NormalMapMode[] = ['none', 'tangent', 'wrong-space'];
export const SURFACES: readonly Surface[] = ['sphere', 'plane'];

/** The reference material: the TS DEFAULT_MODEL, every term on, no debug view, no mistake. */
export const DEFAULT_VARIANT: MaterialVariant = deepFreeze({
  geometry: DEFAULT_MODEL.geometry,
  fresnel: DEFAULT_MODEL.fresnel,
  diffuse: DEFAULT_MODEL.diffuse,
  multiScatter: DEFAULT_MODEL.multiScatter,
  terms: { D: true, G: true, F: true, diffuse: true, specular: true },
  debugView: 'none',
  shading: 'cook-torrance',
  precision: 'highp',
  mistakes: { linearRoughness: false, noFresnel: false, zeroF0: false, bakedLighting: false, normalMap: 'none' },
  surface: 'sphere',
});

/** Upper-snake symbol of a value: 'smith-height-correlated' -> 'SMITH_HEIGHT_CORRELATED'. */
function symbol(value: string): string {
  return value.toUpperCase().replace(/[^A-Z0-9]+/g, '_');
}

/** Each enumerated choice: define name, symbol prefix, the values in id order. */
const ENUMS = {
  BRDF_GEOMETRY: { prefix: 'GEOMETRY', values: GEOMETRY_MODELS },
  BRDF_FRESNEL: { prefix: 'FRESNEL', values: FRESNEL_MODELS },
  BRDF_DIFFUSE: { prefix: 'DIFFUSE', values: DIFFUSE_MODELS },
  DEBUG_VIEW: { prefix: 'DEBUG', values: DEBUG_VIEWS },
  SHADING: { prefix: 'SHADING', values: SHADINGS },
  NORMAL_MAP: { prefix: 'NORMAL_MAP', values: NORMAL_MAP_MODES },
  SURFACE: { prefix: 'SURFACE', values: SURFACES },
} as const satisfies Record<string, { prefix: string; values: readonly string[] }>;
type EnumDefine = keyof typeof ENUMS;

function enumSymbol(define: EnumDefine, value: string): string {
  return `${ENUMS[define].prefix}_${symbol(value)}`;
}

/** `#define GEOMETRY_SCHLICK_GGX 0` ...: the symbols a variant define can take, in every shader. */
export const VARIANT_VOCABULARY_DEFINES: Readonly<Record<string, string>> = Object.freeze(
  Object.fromEntries(
    (Object.keys(ENUMS) as EnumDefine[]).flatMap((define) => ENUMS[define].values.map((value, id) => [enumSymbol(define, value), String(id)])),
  ),
);

const flag = (b: boolean): string => (b ? '1' : '0');

function checkEnum<T extends string>(path: string, value: T, allowed: readonly T[]): void {
  if (!allowed.includes(value)) throw new RangeError(`variant.${path}: "${String(value)}" is not one of ${allowed.join(', ')}`);
}
function checkBool(path: string, value: unknown): void {
  if (typeof value !== 'boolean') throw new RangeError(`variant.${path}: expected a boolean, got ${JSON.stringify(value)}`);
}

/** Throw a RangeError naming the field if the object is not a valid variant (it may come from HTML). */
export function validateVariant(v: MaterialVariant): MaterialVariant {
  checkEnum('geometry', v.geometry, GEOMETRY_MODELS);
  checkEnum('fresnel', v.fresnel, FRESNEL_MODELS);
  checkEnum('diffuse', v.diffuse, DIFFUSE_MODELS);
  checkBool('multiScatter', v.multiScatter);
  if (typeof v.terms !== 'object' || v.terms === null) throw new RangeError('variant.terms: missing');
  for (const t of TERM_NAMES) checkBool(`terms.${t}`, v.terms[t]);
  checkEnum('debugView', v.debugView, DEBUG_VIEWS);
  checkEnum('shading', v.shading, SHADINGS);
  checkEnum('precision', v.precision, PRECISIONS);
  if (typeof v.mistakes !== 'object' || v.mistakes === null) throw new RangeError('variant.mistakes: missing');
  checkBool('mistakes.linearRoughness', v.mistakes.linearRoughness);
  checkBool('mistakes.noFresnel', v.mistakes.noFresnel);
  checkBool('mistakes.zeroF0', v.mistakes.zeroF0);
  checkBool('mistakes.bakedLighting', v.mistakes.bakedLighting);
  checkEnum('mistakes.normalMap', v.mistakes.normalMap, NORMAL_MAP_MODES);
  checkEnum('surface', v.surface, SURFACES);
  return v;
}

/**
 * The define set of a variant (every define always present, so equal variants give equal sets).
 * Precision is not a define but the stage's `precision` statement: see variantBuildOptions.
 */
export function variantDefines(v: MaterialVariant): Record<string, string> {
  validateVariant(v);
  return {
    BRDF_GEOMETRY: enumSymbol('BRDF_GEOMETRY', v.geometry),
    BRDF_FRESNEL: enumSymbol('BRDF_FRESNEL', v.fresnel),
    BRDF_DIFFUSE: enumSymbol('BRDF_DIFFUSE', v.diffuse),
    BRDF_MULTI_SCATTER: flag(v.multiScatter),
    BRDF_TERM_D: flag(v.terms.D),
    BRDF_TERM_G: flag(v.terms.G),
    BRDF_TERM_F: flag(v.terms.F),
    BRDF_TERM_DIFFUSE: flag(v.terms.diffuse),
    BRDF_TERM_SPECULAR: flag(v.terms.specular),
    DEBUG_VIEW: enumSymbol('DEBUG_VIEW', v.debugView),
    SHADING: enumSymbol('SHADING', v.shading),
    MISTAKE_LINEAR_ROUGHNESS: flag(v.mistakes.linearRoughness),
    MISTAKE_NO_FRESNEL: flag(v.mistakes.noFresnel),
    MISTAKE_ZERO_F0: flag(v.mistakes.zeroF0),
    MISTAKE_BAKED_LIGHTING: flag(v.mistakes.bakedLighting),
    NORMAL_MAP: enumSymbol('NORMAL_MAP', v.mistakes.normalMap),
    SURFACE: enumSymbol('SURFACE', v.surface),
  };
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

/** DEFAULT_VARIANT (or `base`) with the model fields of a TS Model: the variant the probe tests. */
export function variantFromModel(model?: Model, base: MaterialVariant = DEFAULT_VARIANT): MaterialVariant {
  const m = resolveModel(model);
  return { ...cloneVariant(base), geometry: m.geometry, fresnel: m.fresnel, diffuse: m.diffuse, multiScatter: m.multiScatter };
}

/** The TS Model a variant evaluates (its terms, mistakes and views aside). */
export function variantModel(v: MaterialVariant): ResolvedModel {
  return { geometry: v.geometry, fresnel: v.fresnel, diffuse: v.diffuse, multiScatter: v.multiScatter };
}

/** A mutable deep copy. */
export function cloneVariant(v: MaterialVariant): MaterialVariant {
  return { ...v, terms: { ...v.terms }, mistakes: { ...v.mistakes } };
}

/** A variant from a partial one, defaults filled in (nested objects merged field by field). */
export function makeVariant(partial: Partial<Omit<MaterialVariant, 'terms' | 'mistakes'>> & { terms?: Partial<MaterialVariant['terms']>; mistakes?: Partial<MaterialVariant['mistakes']> } = {}): MaterialVariant {
  const v: MaterialVariant = {
    ...cloneVariant(DEFAULT_VARIANT),
    ...partial,
    terms: { ...DEFAULT_VARIANT.terms, ...partial.terms },
    mistakes: { ...DEFAULT_VARIANT.mistakes, ...partial.mistakes },
  };
  return validateVariant(v);
}

function deepFreeze<T extends object>(o: T): T {
  for (const value of Object.values(o)) if (typeof value === 'object' && value !== null) deepFreeze(value);
  return Object.freeze(o);
}
