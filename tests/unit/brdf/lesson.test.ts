/**
 * The lesson's BRDF (src/brdf/lesson.ts, twin of shaders/lesson/*.glsl): at the default switches
 * it is the reference bit for bit; each switch does what its lesson says, checked against the
 * reference's own terms at the same point (the same construction as tests/gpu/switches.spec.ts,
 * which holds the GLSL to it); the mediump floor is the picture's.
 */
import { describe, expect, test } from 'vitest';
import {
  D_GGX,
  F_Schlick,
  Fd_Lambert,
  MIN_ROUGHNESS,
  MIN_ROUGHNESS_MEDIUMP,
  REFERENCE_SWITCHES,
  allModels,
  evaluateLessonTerms,
  evaluateTerms,
  type BrdfTerms,
  type LessonSwitches,
  type Material,
  type Vec3,
} from '../../../src/brdf/index';

const unit = (a: Vec3): Vec3 => {
  const k = 1 / Math.hypot(...a);
  return [a[0] * k, a[1] * k, a[2] * k];
};
/** A fixed spread of configurations above the horizon: roughness 0 to 1, metal and dielectric. */
function cases(): { m: Material; n: Vec3; v: Vec3; l: Vec3 }[] {
  const out = [];
  for (const roughness of [0, 0.05, 0.3, 0.7, 1]) {
    for (const metallic of [0, 1]) {
      for (const [v, l] of [
        [
          [0.3, 0, 1],
          [-0.2, 0.4, 1],
        ],
        [
          [0.9, 0.1, 0.2],
          [-0.8, 0, 0.5],
        ],
        [
          [0, 0, 1],
          [0, 0, 1],
        ],
      ] as [Vec3, Vec3][]) {
        out.push({ m: { albedo: [0.8, 0.5, 0.2] as Vec3, metallic, roughness }, n: [0, 0, 1] as Vec3, v: unit(v), l: unit(l) });
      }
    }
  }
  return out;
}
const withSwitch = (s: Partial<LessonSwitches>): LessonSwitches => ({ ...REFERENCE_SWITCHES, ...s });
const map3 = (f: (c: number) => number): Vec3 => [f(0), f(1), f(2)];
const lambert = (m: Material, F: Vec3): Vec3 => map3((c) => (1 - F[c]!) * m.albedo[c]! * Fd_Lambert() * (1 - m.metallic));
/** Equal to 12 decimals: the same float64 operations, at most in another order. */
const close = (a: Vec3, b: Vec3) => {
  for (const [c, x] of a.entries()) expect(x).toBeCloseTo(b[c]!, 12);
};

describe('the lesson BRDF', () => {
  test('at the default switches it is evaluateTerms exactly, for every model', () => {
    for (const model of allModels()) {
      for (const { m, n, v, l } of cases()) expect(evaluateLessonTerms(m, n, v, l, model, REFERENCE_SWITCHES)).toEqual(evaluateTerms(m, n, v, l, model));
    }
  });

  const switchCases: [string, Partial<LessonSwitches>, (t: BrdfTerms, m: Material, s: BrdfTerms) => void][] = [
    [
      'D off: specular = V F',
      { termD: false },
      (t, _m, s) =>
        close(
          s.specular,
          map3((c) => t.V * t.F[c]!),
        ),
    ],
    ['G off: V = 1 / (4 n.v n.l)', { termG: false }, (t, _m, s) => expect(s.V).toBeCloseTo(1 / (4 * t.NdotV * t.NdotL), 12)],
    [
      'F off: specular = D V, diffuse weight 1',
      { termF: false },
      (t, m, s) => {
        close(s.specular, [t.D * t.V, t.D * t.V, t.D * t.V]);
        close(s.diffuse, lambert(m, [0, 0, 0]));
      },
    ],
    [
      'diffuse off',
      { termDiffuse: false },
      (t, _m, s) => {
        expect(s.diffuse).toEqual([0, 0, 0]);
        close(s.specular, t.specular);
      },
    ],
    [
      'specular off',
      { termSpecular: false },
      (t, _m, s) => {
        expect(s.specular).toEqual([0, 0, 0]);
        close(s.diffuse, t.diffuse);
      },
    ],
    ['mistake noFresnel: F = F0', { mistakeNoFresnel: true }, (t, _m, s) => close(s.F, t.F0)],
    [
      'mistake zeroF0: F0 = albedo metallic',
      { mistakeZeroF0: true },
      (t, m, s) => {
        close(
          s.F0,
          map3((c) => m.albedo[c]! * m.metallic),
        );
        close(
          s.F,
          map3((c) => F_Schlick(t.VdotH, s.F0[c]!, 1)),
        );
      },
    ],
    ['mistake linearRoughness: alpha = roughness', { mistakeLinearRoughness: true }, (_t, m, s) => expect(s.alpha).toBe(Math.max(m.roughness, MIN_ROUGHNESS))],
  ];
  for (const [name, sw, check] of switchCases) {
    test(name, () => {
      for (const { m, n, v, l } of cases()) {
        const t = evaluateTerms(m, n, v, l)!;
        check(t, m, evaluateLessonTerms(m, n, v, l, undefined, withSwitch(sw))!);
      }
    });
  }

  test('mediump: roughness 0 is the mediump floor, as the picture draws it (D at the peak from alpha = 0.089^2)', () => {
    const m: Material = { albedo: [1, 1, 1], metallic: 1, roughness: 0 };
    const n: Vec3 = [0, 0, 1];
    const high = evaluateLessonTerms(m, n, n, n, undefined, REFERENCE_SWITCHES)!;
    const medium = evaluateLessonTerms(m, n, n, n, undefined, withSwitch({ precision: 'mediump' }))!;
    expect(high.alpha).toBe(MIN_ROUGHNESS ** 2);
    expect(medium.alpha).toBe(MIN_ROUGHNESS_MEDIUMP ** 2);
    expect(medium.D).toBe(D_GGX(1, 0, MIN_ROUGHNESS_MEDIUMP ** 2));
    // D at the peak is 1 / (pi alpha^2): 5.1e3 at the mediump floor, 3.2e7 at highp's, a ratio
    // of (0.089 / 0.01)^4 = 6274 (to float64 rounding).
    expect(high.D / medium.D / (MIN_ROUGHNESS_MEDIUMP / MIN_ROUGHNESS) ** 4).toBeCloseTo(1, 9);
  });
});
