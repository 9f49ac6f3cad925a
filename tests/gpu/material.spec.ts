/**
 * Screenshot goldens of the site's material program (three.js + src/gl/programs.ts) at fixed
 * parameters (tests/gpu/material.ts SCENE_UNIFORMS): every model, every single-term debug view,
 * Blinn-Phong, mediump, each lesson mistake, the plane surface.
 *
 * Tolerance: per-pixel colour threshold 0.05 (Playwright's YIQ metric, about 10 levels of
 * luminance in 255) on at most 0.1% of the 480 x 160 pixels (77). SwiftShader renders these
 * byte-identically run to run; the slack absorbs another CPU's or SwiftShader build's rounding
 * in a few edge pixels, while every variant differs from its neighbour by far more (checked by
 * the "distinguishable" test below with the same threshold, so a golden cannot silently stand
 * for two variants).
 *
 * Rebaseline: npx playwright test tests/gpu/material.spec.ts --update-snapshots
 */
import { expect, test, type Page } from '@playwright/test';
import type { ResolvedModel } from '../../src/brdf/index';
import { allModels } from '../../src/brdf/models';
import type { MaterialVariant } from '../../src/gl/variants';
import { freezeDevClient } from './compare';

const WIDTH = 480;
const HEIGHT = 160;
const MAX_DIFF_PIXEL_RATIO = 0.001;
const MAX_DIFF_PIXELS = Math.ceil(MAX_DIFF_PIXEL_RATIO * WIDTH * HEIGHT);
/** Playwright's pixelmatch threshold; LUMA_STEP is the same threshold for a pure luminance change. */
const THRESHOLD = 0.05;
const LUMA_STEP = Math.sqrt(35215 * THRESHOLD * THRESHOLD) / Math.sqrt(0.5053 * 0.5053 + 0.299 * 0.299 + 0.1957 * 0.1957) / 2;

type PartialVariant = Partial<Omit<MaterialVariant, 'terms' | 'mistakes'>> & { terms?: Partial<MaterialVariant['terms']>; mistakes?: Partial<MaterialVariant['mistakes']> };

const modelName = (m: ResolvedModel) => `model-${m.geometry}-${m.fresnel}-${m.diffuse}${m.multiScatter ? '-ms' : ''}`;

type Case = [name: string, variant: PartialVariant, uniforms?: Record<string, unknown>];
const CASES: Case[] = [
  ...allModels().map((m): Case => [modelName(m), { ...m }]),
  ...(['D', 'G', 'F', 'diffuse', 'specular'] as const).map((t): Case => [`debug-${t}`, { debugView: t }]),
  ['blinn-phong', { shading: 'blinn-phong' }],
  // SwiftShader runs mediump at fp32, so what differs is the roughness floor (0.089 vs 0.01).
  ['mediump-low-roughness', { precision: 'mediump' }, { roughness: 0.03 }],
  ['terms-no-G', { terms: { G: false } }],
  ['mistake-linear-roughness', { mistakes: { linearRoughness: true } }],
  ['mistake-no-fresnel', { mistakes: { noFresnel: true } }],
  ['mistake-zero-f0', { mistakes: { zeroF0: true } }],
  ['mistake-baked-lighting', { mistakes: { bakedLighting: true } }],
  ['normal-map-tangent', { mistakes: { normalMap: 'tangent' } }],
  ['normal-map-wrong-space', { mistakes: { normalMap: 'wrong-space' } }],
  ['plane', { surface: 'plane' }],
];

let page: Page;
test.describe.configure({ mode: 'serial' });
test.beforeAll(async ({ browser }) => {
  page = await browser.newPage({ viewport: { width: WIDTH, height: HEIGHT } });
  await freezeDevClient(page);
  await page.goto('/tests/gpu/material.html');
  await page.waitForFunction(() => document.body.dataset.ready === 'true');
});
test.afterAll(async () => page.close());

async function render(variant: PartialVariant, uniforms = {}) {
  const result = await page.evaluate(([v, u]) => window.materialPage.render(v as never, u), [variant, uniforms] as const);
  expect(result.errors, 'shader errors').toEqual([]);
  return result;
}

for (const [name, variant, uniforms] of CASES)
  test(`golden: ${name}`, async () => {
    await render(variant, uniforms);
    await expect(page.locator('#view')).toHaveScreenshot(`${name}.png`, { threshold: THRESHOLD, maxDiffPixelRatio: MAX_DIFF_PIXEL_RATIO, animations: 'disabled' });
  });

function lumaDiffCount(a: Uint8Array, b: Uint8Array): number {
  let count = 0;
  for (let k = 0; k < a.length; k += 4) {
    const ya = 0.29889531 * a[k]! + 0.58662247 * a[k + 1]! + 0.11448223 * a[k + 2]!;
    const yb = 0.29889531 * b[k]! + 0.58662247 * b[k + 1]! + 0.11448223 * b[k + 2]!;
    if (Math.abs(ya - yb) >= LUMA_STEP) count++;
  }
  return count;
}

const pixels = async () => new Uint8Array(Buffer.from(await page.evaluate(() => window.materialPage.pixels()), 'base64'));

test('distinguishable: each golden differs from the default variant by more than the tolerance', async () => {
  test.setTimeout(120_000);
  const report: string[] = [];
  for (const [name, variant, uniforms] of CASES) {
    await render({}, uniforms);
    const reference = await pixels();
    await render(variant, uniforms);
    const count = lumaDiffCount(await pixels(), reference);
    report.push(`${name}: ${count}`);
    if (name === modelName({ geometry: 'schlick-ggx', fresnel: 'schlick', diffuse: 'lambert', multiScatter: false })) expect(count, name).toBe(0);
    else expect(count, `${name} vs default: pixels changed`).toBeGreaterThan(2 * MAX_DIFF_PIXELS);
  }
  console.log(`pixels beyond the threshold vs the default model (tolerance ${MAX_DIFF_PIXELS}): ${report.join(', ')}`);
});

test('sliders never compile: uniform changes reuse the program', async () => {
  const first = await render({ geometry: 'smith-height-correlated' });
  for (const roughness of [0.1, 0.7, 1]) {
    const after = await render({ geometry: 'smith-height-correlated' }, { roughness, metallic: roughness, albedo: [roughness, 0.5, 0.2], exposure: roughness, toneMapping: 'reinhard' });
    expect(after.cached).toBe(first.cached);
    expect(after.programs).toBe(first.programs);
  }
});
