/**
 * The plots read cleanly (issue 14, "Plots"): <pbr-energy>'s "lost: 1 − E" label is clear of
 * every drawn line and every other text, in both views and at several roughnesses; each energy
 * widget's headline says what its own view shows; and the pictures of a wrong/right pair line up
 * at the top whatever is written above or below them.
 */
import { expect, test, type Page } from '@playwright/test';
import type { PbrEnergy } from '../../src/widgets/energy/element.ts';
import { leafTextBoxes, overlappingPairs } from './helpers/layout';

const PLOTS = '/tests/e2e/pages/plots.html?only=energy';

/** Roughnesses from a thin band (0.3) to the widest (1), where curves cross the band's middle. */
const ROUGHNESSES = [0.3, 0.5, 0.75, 1];

/**
 * Points of every line drawn in each shown panel (curves, the E = 1 line, the roughness marker),
 * sampled every CSS pixel along it, and the lost label's box, in page pixels.
 */
async function labelAndLines(page: Page) {
  return page.evaluate(() => {
    const root = document.querySelector('#energy')!.shadowRoot!;
    return [...root.querySelectorAll<HTMLElement>('figure.panel:not([hidden])')].map((fig) => {
      const label = fig.querySelector('text.lost-label');
      const points: [number, number][] = [];
      for (const el of fig.querySelectorAll<SVGGeometryElement>('path.curve, line.full-line, line.current-line')) {
        const ctm = el.getScreenCTM()!;
        const len = el.getTotalLength();
        const perPx = len / Math.max(1, el.getBoundingClientRect().width + el.getBoundingClientRect().height);
        for (let s = 0; s <= len; s += Math.max(perPx, 1e-3)) {
          const p = new DOMPoint(el.getPointAtLength(s).x, el.getPointAtLength(s).y).matrixTransform(ctm);
          points.push([p.x, p.y]);
        }
      }
      const r = label?.getBoundingClientRect();
      return { panel: fig.className, label: r ? { left: r.left, top: r.top, right: r.right, bottom: r.bottom } : null, points };
    });
  });
}

test('the lost-energy label touches no curve, line or text, in both views and at several roughnesses', async ({ page }) => {
  await page.goto(PLOTS);
  const labelled: string[] = [];
  for (const view of ['albedo', 'average'] as const) {
    for (const roughness of ROUGHNESSES) {
      await page.evaluate(
        async ([v, r]) => {
          const e = document.querySelector<PbrEnergy>('#energy')!;
          e.setAttribute('view', v as string);
          e.setAttribute('roughness', String(r));
          await e.ready;
        },
        [view, roughness] as const,
      );
      for (const { panel, label, points } of await labelAndLines(page)) {
        if (!label) continue;
        labelled.push(`${view} ${roughness}`);
        const on = points.filter(([x, y]) => x >= label.left && x <= label.right && y >= label.top && y <= label.bottom);
        expect(on, `${panel} at roughness ${roughness}: line points inside the label`).toEqual([]);
      }
      const overlaps = overlappingPairs(await leafTextBoxes(page)).filter(([a, b]) => a.text.startsWith('lost: 1') || b.text.startsWith('lost: 1'));
      expect(overlaps, `${view} at roughness ${roughness}`).toEqual([]);
    }
  }
  // The band is wide enough for its label at roughness 1 in both views: the check above saw it.
  expect(labelled).toEqual(expect.arrayContaining(['albedo 1', 'average 1']));
});

test("lesson 2's two energy widgets: each headline says what its own plot shows", async ({ page }) => {
  await page.goto('/lessons/02-energy-conservation.html');
  const energy = page.locator('pbr-energy');
  await expect(energy).toHaveCount(2);
  await page.evaluate(() => Promise.all([...document.querySelectorAll<PbrEnergy>('pbr-energy')].map((e) => e.ready)));
  const [albedo, average] = await energy.evaluateAll((els) =>
    els.map((e) => ({ view: e.getAttribute('view'), text: e.shadowRoot!.querySelector('.headline')!.textContent! })),
  );
  expect([albedo!.view, average!.view]).toEqual(['albedo', 'average']);
  expect(albedo!.text).not.toBe(average!.text);
  // Each names its plot's quantity and not the other's.
  expect(albedo!.text).toContain('E(n·v = 1)');
  expect(albedo!.text).not.toContain('E_avg');
  expect(average!.text).toContain('E_avg');
  expect(average!.text).not.toContain('E(n·v');
});

/** Lessons with widgets side by side (<div class="widget-row">): wrong/right pairs, two plots. */
const PAIR_LESSONS = [
  '01-physically-based',
  '02-energy-conservation',
  '03-microfacets-and-d',
  '05-fresnel',
  '08-pbr-vs-blinn-phong',
  '10-normal-mapping',
  '11-common-mistakes',
];

/**
 * The page-y of each widget's picture in every pair of the page (the sphere's canvas, or the
 * first shown plot), each row scrolled into view first so its widgets are built.
 */
async function pairPictureTops(page: Page): Promise<{ row: number; tops: (number | null)[] }[]> {
  const rows = page.locator('.widget-row');
  const out: { row: number; tops: (number | null)[] }[] = [];
  for (let i = 0; i < (await rows.count()); i++) {
    const row = rows.nth(i);
    await row.scrollIntoViewIfNeeded();
    // A widget's picture: the first shown sphere canvas or plot of its shadow root.
    const topsNow = () =>
      row.evaluate((r) =>
        [...r.children].map((w) => {
          const shown = [...(w.shadowRoot?.querySelectorAll('.stage canvas, svg.plot') ?? [])].find((p) => p.getBoundingClientRect().height > 0);
          return shown ? shown.getBoundingClientRect().top + window.scrollY : null;
        }),
      );
    await expect.poll(async () => (await topsNow()).every((t) => t !== null), { message: `row ${i}: every widget shows a picture` }).toBe(true);
    // Wait for anything written over the pictures (an energy headline) to be final.
    await page.evaluate(() => Promise.all([...document.querySelectorAll<PbrEnergy>('pbr-energy')].map((e) => e.ready)));
    const tops = await topsNow();
    out.push({ row: i, tops });
  }
  return out;
}

test.describe('pairs at 1280 x 900', () => {
  test.use({ viewport: { width: 1280, height: 900 } });
  for (const slug of PAIR_LESSONS) {
    test(`${slug}: the pictures of each pair line up at the top`, async ({ page }) => {
      await page.goto(`/lessons/${slug}.html`);
      const rows = await pairPictureTops(page);
      expect(rows.length).toBeGreaterThan(0);
      for (const { row, tops } of rows) {
        const spread = Math.max(...(tops as number[])) - Math.min(...(tops as number[]));
        // Within 1 px: layout rounds each box to a device pixel; a misaligned pair is a line of text off.
        expect(spread, `row ${row}: tops ${tops.join(', ')}`).toBeLessThanOrEqual(1);
      }
    });
  }
});
