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

/**
 * Figures stay with their words: in lesson 6 every equation factor a reader is asked to hover is
 * on the same screen as the sphere it changes (the sticky figure of .figure-beside), on a desktop
 * and on a phone. "In view" means the whole canvas is inside the viewport when the hover happens.
 */
for (const screen of [
  { name: 'desktop 1280x900', viewport: { width: 1280, height: 900 } },
  { name: 'phone 390x844', viewport: { width: 390, height: 844 } },
]) {
  test.describe(screen.name, () => {
    test.use({ viewport: screen.viewport });
    test('lesson 6: each hovered factor has its sphere in view, showing that factor', async ({ page }) => {
      await page.goto('/lessons/06-cook-torrance.html');
      const sphere = page.locator('.figure-beside > pbr-material');
      const terms = page.locator('.figure-beside .term-link[data-term]');
      const count = await terms.count();
      expect(count, 'the lesson links the factors of its equations').toBeGreaterThanOrEqual(6);
      for (let i = 0; i < count; i++) {
        const term = terms.nth(i);
        // Scrolled as a reader reads: the factor in the lower part of the screen, clear of a figure
        // stuck to the top (a wide equation also scrolls sideways to it).
        await term.evaluate((el) => {
          el.scrollIntoView({ block: 'center', inline: 'center' });
          window.scrollBy(0, el.getBoundingClientRect().top - innerHeight * 0.7);
        });
        // A point of the factor that the factor itself receives (KaTeX's layout boxes of a
        // neighbouring part can lie over a factor's centre): where a reader's pointer would rest.
        const point = await term.evaluate((el) => {
          for (const r of el.getClientRects()) {
            for (let fy = 0.5; fy > 0.05; fy -= 0.1) {
              for (let fx = 0.5; fx > 0.05; fx -= 0.1) {
                const x = r.left + fx * r.width;
                const y = r.top + fy * r.height;
                if (el.contains(document.elementFromPoint(x, y))) return { x, y };
              }
            }
          }
          return null;
        });
        expect(point, 'the factor can be pointed at').not.toBeNull();
        await page.mouse.move(point!.x, point!.y);
        const name = await term.getAttribute('data-term');
        await expect.poll(() => sphere.evaluate((el) => (el as unknown as { readout: { linkedTerm: string | null } }).readout.linkedTerm)).toBe(name);
        const inView = await sphere.evaluate((el) => {
          const r = el.shadowRoot!.querySelector('canvas')!.getBoundingClientRect();
          return r.top >= 0 && r.bottom <= innerHeight && r.left >= 0 && r.right <= innerWidth;
        });
        expect(inView, `the sphere is in view while "${name}" (factor ${i + 1}) is hovered`).toBe(true);
      }
    });
  });
}
