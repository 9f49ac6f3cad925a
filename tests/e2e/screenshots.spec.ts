/**
 * Screenshot goldens of what a reader sees: the index's live sphere with its controls, the
 * 5 x 5 metallic x roughness grid, the sample lesson, and a widget with a picked point while an
 * equation term is isolated. Screenshots of the same page are byte-identical run to run on this
 * machine (SwiftShader), so Playwright's default comparison applies; rebaseline with
 * `npx playwright test tests/e2e/screenshots.spec.ts --update-snapshots` after a deliberate change.
 */
import { expect, test } from '@playwright/test';
import { waitIdle } from './helpers';

test('index: the live material widget', async ({ page }) => {
  await page.goto('/');
  await waitIdle(page);
  await expect(page.locator('#hero')).toHaveScreenshot('index-hero.png');
});

test('5 x 5 grid of compact widgets', async ({ page }) => {
  await page.setViewportSize({ width: 1200, height: 1100 });
  await page.goto('/tests/e2e/fixtures/grid.html');
  await waitIdle(page);
  await expect(page.locator('#grid')).toHaveScreenshot('grid-5x5.png');
});

test('sample lesson, first screen', async ({ page }) => {
  await page.goto('/lessons/00-sample.html');
  await waitIdle(page);
  await expect(page).toHaveScreenshot('sample-lesson.png');
});

test('picked point with D isolated from the equation', async ({ page }) => {
  await page.goto('/lessons/00-sample.html');
  await waitIdle(page);
  await page.locator('#sample-a canvas').click({ position: { x: 180, y: 110 } });
  await page.getByRole('button', { name: 'Show D, the normal distribution alone' }).first().click();
  await waitIdle(page);
  await expect(page.locator('#sample-a')).toHaveScreenshot('sample-pick-D.png');
});
