/**
 * Every lesson, as a reader meets it: the page loads with no console error, every widget on it
 * (<pbr-material>, <pbr-lobe>, <pbr-energy>, <pbr-furnace>, <pbr-ibl>, <pbr-playground>, whose
 * exercise starter compiles) is scrolled into view
 * (out-of-view widgets are not drawn) and shows no bad-input message (a wrong attribute in a
 * lesson shows up here), every <pbr-material> renders, there is one WebGL context whenever the
 * page has any widget, and axe-core finds no serious or critical violation. The lesson's first
 * material widget is a screenshot golden (what the reader sees first; byte-stable here).
 */
import { expect, test } from '@playwright/test';
import { readFileSync } from 'node:fs';
import path from 'node:path';
import { listLessons } from '../../src/site/lessons.ts';
import { captureConsole, contextCounts, countContexts, expectRendered, seriousAxeViolations, waitIdle } from './helpers';

const ROOT = path.resolve(import.meta.dirname, '../..');
const lessons = listLessons(path.join(ROOT, 'lessons'), ROOT);
/** Every custom element of src/widgets; each exposes `messages` (its bad-input messages). */
const WIDGET_TAGS = ['pbr-material', 'pbr-lobe', 'pbr-energy', 'pbr-furnace', 'pbr-ibl', 'pbr-playground'] as const;

/**
 * 120 s for a lesson, and 60 s more for each <pbr-ibl> or <pbr-furnace> on it: each converges a
 * progressive ground truth on SwiftShader when it scrolls in (lesson 9's three <pbr-ibl> take
 * about 65 s here on a quiet machine, twice that on a busy one; lesson 2 ran past 120 s in CI
 * when its furnace summed all its samples). The limits only have to catch a hang.
 */
function lessonTimeout(file: string): number {
  const text = readFileSync(file, 'utf8');
  const count = (tag: string) => text.split(`<${tag}`).length - 1;
  return 120_000 + 60_000 * (count('pbr-ibl') + count('pbr-furnace'));
}

/**
 * A <pbr-furnace> in view refines its ground truth until all its samples are in (1,024 a pixel
 * by default: minutes on SwiftShader on a slow day), and the page is not idle until then. What
 * this test checks needs only its first samples, so its furnaces stop at the fewest the schema
 * allows; tests/e2e/furnace-widget.spec.ts covers the sum itself.
 */
const FURNACE_TEST_SAMPLES = '16';

for (const lesson of lessons) {
  test(`${lesson.slug}: loads cleanly, widgets render, axe clean`, async ({ page }) => {
    test.setTimeout(lessonTimeout(lesson.absolute));
    const log = captureConsole(page);
    await countContexts(page);
    await page.goto(`/lessons/${lesson.slug}.html`);
    await page.evaluate((n) => {
      for (const f of document.querySelectorAll('pbr-furnace')) f.setAttribute('samples', n);
    }, FURNACE_TEST_SAMPLES);
    await waitIdle(page);
    await expect(page.getByRole('heading', { level: 1 })).toHaveText(lesson.title);
    // No other pbr-* tag: a misspelt widget tag would otherwise render nothing, unnoticed.
    const tags = await page.evaluate(() => [...new Set([...document.querySelectorAll('*')].map((el) => el.localName).filter((t) => t.startsWith('pbr-')))]);
    expect(
      tags.filter((t) => !(WIDGET_TAGS as readonly string[]).includes(t)),
      `unknown widget tags in ${lesson.slug}`,
    ).toEqual([]);
    let widgets = 0;
    for (const tag of WIDGET_TAGS) {
      const count = await page.locator(tag).count();
      widgets += count;
      for (let i = 0; i < count; i++) {
        const w = page.locator(tag).nth(i);
        await w.scrollIntoViewIfNeeded();
        await waitIdle(page);
        if (tag === 'pbr-material') {
          const sel = await w.evaluate((el) => {
            el.setAttribute('data-test-index', String([...document.querySelectorAll('pbr-material')].indexOf(el as never)));
            return `pbr-material[data-test-index="${el.getAttribute('data-test-index')}"]`;
          });
          await expectRendered(page, sel);
        }
        if (tag === 'pbr-playground') {
          // An exercise's starter has mistakes to find, but it compiles: the reader starts from a picture.
          await w.evaluate(
            (el) =>
              new Promise<void>((resolve) => {
                const poll = () => ((el as unknown as { readout: { attempts: number } }).readout.attempts > 0 ? resolve() : setTimeout(poll, 100));
                poll();
              }),
          );
          const r = await w.evaluate((el) => (el as unknown as { readout: { compiled: boolean; errors: unknown[] } }).readout);
          expect(r.compiled, `playground ${i} of ${lesson.slug}: ${JSON.stringify(r.errors)}`).toBe(true);
        }
        const messages = await w.evaluate((el) => (el as unknown as { messages: string[] }).messages);
        expect(Array.isArray(messages), `${tag} ${i} of ${lesson.slug} exposes messages`).toBe(true);
        expect(messages, `${tag} ${i} of ${lesson.slug}`).toEqual([]);
      }
    }
    if (widgets) expect((await contextCounts(page)).webgl).toBe(1);
    const count = await page.locator('pbr-material').count();
    if (count) {
      const first = page.locator('pbr-material').first();
      await first.scrollIntoViewIfNeeded();
      await waitIdle(page);
      await expect(first).toHaveScreenshot(`${lesson.slug}-first-widget.png`);
    }
    expect(await seriousAxeViolations(page)).toEqual([]);
    expect(log.errors).toEqual([]);
  });
}
