/**
 * Projector mode (src/site/projector.ts, src/site/projector.css): `?projector` turns it on and
 * `?projector=0` off, the header's toggle switches it by keyboard, the choice survives a reload,
 * and it makes the page's type, the widgets' type, the plot lines and the controls larger through
 * the widgets' --pbr-* custom properties. axe's colour-contrast rule passes on a lesson in both
 * modes.
 *
 * Tolerances: computed sizes are CSS px with fractional parts (17px x 1.3 = 22.1px), so ratios
 * are compared to 2 decimals (toBeCloseTo(x, 2): within 0.005); a checkbox's box after zoom is
 * snapped to layout px, so its ratio is allowed 0.05.
 */
import { expect, test, type Page } from '@playwright/test';
import { createRequire } from 'node:module';
import { waitIdle } from './helpers';

const LESSON = '/lessons/06-cook-torrance.html';
/** The factors projector.css sets: --pbr-text-scale and the page's type (root font size too), --pbr-line-scale, --pbr-control-scale. */
const TEXT_FACTOR = 1.3;
const LINE_FACTOR = 1.75;
const CONTROL_FACTOR = 1.4;

const require = createRequire(import.meta.url);

interface Sizes {
  /** The lesson body's font size (px). */
  body: number;
  /** <pbr-lobe>'s own font size (px): the widget's base text. */
  widgetText: number;
  /** <pbr-lobe>'s axis tick labels (px). */
  axisText: number;
  /** The lobe's total curve: its stroke width (px). */
  curveStroke: number;
  /** The first shown checkbox of a widget: its width (px); 1rem, then zoomed by --pbr-control-scale. */
  checkbox: number;
  /** The first shown slider of a widget: its width (px). */
  slider: number;
}

async function mode(page: Page): Promise<string | null> {
  return page.evaluate(() => document.documentElement.getAttribute('data-pbr-mode'));
}

async function sizes(page: Page): Promise<Sizes> {
  return page.evaluate(() => {
    const px = (el: Element | null | undefined, prop: 'fontSize' | 'strokeWidth') => {
      if (!el) throw new Error(`missing element for ${prop}`);
      return parseFloat(getComputedStyle(el)[prop]);
    };
    const lobe = document.querySelector('pbr-lobe')!;
    // The first shown one: a lesson's widget may keep some controls behind "More controls".
    const width = (sel: string) => {
      const shown = [...document.querySelectorAll('pbr-material, pbr-lobe, pbr-energy')]
        .flatMap((m) => [...m.shadowRoot!.querySelectorAll(sel)])
        .map((el) => el.getBoundingClientRect().width)
        .find((w) => w > 0);
      if (shown === undefined) throw new Error(`no ${sel} shown in a widget`);
      return shown;
    };
    return {
      body: px(document.body, 'fontSize'),
      widgetText: px(lobe, 'fontSize'),
      axisText: px(lobe.shadowRoot!.querySelector('.axis text, .grid text'), 'fontSize'),
      curveStroke: px(lobe.shadowRoot!.querySelector('.curve-total'), 'strokeWidth'),
      checkbox: width('input[type=checkbox]'),
      slider: width('input[type=range]'),
    };
  });
}

async function openLesson(page: Page, query = ''): Promise<void> {
  await page.goto(`${LESSON}${query}`);
  await waitIdle(page);
  await page.locator('pbr-lobe .curve-total').first().waitFor();
}

/** axe-core's colour-contrast rule alone, every impact: the violations' targets. */
async function contrastViolations(page: Page): Promise<string[]> {
  await page.addScriptTag({ path: require.resolve('axe-core/axe.min.js') });
  return page.evaluate(async () => {
    const axe = (
      window as unknown as {
        axe: { run: (ctx: Document, opts: object) => Promise<{ violations: { nodes: { target: string[]; failureSummary?: string }[] }[] }> };
      }
    ).axe;
    const result = await axe.run(document, { runOnly: { type: 'rule', values: ['color-contrast'] }, resultTypes: ['violations'] });
    return result.violations.flatMap((v) => v.nodes.map((n) => `${n.target.join(' ')}: ${n.failureSummary ?? ''}`));
  });
}

