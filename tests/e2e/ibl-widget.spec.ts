/**
 * <pbr-ibl> as a page uses it: one WebGL context and draw on demand whatever it shows, shared
 * precomputation across widgets, nothing of IBL compiled where no environment is shown, a
 * loading state, picking and the LUT read-out, bad input, and accessibility (axe-core + keyboard).
 */
import { expect, test, type Page } from '@playwright/test';
import { captureConsole, contextCounts, countContexts, seriousAxeViolations, stats, waitIdle } from './helpers';
import { openIbl, readout, waitConverged } from './helpers/ibl';

test.describe.configure({ mode: 'serial' });

/** Names of the shader programs three.js has compiled on the page. */
async function programNames(page: Page): Promise<string[]> {
  return page.evaluate(() => (window.__pbrRenderer!.renderer.info.programs ?? []).map((p) => (p as unknown as { name: string }).name));
}

test('one WebGL context, and no draw while nothing changes; a change redraws and converges again', async ({ page }) => {
  test.setTimeout(170_000);
  await countContexts(page);
  const log = captureConsole(page);
  await openIbl(page, { environment: 'sun-sky', 'ground-truth-samples': 16 });
  await waitConverged(page);
  const before = await stats(page);
  await page.waitForTimeout(1500);
  const after = await stats(page);
  expect(after.frames, 'frames while idle').toBe(before.frames);
  expect(after.drawCalls, 'draw calls while idle').toBe(before.drawCalls);
  expect((await contextCounts(page)).webgl).toBe(1);
  expect(after.contexts).toBe(1);
  // A slider change: the split sum and the ground truth are redone, then the page sleeps again.
  await page.evaluate(() => ((document.getElementById('ibl') as HTMLElement & { roughness: number }).roughness = 0.6));
  const r = await waitConverged(page);
  expect(r.params.roughness).toBe(0.6);
  expect(r.groundTruth.samples).toBe(16);
  const settled = await stats(page);
  expect(settled.frames).toBeGreaterThan(after.frames);
  await page.waitForTimeout(1000);
  expect((await stats(page)).frames).toBe(settled.frames);
  expect(log.errors).toEqual([]);
});

test('two widgets on one environment share its precomputation, and a material widget its context', async ({ page }) => {
  test.setTimeout(170_000);
  await countContexts(page);
  await page.goto('/tests/e2e/fixtures/ibl-two.html');
  const a = await waitConverged(page, '#a');
  const b = await waitConverged(page, '#b');
  await waitIdle(page);
  expect((await contextCounts(page)).webgl).toBe(1);
  // Built once for the page: the cube, its mips, the prefiltered chain, the irradiance, the PMREM.
  expect(b.shared).toEqual({ environments: 1, prefilteredChains: 1, irradianceCubes: 1, pmrems: 1 });
  // The same precomputation, hence the same time, reported by both.
  expect(a.modes[0]!.precomputeMs).toBe(b.modes[0]!.precomputeMs);
  // Different materials: different errors.
  expect(a.modes[0]!.rmse).not.toBe(b.modes[0]!.rmse);
});

test('nothing of IBL is compiled on a page without an environment in view', async ({ page }) => {
  await page.goto('/lessons/01-physically-based.html');
  await waitIdle(page);
  expect((await programNames(page)).filter((n) => /ibl|PMREM|dfg/i.test(n))).toEqual([]);
  await page.goto('/tests/e2e/fixtures/ibl-hidden.html');
  await waitIdle(page);
  await page.waitForTimeout(1000); // long enough for the environment to decode, had it been asked for
  const names = await programNames(page);
  expect(names.length, 'the material widget compiled its program').toBeGreaterThan(0);
  expect(names.filter((n) => /ibl|PMREM|dfg/i.test(n))).toEqual([]);
});

test('a loading state while the EXR decodes, then the numbers', async ({ page }) => {
  test.setTimeout(170_000);
  await page.goto('/tests/e2e/fixtures/ibl-one.html?environment=night&ground-truth-samples=8');
  const frame = page.locator('#ibl .frame');
  // Before the environment is ready the widget says so and is marked busy.
  const early = await page.evaluate(() => {
    const el = document.getElementById('ibl')!;
    return { busy: el.shadowRoot!.querySelector('.frame')!.getAttribute('aria-busy'), status: el.shadowRoot!.querySelector('.status')!.textContent };
  });
  expect(early.busy).toBe('true');
  expect(early.status).toMatch(/Starting|Decoding|Precomputing/);
  const r = await waitConverged(page);
  expect(r.environment.loaded).toBe(true);
  await expect(frame).toHaveAttribute('aria-busy', 'false');
  await expect(page.locator('#ibl .status')).toHaveText(/converged: 8 samples/);
  const rows = page.locator('#ibl .errors tbody tr');
  await expect(rows).toHaveCount(2);
  await expect(rows.nth(0)).toContainText('Split sum');
  await expect(rows.nth(1)).toContainText('three.js');
});

