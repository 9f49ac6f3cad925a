/**
 * The BRDF as a lesson shows it, TS twin of shaders/lesson/{terms,mistakes,shading}.glsl: the
 * reference's steps (evaluateTermsWith, ./evaluateBrdf.ts) with the lesson's term switches
 * (a term off becomes its neutral factor: D, G, F -> 1, F also leaving the diffuse weight
 * 1 - F = 1; a lobe off -> 0), its mistakes (the formula each names) and the GPU precision's
 * roughness floor. With every switch at its default this is evaluateTerms exactly. A read-out
 * of a widget's picture (the material widget's pick) evaluates this, so it describes the picture.
 */
import type { Material, Model } from './models';
import type { Vec3 } from './vec3';
import { clamp } from './vec3';
import { MIN_ROUGHNESS, MIN_ROUGHNESS_MEDIUMP } from './constants';
import { REFERENCE_STEPS, evaluateTermsWith, type BrdfTerms, type TermSteps } from './evaluateBrdf';
import { alphaFromRoughness } from './roughness';

export interface LessonSwitches {
  termD: boolean;
  termG: boolean;
  termF: boolean;
  termDiffuse: boolean;
  termSpecular: boolean;
  /** Mistake: the perceptual roughness used as alpha. */
  mistakeLinearRoughness: boolean;
  /** Mistake: F = F0 at every angle. */
  mistakeNoFresnel: boolean;
  /** Mistake: dielectrics given F0 = 0 (F0 = albedo metallic). */
  mistakeZeroF0: boolean;
  /** The GPU precision the picture is drawn at (its roughness floor, precision.glsl). */
  precision: 'highp' | 'mediump';
}

export const REFERENCE_SWITCHES: Readonly<LessonSwitches> = {
  termD: true,
  termG: true,
  termF: true,
  termDiffuse: true,
  termSpecular: true,
  mistakeLinearRoughness: false,
  mistakeNoFresnel: false,
  mistakeZeroF0: false,
  precision: 'highp',
};

/** The roughness floor of a precision (MIN_ROUGHNESS_FOR_PRECISION in precision.glsl). */
export function roughnessFloor(precision: LessonSwitches['precision']): number {
  return precision === 'mediump' ? MIN_ROUGHNESS_MEDIUMP : MIN_ROUGHNESS;
}

const ONE: Vec3 = [1, 1, 1];
const ZERO: Vec3 = [0, 0, 0];

/** The steps a set of switches picks (the dispatch blocks of mistakes.glsl and terms.glsl). */
export function lessonSteps(s: LessonSwitches): TermSteps {
  const floor = roughnessFloor(s.precision);
  return {
    alpha: s.mistakeLinearRoughness ? (r) => Math.max(r, floor) : (r) => alphaFromRoughness(r, floor),
    F0: s.mistakeZeroF0
      ? (m: Material): Vec3 => {
          const metallic = clamp(m.metallic, 0, 1);
          return [m.albedo[0] * metallic, m.albedo[1] * metallic, m.albedo[2] * metallic];
        }
      : REFERENCE_STEPS.F0,
    fresnel: s.mistakeNoFresnel ? (_model, _VdotH, F0) => F0 : REFERENCE_STEPS.fresnel,
    terms: (t: BrdfTerms): Vec3 => {
      let diffuseF = t.F;
      if (!s.termD) t.D = 1;
      if (!s.termG) {
        t.G = 1;
        t.V = 1 / (4 * t.NdotV * t.NdotL); // V_neutral: G = 1 in V = G / (4 n.v n.l)
      }
      if (!s.termF) {
        t.F = ONE;
        diffuseF = ZERO;
      }
      return diffuseF;
    },
    lobes: (t: BrdfTerms): void => {
      if (!s.termSpecular) t.specular = ZERO;
      if (!s.termDiffuse) t.diffuse = ZERO;
    },
  };
}

/** evaluateLessonTerms of shaders/lesson/shading.glsl: the terms as the lesson's picture computes them. */
export function evaluateLessonTerms(m: Material, n: Vec3, v: Vec3, l: Vec3, model: Model | undefined, switches: LessonSwitches): BrdfTerms | null {
  return evaluateTermsWith(m, n, v, l, model, lessonSteps(switches));
}
