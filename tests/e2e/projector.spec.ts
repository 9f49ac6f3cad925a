/**
 * Projector mode (src/site/projector.ts, src/site/projector.css): `?projector` turns it on and
 * `?projector=0` off, the header's toggle switches it by keyboard, the choice survives a reload,
 * and it makes the page's type, the widgets' type, the plot lines and the controls larger through
 * the widgets' --pbr-* custom properties. axe's colour-contrast rule passes on a lesson in both
 * modes. The WebGL pictures follow the mode too (src/gl/core/canvasTheme.ts): the backdrop, the
 * heat maps and the 3D lobe's colours, live, and back to the same pixels; and a remembered mode is
 * set before the page's first frame (src/state/pageMode.ts), so a projector never shows the default
 * look first.
 *
 * Tolerances: computed sizes are CSS px with fractional parts (17px x 1.3 = 22.1px), so ratios
 * are compared to 2 decimals (toBeCloseTo(x, 2): within 0.005); a checkbox's box after zoom is
 * snapped to layout px, so its ratio is allowed 0.05.
 */
import { expect, test, type Page } from '@playwright/test';
import { createRequire } from 'node:module';
import { canvasPixels, waitIdle } from './helpers';
import type { ColorMap } from '../../src/color/colorMaps';
import { type CanvasTheme, DEFAULT_CANVAS_THEME, PROJECTOR_CANVAS_THEME } from '../../src/gl/core/canvasTheme';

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

const CANVASES = '/tests/e2e/fixtures/projector-canvases.html';
const WIDGETS = ['#m', '#f', '#l'] as const;

/** sRGB bytes of a '#rrggbb' colour. */
function bytes(hex: string): number[] {
  const n = Number.parseInt(hex.slice(1), 16);
  return [(n >> 16) & 255, (n >> 8) & 255, n & 255];
}

/** What each fixture widget shows that the theme decides: its canvas's corner (backdrop) pixel, the colour stops of its CSS colour bars. */
async function themed(page: Page): Promise<{ corners: number[][]; heatLegend: number[][]; keyView: number[]; keySurface: number[][] }> {
  return page.evaluate((widgets) => {
    const rgbs = (css: string) => [...css.matchAll(/rgb\((\d+),? (\d+),? (\d+)\)/g)].map((m) => [1, 2, 3].map((i) => Number(m[i])));
    const shadow = (sel: string) => document.querySelector(sel)!.shadowRoot!;
    const corners = widgets.map((sel) => {
      const canvas = shadow(sel).querySelector('canvas')!;
      return [...canvas.getContext('2d')!.getImageData(1, 1, 1, 1).data.slice(0, 3)];
    });
    const bg = (sel: string, part: string) =>
      getComputedStyle(shadow(sel).querySelector(part)!).backgroundImage || getComputedStyle(shadow(sel).querySelector(part)!).backgroundColor;
    return {
      corners,
      heatLegend: rgbs(bg('#f', '.legend .bar')),
      keyView: rgbs(getComputedStyle(shadow('#l').querySelector('.key-view')!).backgroundColor)[0]!,
      keySurface: rgbs(bg('#l', '.key-surface')),
    };
  }, WIDGETS);
}

/** A map's stops as the CSS gradient carries them (8-bit). */
const stopBytes = (map: ColorMap) => map.stops.map((c) => c.map((x) => Math.round(x * 255)));

async function expectTheme(page: Page, theme: CanvasTheme): Promise<void> {
  const t = await themed(page);
  // The backdrop is a clear colour through three.js's sRGB output: within 1 of the hex per channel (8-bit rounding).
  const want = bytes(theme.background);
  for (const c of t.corners) for (let i = 0; i < 3; i++) expect(Math.abs(c[i]! - want[i]!)).toBeLessThanOrEqual(1);
  expect(t.heatLegend).toEqual(stopBytes(theme.heat));
  expect(t.keySurface).toEqual(stopBytes(theme.surface));
  expect(t.keyView).toEqual(bytes(`#${theme.arrows.view.toString(16).padStart(6, '0')}`));
}

