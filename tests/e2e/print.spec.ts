/**
 * A lesson printed (src/site/print.css, and the print block at the end of
 * src/widgets/base/widget.css inside every widget's shadow root): no controls, no page
 * navigation, the figures (canvases and SVG plots) kept at their size, the math kept as KaTeX
 * typeset it, and a PDF that holds the pictures as images and the math in KaTeX's fonts.
 * Lesson 2 has every widget but <pbr-ibl>: two spheres, a lobe plot, two energy plots, the furnace.
 */
import { inflateSync } from 'node:zlib';
import { expect, test, type Locator, type Page } from '@playwright/test';
import { captureConsole, waitIdle } from './helpers';

const LESSON = '/lessons/02-energy-conservation.html';
const WIDGETS = ['pbr-material', 'pbr-lobe', 'pbr-energy', 'pbr-furnace'] as const;
/** What only works on a screen, inside the widgets: control panels, buttons, inputs, selects. */
const SCREEN_ONLY = '.controls, .actions, button, input, select';

/** Open the lesson and let every widget draw, as a reader who scrolled through it before printing. */
async function openAndDraw(page: Page): Promise<void> {
  await page.goto(LESSON);
  // The furnace's progressive ground truth at its lesson settings takes minutes on SwiftShader;
  // fewer samples on a coarser grid converge in seconds, and print the same kind of figure.
  await page.evaluate(() => {
    const furnace = document.querySelector('pbr-furnace')!;
    furnace.setAttribute('samples', '16');
    furnace.setAttribute('resolution', '25');
  });
  for (const tag of WIDGETS) {
    const all = page.locator(tag);
    for (let i = 0; i < (await all.count()); i++) {
      await all.nth(i).scrollIntoViewIfNeeded();
      await waitIdle(page);
    }
  }
}

/** How many of the locator's elements are visible. */
async function visibleCount(l: Locator): Promise<number> {
  let n = 0;
  for (const el of await l.all()) if (await el.isVisible()) n++;
  return n;
}

/** Width and height of every element the locator finds (visible or not: hidden ones give 0 x 0). */
async function sizes(l: Locator): Promise<[number, number][]> {
  return Promise.all((await l.all()).map(async (el) => ((b) => [b?.width ?? 0, b?.height ?? 0] as [number, number])(await el.boundingBox())));
}

/** The figures of the page's widgets: every canvas and every plot (a hidden one, as the lobe's 3D view by default, measures 0 x 0 on screen and on paper). */
const figures = (page: Page) => page.locator(`${WIDGETS.join(', ')}`).locator('canvas, svg.plot');

/** The PDF's objects of a given /Subtype, and the font names it embeds, its streams inflated where compressed. */
function pdfSummary(pdf: Buffer): { images: number; fonts: string[] } {
  const text = pdf.toString('latin1');
  const parts = [text];
  // Skia writes object dictionaries in the clear; the font names may sit in compressed streams.
  for (const m of text.matchAll(/stream\r?\n/g)) {
    const start = m.index! + m[0].length;
    const end = text.indexOf('endstream', start);
    try {
      parts.push(inflateSync(pdf.subarray(start, end)).toString('latin1'));
    } catch {
      // not a Flate stream (an image's DCT data, say)
    }
  }
  const all = parts.join('\n');
  return {
    images: [...all.matchAll(/\/Subtype\s*\/Image/g)].length,
    fonts: [...new Set([...all.matchAll(/\/BaseFont\s*\/(?:[A-Z]{6}\+)?([\w-]+)/g)].map((m) => m[1]!))],
  };
}

test.describe('print', () => {
  test('printed, a lesson keeps its figures and math and loses every control and the navigation; its PDF too', async ({ page }) => {
    test.setTimeout(150_000);
    const log = captureConsole(page);
    await openAndDraw(page);
    const widgets = page.locator(WIDGETS.join(', '));
    // On screen the controls are there (so the check below can fail).
    expect(await visibleCount(widgets.locator(SCREEN_ONLY))).toBeGreaterThan(10);
    const onScreen = (await sizes(figures(page))).filter(([w, h]) => w > 0 && h > 0).length;
    expect(onScreen).toBeGreaterThanOrEqual(6);

    await page.emulateMedia({ media: 'print' });
    expect(await visibleCount(widgets.locator(SCREEN_ONLY))).toBe(0);
    await expect(page.locator('.lesson-nav')).toBeHidden();
    // Every figure that showed on screen still shows, with an area.
    const printed = await sizes(figures(page));
    expect(printed.filter(([w, h]) => w > 10 && h > 10).length).toBe(onScreen);
    // The spheres keep a real size beside the space their controls left.
    for (const [w] of await sizes(page.locator('pbr-material').locator('canvas'))) expect(w).toBeGreaterThan(150);
    // Math: KaTeX's HTML, visible, as many equations as on screen.
    const katex = page.locator('.katex');
    expect(await katex.count()).toBeGreaterThan(3);
    expect(await visibleCount(katex)).toBe(await katex.count());
    expect(await visibleCount(page.locator('.katex-display'))).toBeGreaterThan(0);
    expect(log.errors).toEqual([]);

    // The PDF (print media, as above) holds the figures as images and the math in KaTeX's fonts.
    const pdf = await page.pdf({ format: 'A4', printBackground: true });
    expect(pdf.subarray(0, 5).toString()).toBe('%PDF-');
    const { images, fonts } = pdfSummary(pdf);
    // Two spheres and the furnace are canvases, so images in the PDF (the plots are vectors).
    expect(images).toBeGreaterThanOrEqual(3);
    expect(fonts.some((f) => f.startsWith('KaTeX_Main'))).toBe(true);
    expect(fonts.some((f) => f.startsWith('KaTeX_Math'))).toBe(true);
  });

  test('printing draws the widgets the reader never scrolled to', async ({ page }) => {
    await page.goto(LESSON);
    await waitIdle(page);
    const last = page.locator('pbr-material').last();
    const pictures = () => last.evaluate((el) => window.__pbrRenderer!.stats.perWidget[(el as unknown as { renderId: string }).renderId]?.pictures ?? 0);
    // Below the fold, so not drawn yet (the check below could not fail otherwise).
    await expect(last).not.toBeInViewport();
    expect(await pictures()).toBe(0);
    await page.evaluate(() => window.dispatchEvent(new Event('beforeprint')));
    expect(await pictures()).toBeGreaterThan(0);
  });
});
