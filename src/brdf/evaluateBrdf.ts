import type { Vec3 } from './vec3';
import { add, cross, dot, lengthSq, mix, normalize, scale, clamp } from './vec3';
import type { Material, Model, ResolvedModel } from './models';
import { resolveModel } from './models';
import { DIELECTRIC_F0, HALF_VECTOR_MIN_LENGTH_SQ } from './constants';
import { D_GGX } from './D_GGX';
import { G_BY_MODEL, V_BY_MODEL } from './geometry';
import { F_Schlick } from './F_Schlick';
import { F_Dielectric, etaFromF0 } from './F_Dielectric';
import { Fd_Lambert } from './Fd_Lambert';
import { Fd_Burley } from './Fd_Burley';
import { f_ms_KullaConty, F_ms_KullaConty } from './multiScatter';
import { energyTable, lookupEnergy, lookupEnergyLost } from './integrate/energy';
import { alphaFromRoughness } from './roughness';

/** f_r split into its diffuse and specular lobes (linear RGB, per steradian, no cosine). */
export interface BrdfValue {
  diffuse: Vec3;
  specular: Vec3;
}

/** Every intermediate of one evaluation: what a pixel pick or a lobe read-out shows. */
export interface BrdfTerms extends BrdfValue {
  n: Vec3;
  v: Vec3;
  l: Vec3;
  h: Vec3;
  NdotV: number;
  NdotL: number;
  NdotH: number;
  VdotH: number;
  alpha: number;
  F0: Vec3;
  D: number;
  G: number;
  /** G / (4 n.v n.l) */
  V: number;
  F: Vec3;
  /** the multiple-scattering lobe included in `specular` (zero without multiScatter) */
  multiScatter: Vec3;
}

const ZERO: Vec3 = [0, 0, 0];

/** F0 of the metal-roughness workflow: mix(0.04, albedo, metallic) (glTF 2.0, appendix B). */
export function specularF0(m: Material): Vec3 {
  const metallic = clamp(m.metallic, 0, 1);
  return [mix(DIELECTRIC_F0, m.albedo[0], metallic), mix(DIELECTRIC_F0, m.albedo[1], metallic), mix(DIELECTRIC_F0, m.albedo[2], metallic)];
}

function fresnel(model: ResolvedModel, VdotH: number, F0: Vec3): Vec3 {
  const f = (f0: number) => (model.fresnel === 'exact' ? F_Dielectric(VdotH, etaFromF0(f0)) : F_Schlick(VdotH, f0, 1));
  return [f(F0[0]), f(F0[1]), f(F0[2])];
}

/**
 * The steps of evaluateTerms that a lesson may replace (src/brdf/lesson.ts, the twin of
 * shaders/lesson/*.glsl): roughness to alpha, F0, Fresnel, then the terms and lobes as computed.
 */
export interface TermSteps {
  alpha(roughness: number): number;
  F0(m: Material): Vec3;
  fresnel(model: ResolvedModel, VdotH: number, F0: Vec3): Vec3;
  /** D, G, V and F of `t` after any switch; returns the F the diffuse weight 1 - F uses. */
  terms(t: BrdfTerms): Vec3;
  /** The lobes of `t` after any switch. */
  lobes(t: BrdfTerms): void;
}

/** The reference's own steps: evaluateTerms exactly. */
export const REFERENCE_STEPS: TermSteps = {
  alpha: (roughness) => alphaFromRoughness(roughness),
  F0: specularF0,
  fresnel,
  terms: (t) => t.F,
  lobes: () => {},
};

/**
 * Every term of the BRDF at one configuration, or null where f_r is zero by definition
 * (twin of evaluateTerms in shaders/brdf/evaluateBrdf.glsl, whose invalid terms say valid = false):
 * v or l at or below the horizon (n.v <= 0, n.l <= 0) or h undefined (l = -v).
 * Directions need not be unit length; zero-length ones give null.
 */
export function evaluateTerms(m: Material, nIn: Vec3, vIn: Vec3, lIn: Vec3, modelIn?: Model): BrdfTerms | null {
  return evaluateTermsWith(m, nIn, vIn, lIn, modelIn, REFERENCE_STEPS);
}

