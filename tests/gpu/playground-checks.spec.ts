/**
 * The playground's exercises, graded on the GPU (SwiftShader here) by the checks of
 * src/gl/playground/checks.ts: every exercise's reference solution passes every check, and its
 * starter fails exactly the checks it was written to fail (Exercise.starterFails). Also: a text
 * that does not compile gives one 'Compiles' result at the reader's line; a check run leaves the
 * shared context's state as it found it and a three.js renderer on it draws the same pixels.
 * Tolerances: the checks' own (checks.ts, each stated and reasoned there; each result carries
 * its tolerance and worst value, logged here).
 */
import { expect, test, type Page } from '@playwright/test';
import { freezeDevClient } from './compare';

const EXERCISE_IDS = ['break-energy', 'ggx-normalisation', 'smith-g', 'fresnel-schlick', 'cook-torrance', 'common-mistakes'];

let page: Page;
test.describe.configure({ mode: 'serial' });
test.beforeAll(async ({ browser }) => {
  page = await browser.newPage();
  await freezeDevClient(page);
  await page.goto('/tests/gpu/playground-checks.html');
  await page.waitForFunction(() => document.body.dataset.checks === 'ready');
});
test.afterAll(async () => page?.close());

for (const id of EXERCISE_IDS) {
  test(`${id}: the solution passes every check, the starter fails the ones it was written to fail`, async () => {
    const e = await page.evaluate((x) => window.playgroundChecks.exercise(x), id);
    const solved = await page.evaluate(([x, text]) => window.playgroundChecks.run(x, text), [id, e.solution] as const);
    const started = await page.evaluate(([x, text]) => window.playgroundChecks.run(x, text), [id, e.starter] as const);
    for (const r of solved) console.log(`${id} solution: ${r.name}: worst ${r.worst} / tolerance ${r.tolerance}`);
    expect(solved).toHaveLength(e.checkCount);
    for (const r of solved) expect(r.passed, `solution, ${r.name}: ${r.message}`).toBe(true);
    const failed = started.filter((r) => !r.passed);
    for (const r of failed) console.log(`${id} starter fails ${r.name}: ${r.message}${r.hint ? ` [hint: ${r.hint}]` : ''}`);
    expect(failed.map((r) => r.name).sort()).toEqual([...e.starterFails].sort());
    for (const r of failed) expect(r.message.length, `${r.name} says what failed`).toBeGreaterThan(20);
  });
}

test('the starter of ggx-normalisation: its D integrates to pi, and the message says the 1/pi is missing', async () => {
  const e = await page.evaluate(() => window.playgroundChecks.exercise('ggx-normalisation'));
  const results = await page.evaluate((text) => window.playgroundChecks.run('ggx-normalisation', text), e.starter);
  const ndf = results.find((r) => r.name === 'NDF normalisation')!;
  // The quadrature errs by < 1e-6 and fp32 by ~1e-5: the integral is pi to 1e-3.
  expect(Math.abs(ndf.worst - (Math.PI - 1))).toBeLessThan(1e-3);
  expect(ndf.message).toMatch(/integrates to 3\.14 instead of 1 .*the 1\/π factor is missing/);
  expect(ndf.plot?.y).toHaveLength(5);
});

test('a text that does not compile gives one failed "Compiles" result at the reader\'s line', async () => {
  const text = ['float D_GGX(float NdotH, float NxH2, float alpha) {', '  float a2 = alpha * alpha;', '  return a2 / undefinedThing;', '}'].join('\n');
  const results = await page.evaluate((t) => window.playgroundChecks.run('ggx-normalisation', t), text);
  expect(results).toHaveLength(1);
  expect(results[0]!.name).toBe('Compiles');
  expect(results[0]!.passed).toBe(false);
  expect(results[0]!.message).toMatch(/line 3: .*undefinedThing/);
});

test('a check run restores the shared context: bindings, viewport, capabilities, pixel store; no GL error', async () => {
  const { before, after, error, passed } = await page.evaluate(() => window.playgroundChecks.stateAfterChecks('cook-torrance'));
  expect(passed).toBe(true);
  expect(after).toEqual(before);
  expect(error).toBe(0);
});

test('a three.js renderer on the same context draws the same pixels after a check run', async () => {
  const { before, after, passed } = await page.evaluate(() => window.playgroundChecks.renderAround('fresnel-schlick'));
  expect(passed).toBe(true);
  // The scissored half is red (the quad), the rest is what was there: the draw is not trivial.
  expect(new Set(before).size).toBeGreaterThan(2);
  expect(after).toEqual(before);
});

test("the GPU terms of the library itself agree with the TS reference within the checks' tolerance (no reader text)", async () => {
  const args = [0.2, 0.5, 0.9, 0.999].map((mu) => ({ NdotV: mu, NdotL: 0.5, NdotH: mu, NxH2: (1 - mu) * (1 + mu), VdotH: mu, alpha: 0.25, F0: 0.04, F90: 1 }));
  const values = await page.evaluate((a) => window.playgroundChecks.probeTerms('', a), args);
  values.forEach((v, k) => {
    const { NdotH, NxH2, alpha, VdotH } = args[k]!;
    const d = alpha / (NxH2 + NdotH * NdotH * alpha * alpha);
    expect(Math.abs(v.D_GGX / ((d * d) / Math.PI) - 1)).toBeLessThan(1e-3);
    expect(Math.abs(v.F_Schlick - (0.04 + 0.96 * (1 - VdotH) ** 5))).toBeLessThan(1e-6);
  });
});

test("smith-g's second step (V from height-correlated Smith, through the library's #include) compiles and still passes", async () => {
  const e = await page.evaluate(() => window.playgroundChecks.exercise('smith-g'));
  const step2 = `#include "brdf/V_SmithGGXCorrelated.glsl"\n${e.solution.replace(
    'return G_SchlickGGX(NdotV, NdotL, alpha) / (4.0 * NdotV * NdotL);',
    'return V_SmithGGXCorrelated(NdotV, NdotL, alpha);',
  )}`;
  expect(step2).toContain('return V_SmithGGXCorrelated(NdotV, NdotL, alpha);');
  const results = await page.evaluate((text) => window.playgroundChecks.run('smith-g', text), step2);
  for (const r of results) expect(r.passed, `${r.name}: ${r.message}`).toBe(true);
});
