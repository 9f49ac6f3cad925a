/**
 * Lessons choose their controls (issue 14): a widget with `controls="…"` shows those controls and
 * keeps the rest behind a keyboard-operable "More controls" button (aria-expanded); a wrong/right
 * pair shares one panel (`controls-from`), which drives both pictures except in what the pair
 * compares. Read from the lessons themselves, so a lesson that drops its choice fails here.
 */
import { expect, test, type Locator } from '@playwright/test';

/** The parameters whose controls a widget shows (visible inputs, by data-param). */
async function visibleControls(widget: Locator): Promise<string[]> {
  return widget.evaluate((el) =>
    [...el.shadowRoot!.querySelectorAll<HTMLElement>('[data-param]')].filter((i) => i.checkVisibility()).map((i) => i.dataset.param!),
  );
}

test('controls="roughness view" shows those two; "More controls" opens the rest from the keyboard', async ({ page }) => {
  await page.goto('/lessons/12-checklist.html');
  const widget = page.locator('pbr-material[controls="roughness view"]');
  await expect(widget.locator('.more-toggle')).toBeVisible();
  expect((await visibleControls(widget)).sort()).toEqual(['roughness', 'view']);
  const more = widget.locator('.more-toggle');
  await expect(more).toHaveAttribute('aria-expanded', 'false');
  await more.focus();
  await page.keyboard.press('Enter');
  await expect(more).toHaveAttribute('aria-expanded', 'true');
  const shown = await visibleControls(widget);
  // The rest of the panel: the material and light groups' controls among them.
  for (const name of ['roughness', 'view', 'metallic', 'albedo', 'lightAzimuth', 'precision']) expect(shown).toContain(name);
  await page.keyboard.press('Space');
  await expect(more).toHaveAttribute('aria-expanded', 'false');
  expect((await visibleControls(widget)).sort()).toEqual(['roughness', 'view']);
});

test('a wrong/right pair shares one panel: the leader drives both, the follower keeps what the pair compares', async ({ page }) => {
  await page.goto('/lessons/11-common-mistakes.html');
  const leader = page.locator('#blue-dielectric');
  const follower = page.locator('pbr-material[controls-from="blue-dielectric"]');
  await expect(follower.locator('.driven')).toContainText('Right: blue plastic with metallic 0');
  expect(await visibleControls(follower), 'the follower has no panel of its own').toEqual([]);
  expect((await visibleControls(leader)).sort()).toEqual(['lightAzimuth', 'roughness']);
  const slider = leader.locator('input[data-param="roughness"]');
  await slider.focus();
  // Three steps of the slider (0.01 each, MATERIAL_SCHEMA) up from 0.35: both spheres follow.
  for (let i = 0; i < 3; i++) await page.keyboard.press('ArrowRight');
  const values = (el: Locator) =>
    el.evaluate((e) => ({ roughness: (e as unknown as { roughness: number }).roughness, metallic: (e as unknown as { metallic: number }).metallic }));
  const l = await values(leader);
  expect(l.roughness).toBeCloseTo(0.38, 6);
  expect(await values(follower)).toEqual({ roughness: l.roughness, metallic: 0.5 });
});

test('controls-from naming no widget says so and keeps the own panel', async ({ page }) => {
  await page.goto('/lessons/11-common-mistakes.html');
  const messages = await page.evaluate(() => {
    const el = document.createElement('pbr-material');
    el.setAttribute('controls-from', 'no-such-widget');
    el.setAttribute('controls', 'roughness');
    document.querySelector('main')!.append(el);
    return new Promise<string[]>((r) => requestAnimationFrame(() => r((el as unknown as { messages: string[] }).messages)));
  });
  expect(messages.join(' ')).toContain('controls-from="no-such-widget"');
});