/** evaluateTerms with some steps replaced (the lessons' switches and mistakes, the GPU's precision). */
export function evaluateTermsWith(m: Material, nIn: Vec3, vIn: Vec3, lIn: Vec3, modelIn: Model | undefined, steps: TermSteps): BrdfTerms | null {
  const model = resolveModel(modelIn);
  const n = normalize(nIn);
  const v = normalize(vIn);
  const l = normalize(lIn);
  if (!n || !v || !l) return null;
  const NdotV = dot(n, v);
  const NdotL = dot(n, l);
  if (!(NdotV > 0) || !(NdotL > 0)) return null;
  const vl = add(v, l);
  if (lengthSq(vl) <= HALF_VECTOR_MIN_LENGTH_SQ) return null;
  const h = scale(vl, 1 / Math.sqrt(lengthSq(vl)));
  const NdotH = dot(n, h);
  const VdotH = Math.min(1, Math.max(0, dot(v, h)));
  const NxH2 = lengthSq(cross(n, h));

  const roughness = clamp(m.roughness, 0, 1);
  const alpha = steps.alpha(roughness);
  const metallic = clamp(m.metallic, 0, 1);
  const F0 = steps.F0(m);
  const t: BrdfTerms = {
    n,
    v,
    l,
    h,
    NdotV,
    NdotL,
    NdotH,
    VdotH,
    alpha,
    F0,
    D: D_GGX(NdotH, NxH2, alpha),
    G: G_BY_MODEL[model.geometry](NdotV, NdotL, alpha),
    V: V_BY_MODEL[model.geometry](NdotV, NdotL, alpha),
    F: steps.fresnel(model, VdotH, F0),
    multiScatter: ZERO,
    specular: ZERO,
    diffuse: ZERO,
  };
  const diffuseF = steps.terms(t);
  const { D, V, F } = t;
  const ms = model.multiScatter ? multiScatterLobe(model, F0, NdotV, NdotL, roughness) : ZERO;
  t.multiScatter = ms;
  t.specular = [D * V * F[0] + ms[0], D * V * F[1] + ms[1], D * V * F[2] + ms[2]];
  t.diffuse = diffuseLobe(model, m, diffuseF, metallic, NdotV, NdotL, dot(l, h), roughness);
  steps.lobes(t);
  return t;
}

function diffuseLobe(model: ResolvedModel, m: Material, F: Vec3, metallic: number, NdotV: number, NdotL: number, LdotH: number, roughness: number): Vec3 {
  const c = 1 - metallic;
  if (model.diffuse === 'burley') {
    const fd = Fd_Burley(NdotV, NdotL, LdotH, roughness) * c;
    return [m.albedo[0] * fd, m.albedo[1] * fd, m.albedo[2] * fd];
  }
  const fd = Fd_Lambert() * c;
  return [(1 - F[0]) * m.albedo[0] * fd, (1 - F[1]) * m.albedo[1] * fd, (1 - F[2]) * m.albedo[2] * fd];
}

/** The Kulla-Conty lobe f_ms F_ms, E and 1 - E_avg from the model's energy table (twin of multiScatterLobe, evaluateBrdf.glsl). */
function multiScatterLobe(model: ResolvedModel, F0: Vec3, NdotV: number, NdotL: number, roughness: number): Vec3 {
  const table = energyTable(model.geometry);
  const lost = lookupEnergyLost(table, roughness);
  const Eavg = 1 - lost;
  const base = f_ms_KullaConty(1 - lookupEnergy(table, NdotV, roughness), 1 - lookupEnergy(table, NdotL, roughness), lost);
  return [base * F_ms_KullaConty(F0[0], Eavg), base * F_ms_KullaConty(F0[1], Eavg), base * F_ms_KullaConty(F0[2], Eavg)];
}

/**
 * The BRDF f_r(v, l) of the metal-roughness model: diffuse and specular lobes, without the
 * cosine. v points to the viewer and l to the light. Zero below the horizon and for l = -v.
 */
export function evaluateBrdf(m: Material, n: Vec3, v: Vec3, l: Vec3, model?: Model): BrdfValue {
  const terms = evaluateTerms(m, n, v, l, model);
  return terms ? { diffuse: terms.diffuse, specular: terms.specular } : { diffuse: ZERO, specular: ZERO };
}
