/**
 * Every page fits its screen (issue 14, "What it must show"): on a phone (390 x 844) and at 200 %
 * zoom of a 1280 x 900 window, no page is wider than the viewport, no two pieces of text inside
 * a widget overlap, and a picked point's read-out sits in its own box, clear of the controls.
 *
 * 200 % zoom is emulated as what the browser gives the page when it zooms: half as many CSS
 * pixels (640 x 450) at twice the device pixels per CSS pixel (deviceScaleFactor 2). A
 * deviceScaleFactor alone does not change CSS pixels, so it would not test the layout.
 *
 * Fast on purpose (a slow CI machine runs it): one page load each, the layout read once the
 * widgets have built their shadow DOM; no waiting for any picture or ground truth.
 */
import { expect, test, type Page } from '@playwright/test';
import path from 'node:path';
import { listLessons } from '../../src/site/lessons.ts';
import { leafTextBoxes, overlappingPairs, type TextBox } from './helpers/layout';

const ROOT = path.resolve(import.meta.dirname, '../..');
const LESSONS = listLessons(path.join(ROOT, 'lessons'), ROOT).filter((l) => !l.draft);

/** Every page a reader can reach: the index, each lesson, the embed, reference and playground pages, the benchmark page. */
export const PAGES: readonly string[] = [
  '/',
  ...LESSONS.map((l) => `/lessons/${l.slug}.html`),
  '/embed.html',
  '/reference.html',
  '/playground.html',
  '/bench/index.html',
];

export const SCREENS = [
  { name: 'phone 390x844', viewport: { width: 390, height: 844 }, deviceScaleFactor: 3 },
  { name: '1280x900 at 200% zoom (640x450 CSS px, 2 device px each)', viewport: { width: 640, height: 450 }, deviceScaleFactor: 2 },
] as const;

/** Wait until every widget on the page is defined and has built its shadow root. */
async function widgetsBuilt(page: Page): Promise<void> {
  await page.waitForFunction(() =>
    [...document.querySelectorAll('*')].filter((el) => el.localName.startsWith('pbr-')).every((el) => customElements.get(el.localName) && el.shadowRoot),
  );
  await page.evaluate(() => new Promise((r) => requestAnimationFrame(() => requestAnimationFrame(r))));
}

async function horizontalOverflow(page: Page): Promise<{ scrollWidth: number; innerWidth: number; widest: string[] }> {
  return page.evaluate(() => {
    const innerWidth = window.innerWidth;
    // The elements that reach past the right edge, to name in a failure (light DOM and shadow
    // roots; not inside a box that scrolls sideways, whose content may be wider).
    const widest: string[] = [];
    const visit = (parent: Element | ShadowRoot, host: string) => {
      for (const el of parent.children) {
        const r = el.getBoundingClientRect();
        if (r.width > 0 && r.right > innerWidth + 1 && widest.length < 8)
          widest.push(`${host}${el.localName}.${[...el.classList].join('.')} right=${Math.round(r.right)}`);
        if (getComputedStyle(el).overflowX !== 'visible') continue;
        visit(el, host);
        if (el.shadowRoot) visit(el.shadowRoot, `${el.localName} > `);
      }
    };
    visit(document.documentElement, '');
    return { scrollWidth: document.documentElement.scrollWidth, innerWidth, widest };
  });
}

for (const screen of SCREENS) {
  test.describe(screen.name, () => {
    test.use({ viewport: screen.viewport, deviceScaleFactor: screen.deviceScaleFactor });
    for (const url of PAGES) {
      test(`${url}: no horizontal overflow, no overlapping text inside a widget`, async ({ page }) => {
        await page.goto(url);
        await widgetsBuilt(page);
        const o = await horizontalOverflow(page);
        expect(o.scrollWidth, `page wider than the viewport; past the edge: ${o.widest.join('; ')}`).toBeLessThanOrEqual(o.innerWidth);
        const boxes = await leafTextBoxes(page);
        expect(overlappingPairs(boxes).map(describePair), 'text boxes overlapping inside a widget').toEqual([]);
      });
    }
  });
}

const describePair = ([a, b]: [TextBox, TextBox]) => `${a.widget}: "${a.text}" over "${b.text}"`;

/** The pages whose first <pbr-material> has a pick read-out (not compact). */
const PICK_PAGES = ['/', '/lessons/06-cook-torrance.html'];

for (const screen of [...SCREENS, { name: 'desktop 1280x900', viewport: { width: 1280, height: 900 }, deviceScaleFactor: 1 }]) {
  test.describe(screen.name, () => {
    test.use({ viewport: screen.viewport, deviceScaleFactor: screen.deviceScaleFactor });
    for (const url of PICK_PAGES) {
      test(`${url}: the pick read-out has its own box, clear of the controls`, async ({ page }) => {
        await page.goto(url);
        await widgetsBuilt(page);
        const widget = page.locator('pbr-material:not([compact])').first();
        await widget.scrollIntoViewIfNeeded();
        // The centre of the sphere is on the surface at every size.
        const canvas = widget.locator('canvas');
        const box = (await canvas.boundingBox())!;
        await canvas.click({ position: { x: box.width / 2, y: box.height / 2 } });
        const pick = widget.locator('.pick');
        await expect(pick).toBeVisible();
        const geometry = await widget.evaluate((el) => {
          const root = el.shadowRoot!;
          const rect = (q: string) => root.querySelector(q)!.getBoundingClientRect().toJSON() as DOMRect;
          const p = root.querySelector<HTMLElement>('.pick')!;
          return {
            pick: rect('.pick'),
            controls: rect('.controls'),
            stage: rect('.stage'),
            spills: p.scrollWidth > p.clientWidth + 1,
          };
        });
        expect(geometry.spills, 'the read-out fits its box (no text past its right edge)').toBe(false);
        expect(intersects(geometry.pick, geometry.controls), 'read-out box clear of the controls').toBe(false);
        expect(intersects(geometry.pick, geometry.stage), 'read-out box clear of the picture').toBe(false);
        const boxes = await leafTextBoxes(page);
        expect(overlappingPairs(boxes).map(describePair), 'text overlapping after the pick').toEqual([]);
        await pick.screenshot({ path: test.info().outputPath('pick.png') });
      });
    }
  });
}

function intersects(a: DOMRect, b: DOMRect): boolean {
  return a.left < b.right - 1 && b.left < a.right - 1 && a.top < b.bottom - 1 && b.top < a.bottom - 1;
}