test('picking a pixel reads it out and marks its lookup on the LUT; hovering the LUT reads it', async ({ page }) => {
  test.setTimeout(170_000);
  await openIbl(page, { environment: 'sun-sky', roughness: 0.4, 'ground-truth-samples': 16 });
  await waitConverged(page);
  const heat = page.locator('#ibl canvas[data-view="heat"]');
  const box = (await heat.boundingBox())!;
  // A point left of centre, half way to the rim: n.v well below 1.
  await heat.click({ position: { x: box.width * 0.25, y: box.height * 0.5 } });
  const r = await readout(page);
  expect(r.pick).not.toBeNull();
  expect(r.pick!.x).toBe(40);
  expect(r.pick!.NdotV).toBeGreaterThan(0.2);
  expect(r.pick!.NdotV).toBeLessThan(0.95);
  // The LUT at that pixel's (n.v, roughness), interpolated between its nodes, against the quadrature.
  expect(Math.abs(r.pick!.lut.scale - r.pick!.exact.scale)).toBeLessThan(2e-3);
  const marker = page.locator('#ibl .lut-marker');
  await expect(marker).toBeVisible();
  const left = await marker.evaluate((el) => parseFloat((el as HTMLElement).style.left));
  expect(left).toBeCloseTo(r.pick!.NdotV * 100, 1);
  // Hover and keyboard on the LUT.
  const lut = page.locator('#ibl canvas[data-view="lut"]');
  await lut.scrollIntoViewIfNeeded();
  await lut.hover({ position: { x: 10, y: 10 } });
  await expect(page.locator('#ibl .lut-readout')).toContainText(/n·v 0\.0\d+, roughness 0\.9\d+/);
  await lut.focus();
  await page.keyboard.press('ArrowRight');
  const cursor = (await readout(page)).lutCursor!;
  expect(cursor.NdotV).toBeGreaterThan(0.04);
});

test('bad input is refused or clamped with a visible message, and the widget still renders', async ({ page }) => {
  test.setTimeout(170_000);
  const log = captureConsole(page);
  await page.goto('/tests/e2e/fixtures/ibl-bad.html');
  const r = await waitConverged(page);
  const messages = page.locator('#ibl .messages li');
  await expect(messages).toHaveCount(4);
  await expect(page.locator('#ibl .messages')).toContainText('environment="moon" is not one of');
  await expect(page.locator('#ibl .messages')).toContainText('roughness="2" is outside [0, 1]; clamped to 1.00');
  await expect(page.locator('#ibl .messages')).toContainText('prefilter-samples="lots" is not a number');
  await expect(page.locator('#ibl .messages')).toContainText('enviroment is not an attribute of <pbr-ibl> (did you mean environment?); ignored.');
  expect(r.params.environment).toBe('studio');
  expect(r.params.roughness).toBe(1);
  expect(r.params.prefilterSamples).toBe(128);
  expect(Number.isFinite(r.modes[0]!.rmse)).toBe(true);
  expect(log.warnings.some((w) => w.includes('roughness="2"'))).toBe(true);
  expect(
    log.warnings.filter((w) => w.includes('enviroment')),
    'one warning for the unknown attribute',
  ).toHaveLength(1);
  expect(log.errors).toEqual([]);
});

test('accessibility: no serious axe violations; the split line and the LUT work from the keyboard', async ({ page }) => {
  test.setTimeout(170_000);
  await openIbl(page, { environment: 'sun-sky', 'ground-truth-samples': 16 });
  await waitConverged(page);
  expect(await seriousAxeViolations(page)).toEqual([]);
  // The split view is the first focusable thing of the widget.
  await page.keyboard.press('Tab');
  const focused = await page.evaluate(() => (document.activeElement?.shadowRoot?.activeElement as HTMLElement | null)?.dataset.view);
  expect(focused).toBe('split');
  await page.keyboard.press('ArrowRight');
  await page.keyboard.press('ArrowRight');
  expect((await readout(page)).params.split).toBe(54);
  const split = page.locator('#ibl canvas[data-view="split"]');
  await expect(split).toHaveAttribute('aria-label', /line at 54%/);
  // Sample sliders announce counts, not exponents.
  await expect(page.locator('#ibl').getByRole('slider', { name: 'Prefilter samples' })).toHaveAttribute('aria-valuetext', '128 samples');
  // Every canvas has a text alternative.
  const unlabeled = await page.evaluate(
    () => [...document.getElementById('ibl')!.shadowRoot!.querySelectorAll('canvas')].filter((c) => !c.getAttribute('aria-label')).length,
  );
  expect(unlabeled).toBe(0);
});
