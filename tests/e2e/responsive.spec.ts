/**
 * The page stays responsive while a widget precomputes: every pass of <pbr-ibl>'s pipeline, the
 * DFG LUT and three.js's PMREM is drawn in frame-sized bands (src/gl/core/gpuSteps.ts), a
 * program's compile and first draw are waited for on a fence, the environment is decoded and
 * summed in a worker (src/gl/ibl/prepared.ts), and a frame either works or shows a picture.
 * Watched with the Long Tasks API; the pieces are checked to give what one draw gives.
 */
import { expect, test, type Page } from '@playwright/test';
import { captureConsole } from './helpers';
import { openIbl, waitConverged } from './helpers/ibl';
import type { compareLut, comparePmrem } from './fixtures/steps';

/**
 * The bar (issue "Hold up on anyone's page", item 3): no task over 100 ms on this machine. Shader
 * compiles are the exception the browser leaves us: Chromium translates and links GLSL on the
 * main thread at a program's first use, and SwiftShader has no KHR_parallel_shader_compile (the
 * split-sum program's link takes 130 to 150 ms here), so on a first visit a task that holds a
 * program's first use (a "pbr compile" or "pbr first draw" measure) may be longer.
 */
const LONG_TASK_MS = 100;
/**
 * What the test holds the page to: twice the 100 ms target on this machine at its usual speed,
 * scaled by how much slower the page's main thread is at the time (cpuSlowdown), and never below
 * twice the longest task of a plain redraw of the same converged widget in the same page (no
 * precomputation in it). SwiftShader draws on the CPU, and this machine's speed varies from day
 * to day (the same commit, 95bf756, had no task over 100 ms on 2026-12-16 and tasks of 101 to
 * 146 ms on 2026-12-17; CI on a slower day had one of 237 ms): work that is not banded (the
 * display's own draw) slows with it, so the bar follows it. It still fails each thing this test
 * was written against, each many times a frame's work: three.js's PMREM in one call (1 to 3 s),
 * a prefilter level or the irradiance pass in one draw, a program's compile and first draw in
 * the same task (300 to 700 ms; and no program may compile at all the second time, checked
 * below).
 */
const LONG_TASK_BAR_MS = 2 * LONG_TASK_MS;

/**
 * The CPU probe's median on this machine at its fastest (2 cores, 2026-12-17: medians of 36 to
 * 43 ms at the best moments, 53 to 118 ms at others, busy or not: the machine's speed itself
 * varies), the speed LONG_TASK_MS was set at.
 */
const PROBE_QUIET_MS = 40;

/**
 * How many times slower than PROBE_QUIET_MS a fixed piece of JavaScript runs on the page's main
 * thread now (the median of five runs; at least 1). A slow day or a busy machine slows the main
 * thread and SwiftShader's threads alike.
 */
async function cpuSlowdown(page: Page): Promise<number> {
  const runs = await page.evaluate(() => {
    const times: number[] = [];
    const data = new Float64Array(1 << 16);
    // Six runs; the first warms the JIT up and is dropped.
    for (let run = 0; run < 6; run++) {
      const t0 = performance.now();
      let acc = 0;
      for (let pass = 0; pass < 20; pass++) {
        for (let i = 0; i < data.length; i++) {
          data[i] = Math.sqrt(data[i]! + i) * 0.5 + Math.sin(i * 1e-3 + pass);
          acc += data[i]!;
        }
      }
      times.push(performance.now() - t0 + (acc === Number.POSITIVE_INFINITY ? 1 : 0));
    }
    return times.slice(1).sort((a, b) => a - b);
  });
  return Math.max(1, runs[2]! / PROBE_QUIET_MS);
}

/** The longest long task (0 when none) of three plain redraws of the page's converged widgets. */
async function redrawTaskMs(page: Page): Promise<number> {
  const from = await page.evaluate(() => performance.now());
  for (let i = 0; i < 3; i++) {
    await page.evaluate(async () => {
      window.__pbrRenderer!.invalidateAll();
      await window.__pbrRenderer!.idle();
    });
  }
  const { tasks } = await spans(page);
  return Math.max(0, ...tasks.filter((t) => t.start >= from).map(ms));
}

/** The bar for this page now, and what set it (for the failure message). */
async function longTaskBar(page: Page): Promise<{ bar: number; why: string; from: number }> {
  const from = await page.evaluate(() => performance.now());
  const slowdown = await cpuSlowdown(page);
  const redraw = await redrawTaskMs(page);
  const bar = Math.round(Math.max(LONG_TASK_BAR_MS * slowdown, 2 * redraw));
  return { from, bar, why: `main thread ${slowdown.toFixed(2)}x slower than usual, a plain redraw's longest task ${redraw} ms` };
}

interface Span {
  name: string;
  start: number;
  end: number;
}

/** Record the page's long tasks from the start (the Long Tasks API reports tasks over 50 ms). */
async function watchLongTasks(page: Page): Promise<void> {
  await page.addInitScript(() => {
    const tasks: { start: number; end: number }[] = [];
    (window as unknown as { __longTasks: typeof tasks }).__longTasks = tasks;
    new PerformanceObserver((list) => {
      for (const e of list.getEntries()) tasks.push({ start: e.startTime, end: e.startTime + e.duration });
    }).observe({ type: 'longtask', buffered: true });
  });
}

