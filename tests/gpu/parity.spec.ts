/**
 * GLSL twins vs the TS reference: shaders/brdf/evaluateBrdf.glsl (through the GPU probe, with the
 * define set the site compiles for each model) against src/brdf evaluateBrdf / evaluateTerms, on
 * seeded random inputs: generic, grazing, near-peak at low roughness, exact edge values; coloured
 * albedo, metallic 0 / 0.5 / 1; every model. Tolerance: compare.ts. PBR_PARITY_SEED=<n> runs the
 * same checks on inputs no earlier run has seen.
 */
import { expect, test } from '@playwright/test';
// The reference runs in the page (brdfProbe.referenceTerms); Node imports only the model list.
import { allModels } from '../../src/brdf/models';
import { generateInputs, modelLabel, type LabelledInput } from './inputs';
import { useSerialProbePage, WorstTracker } from './compare';

const SEED = Number(process.env.PBR_PARITY_SEED ?? 20250101);
const PER_MODEL = 2048;

const page = useSerialProbePage();

allModels().forEach((model, index) => {
  test(`evaluateBrdf parity: ${modelLabel(model)}`, async () => {
    const inputs = generateInputs(SEED * 100 + index, PER_MODEL); // disjoint streams per model and per seed
    const strip = inputs.map(({ material, n, v, l }) => ({ material, n, v, l }));
    const gpu = await page().evaluate(([i, m]) => window.brdfProbe.evaluateTerms(i, m), [strip, model] as const);
    const reference = await page().evaluate(([i, m]) => window.brdfProbe.referenceTerms(i, m), [strip, model] as const);
    const lobes = new WorstTracker<LabelledInput>();
    const terms = new WorstTracker<LabelledInput>();
    let validMismatch = 0;
    inputs.forEach((input, k) => {
      const ref = reference[k]!;
      const g = gpu[k]!;
      if (ref.valid !== g.valid) validMismatch++;
      for (let c = 0; c < 3; c++) {
        lobes.note(`${input.category}/diffuse`, `diffuse[${c}]`, g.diffuse[c]!, ref.diffuse[c]!, input);
        lobes.note(`${input.category}/specular`, `specular[${c}]`, g.specular[c]!, ref.specular[c]!, input);
      }
      if (ref.valid && g.valid) {
        terms.note('D', 'D', g.D, ref.D, input);
        terms.note('G', 'G', g.G, ref.G, input);
        terms.note('V', 'V', g.V, ref.V, input);
        for (let c = 0; c < 3; c++) terms.note('F', `F[${c}]`, g.F[c]!, ref.F[c]!, input);
      }
    });
    console.log(`${modelLabel(model)}: worst error / tolerance: ${lobes.summary()}; terms ${terms.summary()}`);
    expect(validMismatch, 'inputs where GPU and TS disagree on whether f_r is defined').toBe(0);
    const worstTerm = terms.worst();
    expect(worstTerm.ratio, `worst term ${worstTerm.what}: gpu ${worstTerm.gpu} ref ${worstTerm.ref} at ${JSON.stringify(worstTerm.item)}`).toBeLessThanOrEqual(
      1,
    );
    const worst = lobes.worst();
    expect(worst.ratio, `worst ${worst.what}: gpu ${worst.gpu} ref ${worst.ref} at ${JSON.stringify(worst.item)}`).toBeLessThanOrEqual(1);
  });
});

/**
 * (n.h)^s with s = 2 / r^4 - 2 is conditioned by s: the shader's stable form (BlinnPhongStable,
 * from |n x h|^2) errs by about s theta 1e-7 where the highlight is visible (theta ~ sqrt(2 / s)),
 * i.e. sqrt(2 s) 1e-7: 1e-4 at roughness 0.05 (s = 3.2e5), but 2e-3 at 0.01 (s = 2e8), beyond
 * fp32 whatever the formula. The legacy model is the lessons' foil at ordinary roughness; its
 * inputs here have roughness >= 0.05.
 */
const BLINN_PHONG_MIN_ROUGHNESS = 0.05;

test('evaluateBlinnPhong parity (legacy model, lessons 2 and 8)', async () => {
  const inputs = generateInputs(SEED * 100 + 99, PER_MODEL).map(({ material, n, v, l }) => ({
    material: { ...material, roughness: Math.fround(BLINN_PHONG_MIN_ROUGHNESS + (1 - BLINN_PHONG_MIN_ROUGHNESS) * material.roughness) },
    n,
    v,
    l,
  }));
  const gpu = await page().evaluate((i) => window.brdfProbe.evaluateTerms(i, {}, 'highp', { shading: 'blinn-phong' }), inputs);
  const ref = await page().evaluate((i) => window.brdfProbe.referenceBlinnPhong(i), inputs);
  const worst = new WorstTracker<(typeof inputs)[number]>();
  inputs.forEach((input, k) => {
    for (let c = 0; c < 3; c++) {
      worst.note('diffuse', `diffuse[${c}]`, gpu[k]!.diffuse[c]!, ref[k]!.diffuse[c]!, input);
      worst.note('specular', `specular[${c}]`, gpu[k]!.specular[c]!, ref[k]!.specular[c]!, input);
    }
  });
  console.log(`blinn-phong: worst error / tolerance: ${worst.summary()}`);
  const w = worst.worst();
  expect(w.ratio, `${w.what}: gpu ${w.gpu} ref ${w.ref} at ${JSON.stringify(w.item)}`).toBeLessThanOrEqual(1);
});
