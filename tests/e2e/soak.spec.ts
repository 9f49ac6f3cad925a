/**
 * A long-lived single-page app mounts and unmounts every widget type, with interactions in
 * between: once the widgets are gone, the GL objects they made, the renderer's bookkeeping, the
 * shared drawing buffer and the JS heap return to where one mount and unmount left them. GL
 * objects are counted by wrapping the context's create and delete calls. The suite runs
 * PBR_SOAK_CYCLES cycles (4 by default, to fit CI); `npm run soak` runs 50 and prints the counts.
 */
import { expect, test, type Page } from '@playwright/test';
import { captureConsole, waitIdle } from './helpers';

const CYCLES = Number(process.env.PBR_SOAK_CYCLES ?? 4);
/** One widget tag only (PBR_SOAK_ONLY=pbr-lobe), to find which one a count comes from. */
const ONLY = process.env.PBR_SOAK_ONLY ?? '';
/** RELEASE_DELAY_MS (src/widgets/base/renderer.ts) and some: every release timer has run. */
const RELEASED_AFTER_MS = 1500;
const KINDS = ['Buffer', 'Texture', 'Framebuffer', 'Renderbuffer', 'VertexArray', 'Program'] as const;

type Counts = Record<(typeof KINDS)[number], number>;

async function countGlObjects(page: Page): Promise<void> {
  await page.addInitScript((kinds) => {
    const live: Record<string, number> = {};
    const made = new WeakSet<object>();
    const proto = WebGL2RenderingContext.prototype as unknown as Record<string, (...a: unknown[]) => unknown>;
    for (const kind of kinds) {
      live[kind] = 0;
      const create = proto[`create${kind}`]!;
      const remove = proto[`delete${kind}`]!;
      proto[`create${kind}`] = function (this: unknown, ...a: unknown[]) {
        const o = create.apply(this, a) as object | null;
        if (o) {
          made.add(o);
          live[kind]!++;
        }
        return o;
      };
      proto[`delete${kind}`] = function (this: unknown, o: unknown) {
        if (o && made.has(o as object)) {
          made.delete(o as object);
          live[kind]!--;
        }
        return remove.call(this, o);
      };
    }
    (window as unknown as { __gl: Record<string, number> }).__gl = live;
  }, KINDS);
}

interface Snapshot {
  gl: Counts;
  widgetsInStats: number;
  sharedCanvas: [number, number];
  heapBytes: number;
}

async function snapshot(page: Page): Promise<Snapshot> {
  const cdp = await page.context().newCDPSession(page);
  await cdp.send('HeapProfiler.collectGarbage');
  const { usedSize } = await cdp.send('Runtime.getHeapUsage');
  await cdp.detach();
  return page.evaluate((heapBytes) => {
    const r = window.__pbrRenderer!;
    const canvas = r.renderer.domElement;
    return {
      gl: { ...(window as unknown as { __gl: Counts }).__gl },
      widgetsInStats: Object.keys(r.stats.perWidget).length,
      sharedCanvas: [canvas.width, canvas.height] as [number, number],
      heapBytes,
    };
  }, usedSize);
}

