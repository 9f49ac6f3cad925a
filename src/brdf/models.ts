import type { Vec3 } from './vec3';

/** Linear-RGB albedo; `roughness` is perceptual (what sliders show), alpha = roughness^2. */
export interface Material {
  albedo: Vec3;
  metallic: number;
  roughness: number;
}

export type GeometryModel = 'schlick-ggx' | 'smith-separable' | 'smith-height-correlated';
export type FresnelModel = 'schlick' | 'exact';
export type DiffuseModel = 'lambert' | 'burley';

/** Which formula each term uses. Every field is optional; the defaults are the seed model. */
export interface Model {
  /** default 'schlick-ggx' with k = alpha / 2 */
  geometry?: GeometryModel;
  /** default 'schlick'; 'exact' derives eta from F0 */
  fresnel?: FresnelModel;
  /** default 'lambert' */
  diffuse?: DiffuseModel;
  /** Kulla-Conty multiple-scattering energy compensation, default false */
  multiScatter?: boolean;
}

export type ResolvedModel = Required<Model>;

export const GEOMETRY_MODELS: readonly GeometryModel[] = ['schlick-ggx', 'smith-separable', 'smith-height-correlated'];
export const FRESNEL_MODELS: readonly FresnelModel[] = ['schlick', 'exact'];
export const DIFFUSE_MODELS: readonly DiffuseModel[] = ['lambert', 'burley'];

/** The seed model: GGX D, Schlick-GGX G (k = alpha/2), Schlick F, Lambert diffuse, single scatter. */
export const DEFAULT_MODEL: ResolvedModel = Object.freeze({
  geometry: 'schlick-ggx',
  fresnel: 'schlick',
  diffuse: 'lambert',
  multiScatter: false,
});

/** Fill in the defaults; refuse names that are not models (a typo must not silently fall back). */
export function resolveModel(model: Model = {}): ResolvedModel {
  const resolved: ResolvedModel = { ...DEFAULT_MODEL, ...stripUndefined(model) };
  if (!GEOMETRY_MODELS.includes(resolved.geometry)) throw new RangeError(`unknown geometry model "${resolved.geometry}"`);
  if (!FRESNEL_MODELS.includes(resolved.fresnel)) throw new RangeError(`unknown Fresnel model "${resolved.fresnel}"`);
  if (!DIFFUSE_MODELS.includes(resolved.diffuse)) throw new RangeError(`unknown diffuse model "${resolved.diffuse}"`);
  resolved.multiScatter = Boolean(resolved.multiScatter);
  return resolved;
}

function stripUndefined(model: Model): Model {
  return Object.fromEntries(Object.entries(model).filter(([, value]) => value !== undefined)) as Model;
}

/** Every combination of the models, for tests and variant enumeration. */
export function allModels(): ResolvedModel[] {
  const out: ResolvedModel[] = [];
  for (const geometry of GEOMETRY_MODELS)
    for (const fresnel of FRESNEL_MODELS)
      for (const diffuse of DIFFUSE_MODELS) for (const multiScatter of [false, true]) out.push({ geometry, fresnel, diffuse, multiScatter });
  return out;
}
