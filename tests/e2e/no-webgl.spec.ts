/**
 * A browser without WebGL (Chromium with WebGL switched off): every widget that draws with GL
 * says so in words, nothing throws, and what needs no GL still works: the lobe's polar plot, the
 * energy plots, the readouts.
 */
import { expect, test } from '@playwright/test';
import { chromiumPath } from '../chromium-path.mjs';
import { captureConsole, waitIdle } from './helpers';

test.use({ launchOptions: { executablePath: chromiumPath(), args: ['--disable-webgl', '--disable-webgl2'] } });

const LESSON = '/lessons/02-energy-conservation.html';
const NO_GL = /needs WebGL2, which this browser has switched off or does not offer/;

test('without WebGL: a message on each GL widget, no uncaught error, and the plots still drawn', async ({ page }) => {
  const log = captureConsole(page);
  await page.goto(LESSON);
  // The browser really has no WebGL (else this test proves nothing).
  expect(await page.evaluate(() => document.createElement('canvas').getContext('webgl2') === null)).toBe(true);
  await waitIdle(page);
  for (const tag of ['pbr-material', 'pbr-furnace']) {
    const el = page.locator(tag).first();
    await el.scrollIntoViewIfNeeded();
    await expect(el.locator('.messages')).toContainText(NO_GL);
    await expect(el.locator('.messages')).toBeVisible();
  }
  // The SVG plots need no GL: curves are drawn, and the readouts have numbers.
  await page
    .locator('pbr-energy')
    .first()
    .evaluate((el) => (el as unknown as { ready: Promise<void> }).ready);
  expect(
    await page
      .locator('pbr-energy')
      .first()
      .evaluate((el) => el.shadowRoot!.querySelectorAll('svg.plot path').length),
  ).toBeGreaterThan(3);
  expect(
    await page
      .locator('pbr-lobe')
      .first()
      .evaluate((el) => el.shadowRoot!.querySelectorAll('svg.plot path').length),
  ).toBeGreaterThan(3);
  const facing = await page
    .locator('pbr-energy')
    .first()
    .evaluate((el) => (el as unknown as { readout: { single: { facing: number } } }).readout.single.facing);
  expect(facing).toBeGreaterThan(0);
  expect(facing).toBeLessThanOrEqual(1);
  // The material's own numbers work without a picture.
  expect(
    await page
      .locator('pbr-material')
      .first()
      .evaluate((el) => (el as unknown as { readout: { alpha: number } }).readout.alpha),
  ).toBeGreaterThan(0);
  expect(log.errors).toEqual([]);
  // One warning for the page, not one per widget.
  expect(log.warnings.filter((w) => /No WebGL2 here/.test(w))).toHaveLength(1);
});
