/**
 * The check logic of src/gl/playground/checks.ts on the TS reference (src/brdf) as the "GPU":
 * the reference passes every check of every exercise (but the one that asks for a break), and
 * each classic mistake, made in the reference's own terms, fails the check written for it, with
 * a message that names it. The same checks on the GPU, on the exercises' GLSL, are
 * tests/gpu/playground-checks.spec.ts.
 */
import { describe, expect, test } from 'vitest';
import type { Vec3 } from '../../../src/brdf/index';
import { D_GGX, evaluateLessonTerms, REFERENCE_SWITCHES, type LessonSwitches } from '../../../src/brdf/index';
import { referenceEvaluator } from '../../../src/gl/playground/check-inputs';
import { type CheckResult, type CheckSpec, FURNACE_TOLERANCE, runChecksWith } from '../../../src/gl/playground/checks';
import type { BrdfSample, BrdfSampleValue } from '../../../src/gl/playground/probe';
import { EXERCISES } from '../../../src/widgets/playground/exercises/index';

const byName = (results: readonly CheckResult[], name: string): CheckResult => {
  const r = results.find((x) => x.name === name);
  if (!r) throw new Error(`no check named ${name}: ${results.map((x) => x.name).join(', ')}`);
  return r;
};

async function run(spec: CheckSpec, evaluator = referenceEvaluator()): Promise<CheckResult> {
  const [r] = await runChecksWith(evaluator, [spec]);
  return r!;
}

const scaled = (f: Vec3, s: number): Vec3 => [f[0] * s, f[1] * s, f[2] * s];

/** The reference BRDF with lesson 11's switches (src/brdf/lesson.ts, the shaders' mistakes). */
function withMistakes(switches: Partial<LessonSwitches>) {
  return referenceEvaluator({
    brdf: (s: BrdfSample, ref: BrdfSampleValue) => {
      const t = evaluateLessonTerms(s.material, s.n, s.v, s.l, undefined, { ...REFERENCE_SWITCHES, ...switches });
      return t ? { valid: true, diffuse: t.diffuse, specular: t.specular } : ref;
    },
  });
}

describe('the reference passes', () => {
  for (const exercise of EXERCISES.filter((e) => e.id !== 'break-energy'))
    test(`every check of ${exercise.id}`, async () => {
      const results = await runChecksWith(referenceEvaluator(), exercise.checks);
      for (const r of results) expect(r.passed, `${r.name}: ${r.message}`).toBe(true);
    });

  test('break-energy: unbroken, the furnace has nothing to catch', async () => {
    const exercise = EXERCISES.find((e) => e.id === 'break-energy')!;
    const results = await runChecksWith(referenceEvaluator(), exercise.checks);
    const furnace = byName(results, 'White furnace catches the break');
    expect(furnace.passed).toBe(false);
    expect(furnace.worst).toBeLessThanOrEqual(1);
    expect(furnace.message).toMatch(/^Not broken yet/);
  });
});

describe('NDF normalisation', () => {
  test('a D without its 1/pi integrates to pi, and the message says the 1/pi is missing', async () => {
    const missingPi = referenceEvaluator({ terms: (_x, ref) => ({ ...ref, D_GGX: ref.D_GGX * Math.PI }) });
    const r = await run({ kind: 'ndf-normalisation' }, missingPi);
    expect(r.passed).toBe(false);
    expect(r.worst).toBeCloseTo(Math.PI - 1, 5);
    expect(r.message).toMatch(/integrates to 3\.14 instead of 1 at roughness .*: the 1\/π factor is missing/);
    expect(r.plot?.y.every((y) => Math.abs(y - Math.PI) < 1e-5)).toBe(true);
  });

  test('a D with alpha in place of alpha^2 on top fails with a roughness-dependent error', async () => {
    const alphaOnTop = referenceEvaluator({ terms: (x, ref) => ({ ...ref, D_GGX: ref.D_GGX / x.alpha }) });
    const r = await run({ kind: 'ndf-normalisation' }, alphaOnTop);
    expect(r.passed).toBe(false);
    expect(r.message).toMatch(/changes with roughness/);
    expect(r.where?.roughness).toBe(0.2);
  });

  test('the weak white furnace catches a D off by 1 %, which agrees with nothing else', async () => {
    const off = referenceEvaluator({ terms: (_x, ref) => ({ ...ref, D_GGX: ref.D_GGX * 1.01 }) });
    expect((await run({ kind: 'weak-furnace' }, off)).passed).toBe(false);
    expect((await run({ kind: 'weak-furnace' })).passed).toBe(true);
  });
});