async function spans(page: Page): Promise<{ tasks: Span[]; measures: Span[] }> {
  return page.evaluate(() => ({
    tasks: (window as unknown as { __longTasks: { start: number; end: number }[] }).__longTasks.map((t) => ({ name: 'task', ...t })),
    measures: performance.getEntriesByType('measure').map((m) => ({ name: m.name, start: m.startTime, end: m.startTime + m.duration })),
  }));
}

const overlaps = (a: Span, b: Span) => a.start < b.end && b.start < a.end;
const ms = (t: Span) => Math.round(t.end - t.start);
/** A task, and the measures inside it (what it was doing), for the failure message. */
const describe = (t: Span, measures: Span[]) =>
  `${ms(t)} ms at ${Math.round(t.start)}: ${measures
    .filter((m) => overlaps(t, m) && m.end - m.start > 1)
    .map((m) => `${m.name} ${ms(m)}`)
    .join(', ')}`;

test.describe.configure({ mode: 'serial' });

test('no task over twice the 100 ms target (or twice a plain redraw) while <pbr-ibl> precomputes, bar a first use; none for a second environment', async ({
  page,
}) => {
  test.setTimeout(240_000);
  await watchLongTasks(page);
  const log = captureConsole(page);
  await openIbl(page, { environment: 'studio', 'ground-truth-samples': 16 });
  await waitConverged(page);
  const first = await spans(page);
  const { bar, why } = await longTaskBar(page);
  // From the first precomputation step (the page's own start-up, module evaluation, is not precomputing).
  const from = Math.min(...first.measures.filter((m) => m.name.startsWith('pbr ')).map((m) => m.start));
  const firstUses = first.measures.filter((m) => /^pbr (compile|first draw) /.test(m.name));
  expect(firstUses.length, 'programs warmed up on a fence before their first real draw').toBeGreaterThan(5);
  const long = first.tasks.filter((t) => t.end > from && ms(t) > bar);
  const unexplained = long.filter((t) => !firstUses.some((m) => overlaps(t, m)));
  expect(
    unexplained.map((t) => describe(t, first.measures)),
    `long tasks over ${bar} ms (${why}) without a program first use`,
  ).toEqual([]);
  // The environment was decoded and summed in the worker: no decode on the page's timeline.
  expect(first.measures.filter((m) => m.name.includes('EXR decode'))).toEqual([]);

  // Every program is compiled now: a new environment's whole precomputation, and its ground truth.
  const before = await page.evaluate(() => performance.now());
  await page.evaluate(() => ((document.getElementById('ibl') as HTMLElement & { environment: string }).environment = 'sky'));
  const r = await waitConverged(page);
  expect(r.params.environment).toBe('sky');
  const second = await spans(page);
  const after = await longTaskBar(page);
  const secondBar = Math.max(bar, after.bar);
  const longer = second.tasks.filter((t) => t.start > before && t.start < after.from && ms(t) > secondBar);
  expect(
    longer.map((t) => describe(t, second.measures)),
    `tasks over ${secondBar} ms (before: ${why}; after: ${after.why}) during the second precomputation`,
  ).toEqual([]);
  // The precomputation's programs were not made again (a view that scrolls into view may still warm its display mode up).
  const again = second.measures.filter((m) => m.start > before && /^pbr (compile|first draw) /.test(m.name) && !m.name.includes('display/'));
  expect(again.map((m) => m.name)).toEqual([]);
  expect(log.errors).toEqual([]);
});

test("three.js's PMREM drawn in bands is the PMREM one fromEquirectangular call makes, value for value", async ({ page }) => {
  test.setTimeout(180_000);
  await page.goto('/tests/e2e/fixtures/steps.html');
  const c = await page.evaluate(async () => {
    const m = (await import('/tests/e2e/fixtures/steps.ts' as string)) as { comparePmrem: typeof comparePmrem };
    return m.comparePmrem('sun-sky');
  });
  // Every level, far more steps than one per level and face: the bands were really split.
  expect(c.levels).toBeGreaterThan(5);
  expect(c.steps).toBeGreaterThan(6 * c.levels);
  expect(c.mean).toBeGreaterThan(0.01);
  // The same programs, uniforms, cameras and pixels: identical, not merely close.
  expect({ differing: c.differing, maxAbs: c.maxAbs }).toEqual({ differing: 0, maxAbs: 0 });
});

test('the DFG LUT drawn in bands is the LUT one draw of its shader makes', async ({ page }) => {
  await page.goto('/tests/e2e/fixtures/steps.html');
  const c = await page.evaluate(async () => {
    const m = (await import('/tests/e2e/fixtures/steps.ts' as string)) as { compareLut: typeof compareLut };
    return m.compareLut();
  });
  expect(c.steps).toBeGreaterThan(2);
  expect({ differing: c.differing, maxAbs: c.maxAbs }).toEqual({ differing: 0, maxAbs: 0 });
});
