/**
 * Smoke: the index renders its Cook-Torrance sphere (three.js, GLSL3 ShaderMaterial) into a
 * non-blank canvas, lists the lessons, and logs no console error; the sample lesson too.
 */
import { expect, test } from '@playwright/test';
import path from 'node:path';
import { lessonUrl, listLessons, publishedLessons } from '../../src/site/lessons.ts';
import { captureConsole, countContexts, contextCounts, expectRendered, waitIdle } from './helpers';

test('index: live sphere renders, lessons listed, no console errors', async ({ page }) => {
  const log = captureConsole(page);
  await countContexts(page);
  await page.goto('/');
  const stats = await waitIdle(page);
  await expectRendered(page, '#hero');
  expect(stats.perWidget['hero']?.frames).toBe(1);
  // three.js compiled the material as a GLSL3 program: WebGL2 context, one program.
  const isGLSL3 = await page.evaluate(() => {
    const r = window.__pbrRenderer!.renderer;
    return r.capabilities.isWebGL2 && r.info.programs!.length === 1;
  });
  expect(isGLSL3).toBe(true);
  expect((await contextCounts(page)).webgl).toBe(1);
  await expect(page.getByRole('heading', { name: 'Lessons' })).toBeVisible();
  expect(log.errors).toEqual([]);
});

test('index lists published lessons in order and no drafts', async ({ page }) => {
  await page.goto('/');
  const links = page.locator('.lesson-list a');
  const hrefs = await links.evaluateAll((as) => as.map((a) => a.getAttribute('href')!));
  expect(hrefs).not.toContain('lessons/00-sample.html');
  const numbers = hrefs.map((h) => Number(/lessons\/(\d\d)-/.exec(h)?.[1]));
  // Not vacuous: an empty list, or links whose number did not parse (NaN), would sort "fine".
  expect(numbers.length).toBeGreaterThan(0);
  expect(numbers.every(Number.isFinite), `hrefs: ${hrefs.join(', ')}`).toBe(true);
  expect(numbers).toEqual([...numbers].sort((x, y) => x - y));
  // Exactly the published lessons of lessons/, in their order (drafts excluded).
  const root = path.resolve(import.meta.dirname, '../..');
  expect(hrefs).toEqual(publishedLessons(listLessons(path.join(root, 'lessons'), root)).map((l) => lessonUrl(l.slug)));
});

test('sample lesson: math typeset at build time, widgets render, no console errors', async ({ page }) => {
  const log = captureConsole(page);
  await page.goto('/lessons/00-sample.html');
  await waitIdle(page);
  await expectRendered(page, '#sample-a');
  // KaTeX output is in the HTML the server sent (not typeset in the browser).
  const html = await (await page.request.get('/lessons/00-sample.html')).text();
  expect(html).toContain('class="katex-display"');
  expect(html).toContain('data-term="D"');
  expect(html).toContain('<details class="answer">');
  expect(html).toContain('export function srgbToLinear');
  expect(log.errors).toEqual([]);
});