describe('white furnace', () => {
  test('a diffuse lobe without 1/pi reflects pi times what arrives, and the message says so', async () => {
    const noPi = referenceEvaluator({ brdf: (_s, ref) => ({ ...ref, diffuse: scaled(ref.diffuse, Math.PI) }) });
    const r = await run({ kind: 'furnace', lobes: ['diffuse', 'specular'] }, noPi);
    expect(r.passed).toBe(false);
    expect(r.where?.lobe).toBe('diffuse');
    expect(r.message).toMatch(/the 1\/pi of Lambert is missing/);
    expect(r.worst).toBeGreaterThan(2.5);
  });

  test('a specular lobe 0.5 % too bright at normal incidence fails (the tolerance is 0.1 %)', async () => {
    // The reference's white metal at n.v = 1, roughness 0.2 reflects 0.998: 0.5 % more is 1.003.
    const bright = referenceEvaluator({ brdf: (_s, ref) => ({ ...ref, specular: scaled(ref.specular, 1.005) }) });
    const r = await run({ kind: 'furnace', lobes: ['specular'] }, bright);
    expect(r.worst).toBeGreaterThan(1 + FURNACE_TOLERANCE);
    expect(r.passed).toBe(false);
  });

  test('G = 1 (no masking) breaks the furnace toward grazing', async () => {
    const noG = referenceEvaluator({
      brdf: (s, ref) => {
        const t = evaluateLessonTerms(s.material, s.n, s.v, s.l, undefined, { ...REFERENCE_SWITCHES, termG: false });
        return t ? { valid: true, diffuse: t.diffuse, specular: t.specular } : ref;
      },
    });
    const r = await run({ kind: 'furnace', lobes: ['specular'] }, noG);
    expect(r.passed).toBe(false);
    expect(r.where?.NdotV).toBe(0.1);
    expect(r.message).toMatch(/toward grazing/);
  });

  test('a NaN lobe is not weighed: the furnace fails, also when the exercise asks for a break', async () => {
    const nan = referenceEvaluator({ brdf: (s, ref) => (s.v[2] < 0.2 ? { ...ref, diffuse: [Number.NaN, 0, 0] } : ref) });
    for (const goal of ['conserve', 'violate'] as const) {
      const r = await run({ kind: 'furnace', lobes: ['diffuse', 'specular'], goal }, nan);
      expect(r.passed).toBe(false);
      expect(r.message).toMatch(/diffuse lobe is not finite somewhere at n\.v = 0\.1/);
    }
  });

  test("'violate' passes only when a lobe exceeds 1", async () => {
    const twice = referenceEvaluator({ brdf: (_s, ref) => ({ ...ref, specular: scaled(ref.specular, 2) }) });
    const r = await run({ kind: 'furnace', lobes: ['diffuse', 'specular'], goal: 'violate' }, twice);
    expect(r.passed).toBe(true);
    expect(r.message).toMatch(/^Caught: your specular lobe reflects 2/);
  });
});

