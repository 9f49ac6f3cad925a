/**
 * Accessibility: axe-core finds no serious or critical violation on the index and the sample
 * lesson (widgets, equation buttons, picked-point panel and bad-input messages included), and
 * the widget is operable with the keyboard alone.
 */
import { expect, test } from '@playwright/test';
import { seriousAxeViolations, waitIdle } from './helpers';

for (const [name, url] of [
  ['index', '/'],
  ['sample lesson', '/lessons/00-sample.html'],
  ['bad input', '/tests/e2e/fixtures/bad.html'],
] as const) {
  test(`axe: no serious or critical violations on the ${name}`, async ({ page }) => {
    await page.goto(url);
    await waitIdle(page);
    expect(await seriousAxeViolations(page)).toEqual([]);
  });
}

test('axe: clean with the picked-point panel open and a term isolated', async ({ page }) => {
  await page.goto('/lessons/00-sample.html');
  await waitIdle(page);
  await page.locator('#sample-a canvas').click({ position: { x: 150, y: 150 } });
  await page.getByRole('button', { name: 'Show D, the normal distribution alone' }).first().click();
  await expect(page.locator('#sample-a').getByRole('region', { name: 'Picked point' })).toBeVisible();
  expect(await seriousAxeViolations(page)).toEqual([]);
});

test('keyboard only: tab to the canvas, move the light, pick, read the panel', async ({ page }) => {
  await page.goto('/tests/e2e/fixtures/two.html');
  await waitIdle(page);
  // The canvas is the first focusable thing in widget #a.
  await page.keyboard.press('Tab');
  const focused = await page.evaluate(() => document.activeElement?.shadowRoot?.activeElement?.tagName);
  expect(focused).toBe('CANVAS');
  await page.keyboard.press('ArrowUp');
  await page.keyboard.press('Enter');
  const panel = page.locator('#a').getByRole('region', { name: 'Picked point' });
  await expect(panel).toBeVisible();
  await expect(panel.getByRole('row', { name: /^n·l, n·v/ })).toBeVisible();
  // Sliders announce their value with units.
  await expect(page.locator('#a').getByRole('slider', { name: 'Light intensity' })).toHaveAttribute('aria-valuetext', '3.0 W/m²');
  await expect(page.locator('#a').getByRole('slider', { name: 'Light elevation' })).toHaveAttribute('aria-valuetext', '40 °');
});

test.describe('reduced motion', () => {
  test.use({ colorScheme: 'light', reducedMotion: 'reduce' });
  test('no transitions run when the reader prefers reduced motion', async ({ page }) => {
    await page.goto('/lessons/00-sample.html');
    await waitIdle(page);
    const durations = await page.evaluate(() =>
      [...document.querySelectorAll('.term-link, .term-buttons button')].map((el) => getComputedStyle(el).transitionDuration),
    );
    expect(durations.length).toBeGreaterThan(0);
    expect(durations.every((d) => d.split(',').every((x) => parseFloat(x) === 0))).toBe(true);
  });
});
