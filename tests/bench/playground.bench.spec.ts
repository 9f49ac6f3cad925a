/**
 * The playground benchmark (npm run bench; it asserts only that every run finished): on this
 * machine's WebGL (SwiftShader here), the time from a keystroke in the editor to the new picture,
 * split into the debounce, the driver's compile and link, three.js's program build, the warm-up
 * draw (the pipeline build, waited for with a fence) and the draw;
 * the time of one check run of an exercise; and the longest task while typing (the page must
 * stay responsive: the target is no task over 200 ms). Writes tests/bench/results/playground.json
 * and playground.md.
 */
import { test, type Page } from '@playwright/test';
import { mkdirSync, writeFileSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import type { PlaygroundReadout } from '../../src/widgets/playground/element.ts';
import { COMPILE_DEBOUNCE_MS } from '../../src/widgets/playground/constants.ts';

const here = dirname(fileURLToPath(import.meta.url));
const KEYSTROKES = 6;
const LONG_TASK_TARGET_MS = 200;

async function readout(page: Page, sel: string): Promise<PlaygroundReadout> {
  return page.evaluate((s) => JSON.parse(JSON.stringify((document.querySelector(s) as unknown as { readout: unknown }).readout)), sel);
}

/** In the page: the picture of a text typed after the last keystroke has been drawn. */
function pictureAfterKey(): boolean {
  const r = (document.querySelector('#pg') as unknown as { readout: PlaygroundReadout }).readout;
  return r.timings.pictureAt > (window as unknown as { __keyAt: number }).__keyAt;
}

const median = (xs: number[]) => [...xs].sort((a, b) => a - b)[Math.floor(xs.length / 2)] ?? Number.NaN;

test('playground benchmark: keystroke to picture, check run, long tasks while typing', async ({ page }) => {
  test.setTimeout(10 * 60_000);
  await page.setViewportSize({ width: 1280, height: 900 });
  await page.goto('/tests/e2e/fixtures/playground.html');
  await page.evaluate(() => localStorage.clear());
  await page.reload();
  await page.waitForFunction(() => ((document.querySelector('#pg') as unknown as { readout: PlaygroundReadout }).readout?.compiles ?? 0) > 0, null, {
    timeout: 120_000,
  });
  await page.evaluate(() => {
    const w = window as unknown as { __longTasks: number[]; __keyAt: number };
    w.__longTasks = [];
    new PerformanceObserver((list) => {
      for (const e of list.getEntries()) w.__longTasks.push(e.duration);
    }).observe({ type: 'longtask' });
    document.addEventListener('keydown', () => (w.__keyAt = performance.now()), true);
  });
  const content = page.locator('#pg').locator('.cm-content');
  const runs: { keyToPictureMs: number; driverMs: number; threeMs: number; warmMs: number; drawMs: number }[] = [];
  // A comment line to type into: every keystroke below makes a text the driver has not seen (no cached program).
  await content.click();
  await page.keyboard.press('Control+End');
  await page.keyboard.type('\n// ');
  await page.waitForFunction(pictureAfterKey, null, { timeout: 120_000 });
  for (let i = 0; i < KEYSTROKES; i++) {
    await page.waitForTimeout(COMPILE_DEBOUNCE_MS * 2);
    await page.keyboard.type(String(i % 10));
    // The picture of this keystroke's text: drawn after the key (a count of compiles could be met by the
    // previous keystroke's compile, still warming its program when this key is typed).
    await page.waitForFunction(pictureAfterKey, null, { timeout: 120_000 });
    await page.evaluate(() => window.__pbrRenderer!.idle());
    const r = await readout(page, '#pg');
    const keyAt = await page.evaluate(() => (window as unknown as { __keyAt: number }).__keyAt);
    runs.push({
      keyToPictureMs: r.timings.pictureAt - keyAt,
      driverMs: r.timings.driverMs,
      threeMs: r.timings.threeMs,
      warmMs: r.timings.warmMs,
      drawMs: r.timings.drawMs,
    });
  }
  // A typing burst: 40 characters at 60 ms each (a quick typist), then wait for the picture.
  await page.evaluate(() => ((window as unknown as { __longTasks: number[] }).__longTasks = []));
  await content.click();
  await page.keyboard.press('Control+End');
  await page.keyboard.type('\n// a comment typed at a steady pace, ok', { delay: 60 });
  await page.waitForTimeout(COMPILE_DEBOUNCE_MS * 4);
  await page.evaluate(() => window.__pbrRenderer!.idle());
  const longTasks = await page.evaluate(() => (window as unknown as { __longTasks: number[] }).__longTasks);

  // One check run of an exercise (its starter): the same widget, given the exercise.
  await page.evaluate(() => document.querySelector('#pg')!.setAttribute('exercise', 'fresnel-schlick'));
  await page.waitForFunction(() => (document.querySelector('#pg') as unknown as { readout: PlaygroundReadout }).readout.checks.length > 0, null, {
    timeout: 180_000,
  });
  const checksMs = (await readout(page, '#pg')).timings.checksMs;
  const renderer = await page.evaluate(() => {
    const gl = document.createElement('canvas').getContext('webgl2');
    const info = gl?.getExtension('WEBGL_debug_renderer_info');
    return info ? String(gl!.getParameter(info.UNMASKED_RENDERER_WEBGL)) : 'unknown';
  });

  const results = {
    renderer,
    debounceMs: COMPILE_DEBOUNCE_MS,
    keystrokes: runs,
    median: {
      keyToPictureMs: median(runs.map((r) => r.keyToPictureMs)),
      driverMs: median(runs.map((r) => r.driverMs)),
      threeMs: median(runs.map((r) => r.threeMs)),
      warmMs: median(runs.map((r) => r.warmMs)),
      drawMs: median(runs.map((r) => r.drawMs)),
    },
    checksMs,
    typing: { longTasks: longTasks.length, longestTaskMs: Math.max(0, ...longTasks), targetMs: LONG_TASK_TARGET_MS },
  };
  const dir = join(here, 'results');
  mkdirSync(dir, { recursive: true });
  writeFileSync(join(dir, 'playground.json'), `${JSON.stringify(results, null, 2)}\n`);
  const m = results.median;
  writeFileSync(
    join(dir, 'playground.md'),
    [
      `# Playground (${renderer})`,
      '',
      '| | median ms |',
      '| --- | --- |',
      `| keystroke to new picture | ${m.keyToPictureMs.toFixed(0)} |`,
      `| of which debounce | ${COMPILE_DEBOUNCE_MS} |`,
      `| driver compile and link (reader's text) | ${m.driverMs.toFixed(0)} |`,
      `| three.js program build | ${m.threeMs.toFixed(0)} |`,
      `| warm-up draw of the new program, waited for with a fence (SwiftShader builds its pipeline) | ${m.warmMs.toFixed(0)} |`,
      `| draw (two spheres, composite, read-back) | ${m.drawMs.toFixed(0)} |`,
      `| one check run (fresnel-schlick) | ${checksMs.toFixed(0)} |`,
      '',
      `Typing 40 characters at 60 ms each: ${longTasks.length} long tasks, the longest ${results.typing.longestTaskMs.toFixed(0)} ms (target: none over ${LONG_TASK_TARGET_MS} ms).`,
      '',
    ].join('\n'),
  );
  console.log(JSON.stringify(results.median), checksMs, results.typing);
});