describe('lesson 11 mistakes, each caught by its own check', () => {
  const specs = {
    roughness: { kind: 'reference', target: 'brdf', inputs: 'roughness-peak' } as CheckSpec,
    f0: { kind: 'fresnel-factor', incidence: 'normal' } as CheckSpec,
    grazing: { kind: 'fresnel-factor', incidence: 'grazing' } as CheckSpec,
  };
  test('linear roughness fails the roughness check and neither Fresnel check', async () => {
    const e = withMistakes({ mistakeLinearRoughness: true });
    const r = await run(specs.roughness, e);
    expect(r.passed).toBe(false);
    expect(r.where?.NdotV).toBeGreaterThanOrEqual(0.5);
    expect((await run(specs.f0, e)).passed).toBe(true);
    expect((await run(specs.grazing, e)).passed).toBe(true);
  });
  test('F0 = 0 for dielectrics fails the F0 check and not the roughness check', async () => {
    const e = withMistakes({ mistakeZeroF0: true });
    const f0 = await run(specs.f0, e);
    expect(f0.passed).toBe(false);
    expect(f0.message).toMatch(/should be 0\.04 of a white metal's .* yours is 0\b/);
    expect((await run(specs.roughness, e)).passed).toBe(true);
  });
  test('no Fresnel passes the F0 check (F = F0 head-on) and the roughness check, and fails toward grazing', async () => {
    const e = withMistakes({ mistakeNoFresnel: true });
    expect((await run(specs.f0, e)).passed).toBe(true);
    expect((await run(specs.roughness, e)).passed).toBe(true);
    const g = await run(specs.grazing, e);
    expect(g.passed).toBe(false);
    expect(g.message).toMatch(/yours is 0\.04/);
  });
});

describe('reciprocity, finiteness, reference', () => {
  test('a BRDF that weights specular by n.v / n.l is caught swapping v and l', async () => {
    const lopsided = referenceEvaluator({ brdf: (s, ref) => ({ ...ref, specular: scaled(ref.specular, s.v[2] / s.l[2]) }) });
    const r = await run({ kind: 'reciprocity', target: 'brdf' }, lopsided);
    expect(r.passed).toBe(false);
    expect(r.message).toMatch(/Helmholtz/);
    expect((await run({ kind: 'reciprocity', target: 'brdf' })).passed).toBe(true);
  });

  test('a G that uses k = roughness / 2 for n.l only is caught by reciprocity', async () => {
    const asymmetric = referenceEvaluator({
      terms: (x, ref) => ({ ...ref, G_SchlickGGX: ref.G_SchlickGGX * (x.NdotL / (x.NdotL * (1 - Math.sqrt(x.alpha) / 2) + Math.sqrt(x.alpha) / 2)) }),
    });
    expect((await run({ kind: 'reciprocity', target: 'G_SchlickGGX' }, asymmetric)).passed).toBe(false);
  });

  test('NaN at grazing is found, counted and located', async () => {
    const nan = referenceEvaluator({ brdf: (s, ref) => (s.v[2] < 0.01 ? { ...ref, specular: [Number.NaN, 0, 0] } : ref) });
    const r = await run({ kind: 'finite', target: 'brdf' }, nan);
    expect(r.passed).toBe(false);
    expect(r.where?.NdotV).toBe(1e-3);
    expect(r.message).toMatch(/NaN/);
    expect(r.worst).toBeGreaterThan(0);
  });

  test('a D written in the textbook form in float32 agrees with the reference within the tolerance', async () => {
    const f32 = Math.fround;
    const textbook = referenceEvaluator({
      terms: (x, ref) => {
        const a2 = f32(f32(x.alpha) * f32(x.alpha));
        const mu = f32(x.NdotH);
        const d = f32(f32(f32(mu * mu) * f32(a2 - 1)) + 1);
        return { ...ref, D_GGX: f32(a2 / f32(f32(Math.PI) * f32(d * d))) };
      },
    });
    const r = await run({ kind: 'reference', target: 'D_GGX' }, textbook);
    expect(r.passed, r.message).toBe(true);
    const off = referenceEvaluator({ terms: (x, ref) => ({ ...ref, D_GGX: D_GGX(x.NdotH, x.NxH2, x.alpha * 1.01) }) });
    const failed = await run({ kind: 'reference', target: 'D_GGX' }, off);
    expect(failed.passed).toBe(false);
    // The message names D's own arguments, n.h and the roughness, not the directions behind them.
    expect(failed.message).toMatch(/differs from the reference at n\.h = [\d.]+, roughness [\d.]+: yours/);
    expect(failed.message).not.toMatch(/n\.v/);
  });
});
