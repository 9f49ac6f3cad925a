/**
 * The development check of typed uniforms (src/gl/core/uniforms.ts checkProgramUniforms): after
 * a program's first draw, a name declared in TS that its GLSL lacks, and an active uniform of the
 * compiled program that TS never declared, are each reported once on the console; the site's
 * own programs (material, IBL, furnace, DFG LUT) report nothing.
 */
import { expect, test, type Page } from '@playwright/test';
import { freezeDevClient } from './compare';

function driftWarnings(page: Page): string[] {
  const warnings: string[] = [];
  page.on('console', (m) => {
    if (m.type() === 'warning' && m.text().startsWith('[pbr] uniform')) warnings.push(m.text());
  });
  return warnings;
}

async function open(page: Page): Promise<string[]> {
  const warnings = driftWarnings(page);
  await freezeDevClient(page);
  await page.goto('/tests/gpu/material.html');
  await page.waitForFunction(() => document.body.dataset.ready === 'true');
  return warnings;
}

test('a drifted uniform name is reported, once, in both directions', async ({ page }) => {
  const warnings = await open(page);
  await page.evaluate(() => window.materialPage.drift());
  await expect.poll(() => warnings.length).toBe(2);
  expect(warnings).toEqual([
    '[pbr] uniform uOldName declared but not in the program "uniform-drift test"',
    '[pbr] uniform uRenamed in the program but not declared "uniform-drift test"',
  ]);
});

test('the material programs have no drift, whatever the variant', async ({ page }) => {
  const warnings = await open(page);
  const variants = [
    {},
    { multiScatter: true },
    { view: 'D' },
    { view: 'diffuse' },
    { shading: 'blinn-phong' },
    { precision: 'mediump' },
    { mistakeBakedLighting: true },
    { normalMap: 'tangent', surface: 'plane' },
    { multiScatter: true, termSpecular: false },
  ];
  for (const v of variants) {
    const result = await page.evaluate((variant) => window.materialPage.render(variant as never), v);
    expect(result.errors).toEqual([]);
  }
  expect(warnings).toEqual([]);
});

test('the IBL and furnace programs have no drift', async ({ page }) => {
  test.setTimeout(120_000);
  const warnings = driftWarnings(page);
  // Every IBL pass of a widget's life: cube, mips, prefilter, irradiance, split sum, ground truth, display.
  await page.goto('/tests/e2e/fixtures/ibl-one.html?environment=furnace&prefilter-samples=4&irradiance-samples=4&ground-truth-samples=4');
  type Readout = { status: string };
  await page.waitForFunction(() => (document.querySelector('#ibl') as (HTMLElement & { readout: Readout }) | null)?.readout.status === 'converged', undefined, {
    timeout: 100_000,
  });
  // The furnace's truth, fast path (and its DFG LUT) and display.
  await page.goto('/tests/e2e/pages/furnace.html?samples=16&resolution=9');
  await page.waitForFunction(() => window.__pbrRenderer !== undefined && (window.__pbrRenderer.stats.perWidget.furnace?.frames ?? 0) > 0);
  await page.evaluate(() => window.__pbrRenderer!.idle());
  expect(warnings).toEqual([]);
});