/** Mount one of each widget, use each a little, wait until each has drawn, and remove them all (unless `keep`). */
async function cycle(page: Page, k: number, keep = false): Promise<void> {
  await page.evaluate(
    ([i, only]) => {
      const stage = document.querySelector('#stage')!;
      const all = [
        `<pbr-material roughness="0.${(i % 9) + 1}" style="width: 420px"></pbr-material>`,
        '<pbr-lobe view="both"></pbr-lobe>',
        '<pbr-energy></pbr-energy>',
        '<pbr-furnace samples="16" resolution="25"></pbr-furnace>',
        '<pbr-ibl ground-truth-samples="16" environment="studio"></pbr-ibl>',
      ];
      stage.innerHTML = all.filter((html) => !only || html.startsWith(`<${only}`)).join('');
    },
    [k, ONLY] as const,
  );
  await waitIdle(page);
  await page.evaluate(() => {
    const furnace = document.querySelector('pbr-furnace') as unknown as { ready: Promise<void> } | null;
    const ibl = document.querySelector('pbr-ibl') as unknown as { whenConverged(): Promise<void> } | null;
    return Promise.all([furnace?.ready, ibl?.whenConverged()]);
  });
  // Each widget drew (the split-sum image stands for <pbr-ibl>'s views).
  const drawn = await page.evaluate(() =>
    Object.entries(window.__pbrRenderer!.stats.perWidget)
      .filter(([k, w]) => (!k.includes('/') || k.endsWith('/split-sum') ? w.frames === 0 : false))
      .map(([k]) => k),
  );
  expect(drawn, 'widgets that never drew').toEqual([]);
  // Interactions: a slider, a property, the pointer over the picture.
  await page.evaluate(() => {
    const lobe = document.querySelector('pbr-lobe') as unknown as { roughness: number } | null;
    if (lobe) lobe.roughness = 0.3;
    const furnace = document.querySelector('pbr-furnace') as unknown as { metallic: number[] } | null;
    if (furnace) furnace.metallic = [0, 1];
  });
  if (await page.locator('pbr-material').count()) {
    await page.locator('pbr-material').getByRole('slider', { name: 'Roughness' }).press('ArrowRight');
    await page.locator('pbr-material canvas').hover();
  }
  await waitIdle(page);
  if (!keep) await clear(page);
}

async function clear(page: Page): Promise<void> {
  await page.evaluate(() => {
    document.querySelector('#stage')!.replaceChildren();
  });
}

test(`mount and unmount every widget ${CYCLES} times: GL objects, renderer bookkeeping, the shared canvas and the heap come back`, async ({ page }) => {
  // A cycle waits for <pbr-ibl> to converge, whose precomputation runs in frame-sized steps at
  // the machine's pace: 90 s a cycle leaves room for a slow day (on 2026-12-17 the 6 cycles took
  // 6.5 min, and 30 s a cycle was exceeded by the same commit that passed the day before).
  test.setTimeout(60_000 + (CYCLES + 2) * 90_000);
  const log = captureConsole(page);
  await countGlObjects(page);
  // Tall enough that every widget is in view (out of view, a widget does not draw).
  await page.setViewportSize({ width: 1200, height: 7000 });
  await page.goto('/tests/e2e/fixtures/soak.html');
  // The first cycle fills what the page shares and keeps (programs, the DFG LUT, the studio
  // environment's precomputation): the baselines are taken after it.
  await cycle(page, 0, true);
  const mounted = await snapshot(page);
  await clear(page);
  await page.waitForTimeout(RELEASED_AFTER_MS);
  const empty = await snapshot(page);
  // One more cycle before the baseline: V8 compiles and caches the most on the first repeats.
  await cycle(page, 1);
  await page.waitForTimeout(RELEASED_AFTER_MS);
  const baseline = await snapshot(page);
  expect(baseline.gl, 'a second mount makes nothing the first did not').toEqual(empty.gl);
  /** What one set of mounted widgets holds on the heap: what a leaked set would keep. */
  const setBytes = mounted.heapBytes - empty.heapBytes;
  for (let k = 2; k <= CYCLES + 1; k++) await cycle(page, k);
  await page.waitForTimeout(RELEASED_AFTER_MS);
  const after = await snapshot(page);
  const perCycle = (after.heapBytes - baseline.heapBytes) / CYCLES;
  console.log(
    `after 2 cycles: ${JSON.stringify(baseline)}\nafter ${CYCLES + 2}: ${JSON.stringify(after)}\n` +
      `heap: a mounted set ${(setBytes / 1024).toFixed(0)} kB, growth per cycle ${(perCycle / 1024).toFixed(0)} kB`,
  );
  // Exactly: every object a widget made is deleted when it is released.
  expect(after.gl).toEqual(baseline.gl);
  expect(after.widgetsInStats).toBe(0);
  expect(after.sharedCanvas).toEqual([1, 1]);
  // The heap: a set of widgets that stayed reachable would keep what a mounted set holds, every
  // cycle. Growth per cycle stays under a quarter of that (V8's own caches and the code later
  // cycles optimise grow it a little at first).
  expect(setBytes).toBeGreaterThan(0);
  expect(perCycle).toBeLessThan(setBytes / 4);
  expect(log.errors).toEqual([]);
});
