/**
 * Every lesson, as a reader meets it: the page loads with no console error, every
 * <pbr-material> on it renders (each is scrolled into view, since out-of-view widgets are not
 * drawn) and shows no bad-input message (a wrong attribute in a lesson shows up here), there is
 * one WebGL context, and axe-core finds no serious or critical violation. The lesson's first
 * material widget is a screenshot golden (what the reader sees first; byte-stable here).
 */
import { expect, test } from '@playwright/test';
import path from 'node:path';
import { listLessons } from '../../src/site/lessons.ts';
import { captureConsole, contextCounts, countContexts, expectRendered, seriousAxeViolations, waitIdle } from './helpers';

const ROOT = path.resolve(import.meta.dirname, '../..');
const lessons = listLessons(path.join(ROOT, 'lessons'), ROOT);

for (const lesson of lessons) {
  test(`${lesson.slug}: loads cleanly, widgets render, axe clean`, async ({ page }) => {
    test.setTimeout(120_000);
    const log = captureConsole(page);
    await countContexts(page);
    await page.goto(`/lessons/${lesson.slug}.html`);
    await waitIdle(page);
    await expect(page.getByRole('heading', { level: 1 })).toHaveText(lesson.title);
    const count = await page.locator('pbr-material').count();
    for (let i = 0; i < count; i++) {
      const w = page.locator('pbr-material').nth(i);
      await w.scrollIntoViewIfNeeded();
      await waitIdle(page);
      const sel = await w.evaluate((el) => {
        el.setAttribute('data-test-index', String([...document.querySelectorAll("pbr-material")].indexOf(el as never)));
        return `pbr-material[data-test-index="${el.getAttribute('data-test-index')}"]`;
      });
      await expectRendered(page, sel);
      const messages = await w.evaluate((el) => (el as unknown as { messages: string[] }).messages);
      expect(messages, `widget ${i} of ${lesson.slug}`).toEqual([]);
    }
    if (count) expect((await contextCounts(page)).webgl).toBe(1);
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