async function hashes(page: Page): Promise<number[]> {
  const out: number[] = [];
  for (const sel of WIDGETS) out.push((await canvasPixels(page, sel)).hash);
  return out;
}

async function openCanvases(page: Page, query: string): Promise<void> {
  // Tall enough for all three widgets: only what is in view is drawn.
  await page.setViewportSize({ width: 1280, height: 2600 });
  await page.goto(`${CANVASES}${query}`);
  await page.waitForFunction(() => customElements.get('pbr-lobe') !== undefined && customElements.get('pbr-furnace') !== undefined);
  await waitIdle(page);
  // The 3D lobe loads its GL part on first show: wait for its first frame, then for everything.
  await page.waitForFunction(() => Object.keys(window.__pbrRenderer?.stats.perWidget ?? {}).some((k) => k.endsWith('-3d')));
  await waitIdle(page);
}

test('the WebGL pictures follow the mode, live: light backdrop, projector colour maps and arrows, then the same pixels back', async ({ page }) => {
  test.setTimeout(120_000);
  await openCanvases(page, '?projector=0');
  await expectTheme(page, DEFAULT_CANVAS_THEME);
  const plain = await hashes(page);

  await page.getByRole('button', { name: 'Projector mode' }).click();
  await waitIdle(page);
  await expectTheme(page, PROJECTOR_CANVAS_THEME);
  const projected = await hashes(page);
  for (let i = 0; i < WIDGETS.length; i++) expect(projected[i], `${WIDGETS[i]} drew again`).not.toBe(plain[i]);

  // Nothing kept from the other mode: switching back gives the default pictures pixel for pixel.
  await page.getByRole('button', { name: 'Projector mode' }).click();
  await waitIdle(page);
  await expectTheme(page, DEFAULT_CANVAS_THEME);
  expect(await hashes(page)).toEqual(plain);
});

test('a page opened in projector mode draws its pictures in it from the first frame', async ({ page }) => {
  test.setTimeout(120_000);
  await openCanvases(page, '?projector');
  await expectTheme(page, PROJECTOR_CANVAS_THEME);
});

test('the playground draws in projector colours too: backdrop and difference scale', async ({ page }) => {
  test.setTimeout(120_000);
  await page.goto('/playground.html?projector');
  await waitIdle(page);
  const seen = await page.evaluate(() => {
    const root = document.querySelector('pbr-playground')!.shadowRoot!;
    const corner = [...root.querySelector('canvas')!.getContext('2d')!.getImageData(1, 1, 1, 1).data.slice(0, 3)];
    const bar = getComputedStyle(root.querySelector('.scale-bar')!).backgroundImage;
    return { corner, bar: [...bar.matchAll(/rgb\((\d+),? (\d+),? (\d+)\)/g)].map((m) => [1, 2, 3].map((i) => Number(m[i]))) };
  });
  const want = bytes(PROJECTOR_CANVAS_THEME.background);
  for (let i = 0; i < 3; i++) expect(Math.abs(seen.corner[i]! - want[i]!)).toBeLessThanOrEqual(1);
  expect(seen.bar).toEqual(stopBytes(PROJECTOR_CANVAS_THEME.error));
});

test('a remembered projector mode is set before the first frame of the page (no flash of the default look)', async ({ page }) => {
  await page.addInitScript(() => {
    localStorage.setItem('pbr-lab:mode', 'projector');
    // The mode as the first animation frame sees it: what the first paint shows.
    requestAnimationFrame(() => {
      (window as unknown as { firstFrameMode: string | null }).firstFrameMode = document.documentElement.getAttribute('data-pbr-mode');
    });
  });
  for (const url of [LESSON, '/', '/playground.html']) {
    await page.goto(url);
    await page.waitForFunction(() => 'firstFrameMode' in window);
    expect(await page.evaluate(() => (window as unknown as { firstFrameMode: string | null }).firstFrameMode), url).toBe('projector');
  }
});
