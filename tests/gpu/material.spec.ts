/**
 * Screenshot goldens of the site's material program (three.js + src/gl/material/programs.ts) at fixed
 * parameters (tests/gpu/material.ts SCENE_VIEWS): every model, every single-term debug view,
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
import type { MaterialVariant } from '../../src/gl/material/variants';
import { freezeDevClient } from './compare';

const WIDTH = 480;
const HEIGHT = 160;
const MAX_DIFF_PIXEL_RATIO = 0.001;
const MAX_DIFF_PIXELS = Math.ceil(MAX_DIFF_PIXEL_RATIO * WIDTH * HEIGHT);
/** Playwright's pixelmatch threshold; LUMA_STEP is the same threshold for a pure luminance change. */
const THRESHOLD = 0.05;
const LUMA_STEP = Math.sqrt(35215 * THRESHOLD * THRESHOLD) / Math.sqrt(0.5053 * 0.5053 + 0.299 * 0.299 + 0.1957 * 0.1957) / 2;

type PartialVariant = Partial<MaterialVariant>;

const modelName = (m: ResolvedModel) => `model-${m.geometry}-${m.fresnel}-${m.diffuse}${m.multiScatter ? '-ms' : ''}`;

type Case = [name: string, variant: PartialVariant, uniforms?: Record<string, unknown>];
const CASES: Case[] = [
  ...allModels().map((m): Case => [modelName(m), { ...m }]),
  ...(['D', 'G', 'F', 'diffuse', 'specular'] as const).map((t): Case => [`debug-${t}`, { view: t }]),
  ['blinn-phong', { shading: 'blinn-phong' }],
  // SwiftShader runs mediump at fp32, so what differs is the roughness floor (0.089 vs 0.01).
  ['mediump-low-roughness', { precision: 'mediump' }, { roughness: 0.03 }],
  ['terms-no-G', { termG: false }],
  ['mistake-linear-roughness', { mistakeLinearRoughness: true }],
  ['mistake-no-fresnel', { mistakeNoFresnel: true }],
  ['mistake-zero-f0', { mistakeZeroF0: true }],
  ['mistake-baked-lighting', { mistakeBakedLighting: true }],
  ['normal-map-tangent', { normalMap: 'tangent' }],
  ['normal-map-wrong-space', { normalMap: 'wrong-space' }],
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
    await expect(page.locator('#view')).toHaveScreenshot(`${name}.png`, {
      threshold: THRESHOLD,
      maxDiffPixelRatio: MAX_DIFF_PIXEL_RATIO,
      animations: 'disabled',
    });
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
    const after = await render(
      { geometry: 'smith-height-correlated' },
      { roughness, metallic: roughness, albedo: [roughness, 0.5, 0.2], exposure: roughness, toneMapping: 'reinhard' },
    );
    expect(after.cached).toBe(first.cached);
    expect(after.programs).toBe(first.programs);
  }
});

// Lesson 11's baked-lighting mistake, numerically: the bumps' shading is painted into the albedo,
// so it stays put when the light moves, while a normal map's shading follows the light. A grey
// dielectric without its specular lobe and tone mapping is lit from the left, then the right;
// each variant's image is divided by the flat one under the same light (decoded from sRGB to
// linear), leaving its pattern. Baked: the same factor under both lights, so the two patterns
// agree up to 8-bit rounding; normal-mapped: the lit and shadowed sides of every bump swap.
// Compared as mean |pattern_left - pattern_right| / mean |pattern_left - 1| over the pixels lit
// in both flat images (linear value > 0.05, where one 8-bit step is < 3%).
test('baked lighting ignores the light direction; a normal map follows it', async () => {
  const rgb = (x: number, y: number, z: number): [number, number, number] => [x, y, z];
  const uniforms = (x: number) => ({
    lights: [{ direction: rgb(x, 0, 1), color: rgb(1, 1, 1), intensity: Math.PI }],
    albedo: rgb(0.6, 0.6, 0.6),
    metallic: 0,
    roughness: 0.5,
    toneMapping: 'none' as const,
  });
  const decode = (c: number) => (c <= 0.04045 ? c / 12.92 : ((c + 0.055) / 1.055) ** 2.4); // IEC 61966-2-1
  const green = (px: Uint8Array) => Float64Array.from({ length: px.length / 4 }, (_, k) => decode(px[4 * k + 1]! / 255));
  const image = async (variant: PartialVariant, x: number) => {
    await render({ ...variant, termSpecular: false }, uniforms(x));
    return green(await pixels());
  };
  const [flatL, flatR] = [await image({}, -1), await image({}, 1)];
  const pattern = async (variant: PartialVariant, x: number, flat: Float64Array) => (await image(variant, x)).map((y, k) => y / flat[k]!);
  const lit = [...flatL.keys()].filter((k) => flatL[k]! > 0.05 && flatR[k]! > 0.05);
  const moved = async (variant: PartialVariant) => {
    const [a, b] = [await pattern(variant, -1, flatL), await pattern(variant, 1, flatR)];
    const mean = (f: (k: number) => number) => lit.reduce((s, k) => s + f(k), 0) / lit.length;
    return mean((k) => Math.abs(a[k]! - b[k]!)) / mean((k) => Math.abs(a[k]! - 1));
  };
  const baked = await moved({ mistakeBakedLighting: true });
  const mapped = await moved({ normalMap: 'tangent' });
  console.log(
    `pattern change when the light moves left to right (relative): baked lighting ${baked.toFixed(3)}, normal map ${mapped.toFixed(3)}; ${lit.length} pixels`,
  );
  expect(lit.length).toBeGreaterThan(5000);
  // 0.1: the baked factor is identical under both lights and only 8-bit rounding separates the two
  // patterns; a pattern that follows the light changes by about as much as it deviates from 1.
  expect(baked).toBeLessThan(0.1);
  expect(mapped).toBeGreaterThan(0.5);
});
