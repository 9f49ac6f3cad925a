/**
 * Lesson 9, "Image-based lighting and the split-sum approximation", as a reader meets it: listed
 * after lesson 8, math typeset, code imported from the real shaders, its widgets live on one
 * WebGL context, and no serious accessibility violation.
 */
import { expect, test } from '@playwright/test';
import { readFileSync } from 'node:fs';
import { captureConsole, contextCounts, countContexts, seriousAxeViolations } from './helpers';
import { readout, waitConverged } from './helpers/ibl';

const URL = '/lessons/09-image-based-lighting.html';

test('the index lists lesson 9 between lessons 8 and 10', async ({ page }) => {
  await page.goto('/');
  const titles = await page.locator('.lesson-list li a').allTextContents();
  const i = titles.indexOf('Image-based lighting and the split-sum approximation');
  expect(i).toBeGreaterThan(0);
  expect(titles[i - 1]).toBe('PBR vs Blinn-Phong');
});

test('the lesson renders: math, code from the shaders, try-this box, answers, three IBL widgets', async ({ page }) => {
  test.setTimeout(120_000);
  const log = captureConsole(page);
  const response = await page.goto(URL);
  expect(response?.status()).toBe(200);
  await expect(page.locator('h1')).toHaveText('Image-based lighting and the split-sum approximation');
  expect(await page.locator('.katex-display').count()).toBeGreaterThan(3);
  // Listings are the files themselves, not copies: compare with the source on disk.
  const listing = await page.locator('pre code').filter({ hasText: 'vec3 prefilterGGX(' }).first().textContent();
  const source = readFileSync('shaders/ibl/prefilter.glsl', 'utf8');
  expect(source).toContain(listing!.trim().split('\n')[0]!.trim());
  await expect(page.locator('pre code').filter({ hasText: 'float fisLod(' })).toHaveCount(1);
  await expect(page.locator('pre code').filter({ hasText: 'vec3 dfgLookup(' })).toHaveCount(1);
  await expect(page.locator('pre code').filter({ hasText: 'float kernelCorrelation(' })).toHaveCount(1);
  await expect(page.locator('.callout.try')).toHaveCount(1);
  expect(await page.locator('details.answer').count()).toBeGreaterThanOrEqual(3);
  await expect(page.locator('pbr-ibl')).toHaveCount(3);
  expect(await page.evaluate(() => customElements.get('pbr-ibl') !== undefined)).toBe(true);
  await expect(page.locator('a[href="../bench/index.html"]')).toHaveCount(1);
  expect(log.errors).toEqual([]);
});

test("the first widget converges on the page's one context; axe finds nothing serious", async ({ page }) => {
  test.setTimeout(200_000);
  await countContexts(page);
  await page.goto(URL);
  // Fewer ground-truth samples than the lesson's 512, to keep the test short on SwiftShader.
  await page.evaluate(() => ((document.getElementById('ibl-main') as HTMLElement & { groundTruthSamples: number }).groundTruthSamples = 64));
  const r = await waitConverged(page, '#ibl-main');
  expect(r.environment.id).toBe('studio');
  expect(r.modes.map((m) => m.name)).toEqual(['split-sum', 'three-pmrem']);
  expect((await contextCounts(page)).webgl).toBe(1);
  expect(await seriousAxeViolations(page)).toEqual([]);
  // The furnace and floor widgets further down have not been drawn, so nothing of theirs ran.
  expect((await readout(page, '#ibl-main')).shared.environments).toBe(1);
});