test('?projector enlarges the type, the plot lines, the widget text and the controls', async ({ page }) => {
  await openLesson(page, '?projector=0');
  expect(await mode(page)).toBeNull();
  const normal = await sizes(page);
  // The default look is the one the screenshot goldens hold.
  expect(normal).toMatchObject({ body: 17, widgetText: 14, axisText: 11, curveStroke: 2.4 });

  await openLesson(page, '?projector');
  expect(await mode(page)).toBe('projector');
  const big = await sizes(page);
  expect(big.body / normal.body).toBeCloseTo(TEXT_FACTOR, 2);
  expect(big.widgetText / normal.widgetText).toBeCloseTo(TEXT_FACTOR, 2);
  expect(big.axisText / normal.axisText).toBeCloseTo(TEXT_FACTOR, 2);
  expect(big.curveStroke / normal.curveStroke).toBeCloseTo(LINE_FACTOR, 2);
  // A checkbox is 1rem (the root grows by TEXT_FACTOR) zoomed by CONTROL_FACTOR.
  expect(Math.abs(big.checkbox / normal.checkbox - TEXT_FACTOR * CONTROL_FACTOR)).toBeLessThan(0.05);
  // The panel's columns widen with the text, so a slider keeps a usable track (zooming a slider
  // collapsed it to its thumb, about 20 px).
  expect(big.slider).toBeGreaterThan(0.8 * normal.slider);
});

test('the header toggle works by keyboard, says its state, and is remembered', async ({ page }) => {
  await openLesson(page, '?projector=0');
  const toggle = page.getByRole('button', { name: 'Projector mode' });
  await expect(toggle).toHaveAttribute('aria-pressed', 'false');
  // Tab order: the skip link, the site name, the toggle.
  for (let i = 0; i < 3; i++) await page.keyboard.press('Tab');
  await expect(toggle).toBeFocused();
  await page.keyboard.press('Enter');
  await expect(toggle).toHaveAttribute('aria-pressed', 'true');
  expect(await mode(page)).toBe('projector');

  // The toggle's choice outlives the link's ?projector=0: the parameter leaves the address.
  expect(new URL(page.url()).search).toBe('');
  await page.reload();
  await waitIdle(page);
  expect(await mode(page)).toBe('projector');
  await expect(toggle).toHaveAttribute('aria-pressed', 'true');

  await toggle.focus();
  await page.keyboard.press('Space');
  await expect(toggle).toHaveAttribute('aria-pressed', 'false');
  expect(await mode(page)).toBeNull();
  await page.reload();
  await waitIdle(page);
  expect(await mode(page)).toBeNull();
});

test('?projector is remembered on the next page; ?projector=0 turns it off and is remembered', async ({ page }) => {
  await page.goto('/?projector');
  await waitIdle(page);
  expect(await mode(page)).toBe('projector');
  await expect(page.getByRole('button', { name: 'Projector mode' })).toHaveAttribute('aria-pressed', 'true');
  await page.goto(LESSON);
  await waitIdle(page);
  expect(await mode(page)).toBe('projector');
  await page.goto(`${LESSON}?projector=0`);
  await waitIdle(page);
  expect(await mode(page)).toBeNull();
  await page.goto('/');
  await waitIdle(page);
  expect(await mode(page)).toBeNull();
  // Toggling drops ?projector from the address and keeps the fragment (a shared state, an anchor).
  await page.goto(`${LESSON}?projector#main`);
  await page.getByRole('button', { name: 'Projector mode' }).click();
  expect(await mode(page)).toBeNull();
  expect(new URL(page.url())).toMatchObject({ search: '', hash: '#main' });
});

for (const query of ['?projector=0', '?projector']) {
  test(`axe colour contrast passes on a lesson (${query})`, async ({ page }) => {
    await openLesson(page, query);
    expect(await contrastViolations(page)).toEqual([]);
  });
}
