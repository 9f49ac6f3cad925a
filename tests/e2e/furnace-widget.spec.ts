/**
 * <pbr-furnace> on the GPU (SwiftShader here), as a person uses it: the numbers it reads back
 * from its float targets against the TS reference (directionalAlbedo by quadrature, computed
 * here in Node), the GPU ground truth against its TS twin, the DFG LUT's exact edges, one WebGL
 * context and no draws once converged, controls, keyboard and accessibility, bad attributes,
 * and screenshot goldens.
 */
import { expect, test, type Page } from '@playwright/test';
import { directionalAlbedo, splitSum, tableNdotV, tableRoughness, type Model } from '../../src/brdf/index.ts';
import type { FurnaceReadout, PbrFurnace, SpherePixelValues } from '../../src/widgets/furnace/element.ts';
import { captureConsole, contextCounts, countContexts, seriousAxeViolations, stats, waitIdle } from './helpers';

const PAGE = '/tests/e2e/pages/furnace.html';
/** The bars: compensated white metal within 0.005 of 1; uncompensated truth within 0.01 of E(n.v). */
const COMPENSATED_BAR = 0.005;
const UNCOMPENSATED_BAR = 0.01;
const ROUGHNESS = [0.05, 0.25, 0.5, 0.75, 1];

declare global {
  interface Window {
    __dfg: { read: (geometry: string, size?: number) => number[]; same: (geometry: string) => boolean; generations: () => number };
  }
}

async function open(page: Page, query: string): Promise<FurnaceReadout> {
  await page.goto(`${PAGE}?${query}`);
  await page.waitForFunction(() => customElements.get('pbr-furnace') !== undefined && document.querySelector('#furnace') !== null);
  return settled(page);
}

async function settled(page: Page, id = '#furnace'): Promise<FurnaceReadout> {
  await page.evaluate((sel) => document.querySelector<PbrFurnace>(sel)!.ready, id);
  return page.evaluate((sel) => JSON.parse(JSON.stringify(document.querySelector<PbrFurnace>(sel)!.readout)) as FurnaceReadout, id);
}

async function pixels(page: Page, index: number): Promise<SpherePixelValues> {
  return page.evaluate((i) => document.querySelector<PbrFurnace>('#furnace')!.pixelValues(i)!, index);
}

/** directionalAlbedo at each pixel's n.v (the sphere repeats n.v values: computed once each). */
function albedoAt(NdotV: number[], roughness: number, model: Model): number[] {
  const cache = new Map<number, number>();
  return NdotV.map((mu) => {
    let e = cache.get(mu);
    if (e === undefined) {
      e = directionalAlbedo(mu, roughness, model);
      cache.set(mu, e);
    }
    return e;
  });
}

test.describe('white metal', () => {
  test('with compensation: ground truth and fast path read 1.000 +/- 0.005 at every pixel, roughness 0.05 to 1', async ({ page }) => {
    // 1024 samples a pixel on SwiftShader: 58 s in one clean run on 2026-12-17 and over 120 s in
    // the next, on the same machine and code. The limit only has to catch a hang.
    test.setTimeout(300_000);
    const r = await open(page, 'samples=1024&multi-scatter');
    expect(r.converged).toBe(true);
    expect(r.samples).toBe(1024);
    // The picture is refreshed at most every PRESENT_INTERVAL_MS while the sum grows (plus the
    // first and the last), however many batches that took: on this machine about 1 frame in 6.
    const [elapsed, interval] = await page.evaluate(
      async (url) => [performance.now(), (await import(url)).PRESENT_INTERVAL_MS as number],
      '/src/gl/furnace/progressive.ts',
    );
    const { frames, pictures } = (await stats(page)).perWidget['furnace']!;
    expect(pictures).toBeGreaterThanOrEqual(2);
    expect(pictures, `${pictures} pictures in ${frames} frames over ${Math.round(elapsed)} ms`).toBeLessThanOrEqual(2 + Math.ceil(elapsed / interval));
    expect(r.spheres.map((s) => s.roughness)).toEqual(ROUGHNESS);
    for (const s of r.spheres) {
      expect(s.compensated).toBe(true);
      expect([s.albedo, s.metallic]).toEqual(['#ffffff', 1]);
      for (const [which, e] of [
        ['truth', s.truth],
        ['fast', s.fast],
      ] as const) {
        // min and max run over every pixel of the sphere, n.v from 1 down to the rim's.
        for (const [what, x] of Object.entries(e)) expect(Math.abs(x - 1), `r=${s.roughness} ${which}.${what} = ${x}`).toBeLessThanOrEqual(COMPENSATED_BAR);
      }
    }
    console.log(
      r.spheres
        .map((s) => `r=${s.roughness}: truth ${s.truth.min.toFixed(4)}..${s.truth.max.toFixed(4)}, fast ${s.fast.min.toFixed(4)}..${s.fast.max.toFixed(4)}`)
        .join('\n'),
    );
  });

  test("without compensation: the ground truth is directionalAlbedo at each pixel's n.v, and the GPU is its TS twin", async ({ page }) => {
    test.setTimeout(120_000);
    const r = await open(page, 'samples=1024');
    const model: Model = { geometry: 'schlick-ggx', multiScatter: false };
    for (const [index, s] of r.spheres.entries()) {
      expect(s.compensated).toBe(false);
      // Centre: n.v = 1. 2e-3 is the estimator's worst error at 1024 samples (5e-4 RMS) with
      // room for SwiftShader's sin/cos (2e-4); 1 - ln 2 at r = 1 is missed by 0.03 with a
      // LUT addressed at texel centres and by 0.1 with the wrong G.
      expect(Math.abs(s.truth.centre - directionalAlbedo(1, s.roughness, model)), `r=${s.roughness} truth.centre`).toBeLessThan(2e-3);
      const px = await pixels(page, index);
      const reference = albedoAt(px.NdotV, s.roughness, model);
      let worstTruth = 0;
      let worstFast = 0;
      for (const [k, t] of px.truth.entries()) worstTruth = Math.max(worstTruth, Math.abs(t - reference[k]!));
      for (const [k, f] of px.fast.entries()) worstFast = Math.max(worstFast, Math.abs(f - reference[k]!));
      console.log(
        `r=${s.roughness}: ${px.truth.length} pixels, n.v ${Math.min(...px.NdotV).toFixed(3)}..1, worst |truth - E| ${worstTruth.toExponential(2)}, |fast - E| ${worstFast.toExponential(2)}`,
      );
      expect(worstTruth, `r=${s.roughness} truth vs directionalAlbedo`).toBeLessThan(UNCOMPENSATED_BAR);
      // The fast path is a 128^2 LUT of the clipped VNDF rule at 256 evaluations per texel:
      // error about 1e-3, measured by npm run bench (tests/gpu/lut.spec.ts holds it to 2e-3), plus
      // bilinear interpolation, < 6e-4 on this sphere's n.v range.
      expect(worstFast, `r=${s.roughness} fast vs directionalAlbedo`).toBeLessThan(3e-3);
    }
    // The lesson's observation: at roughness 1 the rim is brighter than the centre (0.31).
    const rough = r.spheres[4]!;
    expect(rough.truth.max - rough.truth.centre).toBeGreaterThan(0.2);

    // GPU ground truth = its TS twin (src/gl/furnace/estimator.ts) at the same points, pixel by
    // pixel. They differ by SwiftShader's sin/cos (~2e-4 in each direction, correlated over the
    // samples: a few 1e-4 in the mean) and by samples that lie within that error of the horizon,
    // which one side counts and the other not (each worth at most 1 / N, here 1e-3): so most
    // pixels must agree to 5e-4 and every pixel to 5e-4 + 2 / N.
    const twin = await page.evaluate(async () => {
      const est = await import('/src/gl/furnace/estimator.ts' as string);
      const lay = await import('/src/gl/furnace/layout.ts' as string);
      const el = document.querySelector<PbrFurnace>('#furnace')!;
      const R = el.readout;
      const list = lay.spherePixels(R.cell) as { x: number; y: number; n: [number, number, number] }[];
      const diffs: number[] = [];
      for (const column of [0, 2, 4]) {
        const values = el.pixelValues(column)!;
        for (let k = 0; k < list.length; k += 61) {
          const p = list[k]!;
          const keys = est.furnaceScrambleKeys(column * R.cell + p.x, p.y, R.spheres.length * R.cell);
          const e = est.estimatePixel({ albedo: [1, 1, 1], metallic: 1, roughness: R.spheres[column]!.roughness }, p.n, [0, 0, 1], keys, 0, R.samples, {});
          diffs.push(Math.abs(values.truth[k]! - e.sum[0] / R.samples));
        }
      }
      return { diffs, samples: R.samples };
    });
    const close = twin.diffs.filter((d) => d <= 5e-4).length / twin.diffs.length;
    console.log(`GPU vs TS twin: ${twin.diffs.length} pixels, worst ${Math.max(...twin.diffs).toExponential(2)}, ${(100 * close).toFixed(0)}% within 5e-4`);
    expect(close).toBeGreaterThanOrEqual(0.9);
    expect(Math.max(...twin.diffs)).toBeLessThan(5e-4 + 2 / twin.samples);
  });

  test('the DFG LUT is generated once per geometry, shared, and read at its exact edges', async ({ page }) => {
    test.setTimeout(90_000);
    const r = await open(page, 'samples=16&roughness=1&resolution=25');
    const size = 128;
    const lut = await page.evaluate((n) => window.__dfg.read('schlick-ggx', n), size);
    expect(lut.length).toBe(size * size * 2);
    // Row j = roughness j / (N - 1), column i = n.v i / (N - 1), as the TS tables: nodes against
    // the quadrature (the clipped VNDF rule, 256 evaluations per texel: about 1e-3, measured by
    // npm run bench; tests/gpu/lut.spec.ts holds it to 2e-3).
    for (const [i, j] of [
      [size - 1, size - 1],
      [0, size - 1],
      [size - 1, 0],
      [64, 32],
      [10, 100],
      [127, 13],
    ] as const) {
      const { scale, bias } = splitSum(tableNdotV(i, size), tableRoughness(j, size));
      const k = (j * size + i) * 2;
      expect(Math.abs(lut[k]! - scale), `scale at (${i}, ${j})`).toBeLessThan(2e-3);
      expect(Math.abs(lut[k + 1]! - bias), `bias at (${i}, ${j})`).toBeLessThan(2e-3);
    }
    // The fast path's centre pixel (n.v = 1) of the roughness-1 sphere is the last texel itself
    // (F0 = 1: scale + bias), not a blend with its neighbour: the addressing reaches the edge.
    // fp32 texel values and filter weights: equal to 1e-6.
    const last = ((size - 1) * size + size - 1) * 2;
    expect(Math.abs(r.spheres[0]!.fast.centre - (lut[last]! + lut[last + 1]!))).toBeLessThan(1e-6);
    expect(Math.abs(r.spheres[0]!.fast.centre - (1 - Math.LN2))).toBeLessThan(2e-3);
    // Between the edges: the fast path at each pixel's n.v is the LUT interpolated at
    // x = n.v (N - 1) (texel centres at the nodes), row N - 1 (r = 1 is the last node row).
    // Addressed at texel centres without the remap (x = n.v N - 1/2), it would read a different
    // blend; the pixels below are where the two differ by more than 1e-3.
    const px = await pixels(page, 0);
    const E = (i: number) => lut[((size - 1) * size + i) * 2]! + lut[((size - 1) * size + i) * 2 + 1]!;
    const at = (x: number) => {
      const c = Math.min(size - 1, Math.max(0, x));
      const i0 = Math.min(size - 2, Math.floor(c));
      return E(i0) + (E(i0 + 1) - E(i0)) * (c - i0);
    };
    let compared = 0;
    px.NdotV.forEach((mu, k) => {
      const right = at(mu * (size - 1));
      const wrong = at(mu * size - 0.5);
      if (Math.abs(right - wrong) < 1e-3) return;
      compared++;
      // Filter weights and fp32 n.v: 1e-4 (SwiftShader measures ~1e-6; GPUs with 8-bit weights
      // err by up to 1/512 of a neighbour difference, < 1e-4 here).
      expect(Math.abs(px.fast[k]! - right), `n.v=${mu}`).toBeLessThan(1e-4);
    });
    expect(compared, 'pixels where the addressing shows').toBeGreaterThanOrEqual(8);
    expect(await page.evaluate(() => window.__dfg.same('schlick-ggx'))).toBe(true);
    expect(await page.evaluate(() => window.__dfg.generations())).toBe(1);
    // Another geometry model: its own LUT (a LUT must match the shader's G), generated once.
    await page.evaluate(() => {
      document.querySelector<PbrFurnace>('#furnace')!.geometry = 'smith-height-correlated';
    });
    const hc = await settled(page);
    expect(await page.evaluate(() => window.__dfg.generations())).toBe(2);
    // Height-correlated Smith at r = 1, n.v = 1 is 1 - ln 2 as well (REFERENCES: every G).
    expect(Math.abs(hc.spheres[0]!.fast.centre - (1 - Math.LN2))).toBeLessThan(2e-3);
  });
});

test('one WebGL context for two furnaces, progressive with the count shown, then zero draws while idle', async ({ page }) => {
  test.setTimeout(90_000);
  await countContexts(page);
  const log = captureConsole(page);
  await page.goto(`${PAGE}?count=2&samples=256&resolution=25`);
  await page.waitForFunction(() => customElements.get('pbr-furnace') !== undefined && document.querySelector('#furnace-1') !== null);
  // While it integrates: the title and the progress line show the running count.
  const during = await page.evaluate(
    () =>
      new Promise<{ samples: number; title: string; progress: string }>((resolve) => {
        const el = document.querySelector<PbrFurnace>('#furnace')!;
        const poll = () => {
          const r = el.readout;
          if (r.samples > 0 && r.samples < r.targetSamples) {
            resolve({
              samples: r.samples,
              title: el.shadowRoot!.querySelector('.title')!.textContent!,
              progress: el.shadowRoot!.querySelector('.progress')!.textContent!,
            });
          } else requestAnimationFrame(poll);
        };
        poll();
      }),
  );
  expect(during.title).toContain(`${during.samples} of 256 samples`);
  expect(during.progress).toContain(`${during.samples} of 256 samples per pixel`);
  await settled(page, '#furnace');
  await settled(page, '#furnace-1');
  const before = await waitIdle(page);
  expect(before.perWidget['furnace']!.frames, 'several batches, not one').toBeGreaterThan(2);
  expect((await contextCounts(page)).webgl).toBe(1);
  expect(await page.evaluate(() => window.__dfg.generations()), 'one LUT for the page').toBe(1);
  await page.waitForTimeout(1000);
  const after = await stats(page);
  expect(after.drawCalls, 'no draw once converged').toBe(before.drawCalls);
  expect(after.frames).toBe(before.frames);
  const progress = await page.evaluate(() => document.querySelector('#furnace')!.shadowRoot!.querySelector('.progress')!.textContent);
  expect(progress).toContain('256 samples per pixel (complete)');
  expect(log.errors).toEqual([]);
  expect(log.warnings).toEqual([]);
});

test('a lost WebGL context comes back: the furnace integrates again and reads the same numbers', async ({ page }) => {
  test.setTimeout(90_000);
  const before = await open(page, 'samples=64&resolution=25');
  const framesBefore = (await waitIdle(page)).perWidget['furnace']!.frames;
  await page.evaluate(() => {
    const gl = window.__pbrRenderer!.renderer.getContext();
    (window as unknown as { __lose: WEBGL_lose_context }).__lose = gl.getExtension('WEBGL_lose_context')!;
    (window as unknown as { __lose: WEBGL_lose_context }).__lose.loseContext();
  });
  await expect.poll(async () => (await stats(page)).contextLosses).toBe(1);
  await page.evaluate(() => (window as unknown as { __lose: WEBGL_lose_context }).__lose.restoreContext());
  await expect.poll(async () => (await stats(page)).contextRestores).toBe(1);
  const after = await settled(page);
  const restored = await waitIdle(page);
  expect(restored.contextRestores).toBe(1);
  // Integrated again from zero (several batches), not just redrawn from the old read-back.
  expect(restored.perWidget['furnace']!.frames).toBeGreaterThan(framesBefore + 1);
  expect(await page.evaluate(() => window.__dfg.generations()), 'the LUT is rendered again').toBe(2);
  // The same computation on a fresh context: equal to fp32 rounding of the sums (1e-6).
  after.spheres.forEach((s, k) => {
    expect(Math.abs(s.truth.centre - before.spheres[k]!.truth.centre)).toBeLessThan(1e-6);
    expect(Math.abs(s.fast.min - before.spheres[k]!.fast.min)).toBeLessThan(1e-6);
  });
});

test('controls, keyboard and the text description follow the state; no serious axe violations', async ({ page }) => {
  test.setTimeout(90_000);
  let r = await open(page, 'samples=32&resolution=25');
  const root = page.locator('#furnace');
  const canvas = root.locator('canvas');
  expect(await seriousAxeViolations(page)).toEqual([]);
  // Every control has a label a person and a screen reader can find it by.
  const compensation = root.getByRole('checkbox', { name: 'Multiple-scattering compensation' });
  await expect(compensation).toBeVisible();
  await expect(root.getByRole('combobox', { name: 'View' })).toBeVisible();
  await expect(root.getByRole('combobox', { name: 'Geometry term G' })).toBeVisible();
  await expect(root.getByLabel('Albedo', { exact: true })).toBeVisible();
  const label0 = (await canvas.getAttribute('aria-label'))!;
  expect(label0).toContain('compensation off');
  expect(label0).toContain(`r 1 ${r.spheres[4]!.truth.centre.toFixed(3)}/${r.spheres[4]!.fast.centre.toFixed(3)}`);

  await compensation.check();
  r = await settled(page);
  expect(r.multiScatter).toBe(true);
  expect(r.spheres.every((s) => s.compensated)).toBe(true);
  expect(await canvas.getAttribute('aria-label')).toContain('compensation on');

  await canvas.focus();
  await page.keyboard.press('h');
  await expect(root.locator('.legend')).toBeVisible();
  expect(await page.evaluate(() => document.querySelector<PbrFurnace>('#furnace')!.view)).toBe('heat-map');
  expect(await canvas.getAttribute('aria-label')).toContain('Heat map');
  await page.keyboard.press('ArrowRight');
  await expect(root.locator('.live')).toContainText('Roughness 0.05, metallic 1: ground truth');
  await page.keyboard.press('ArrowRight');
  await expect(root.locator('.live')).toContainText('Roughness 0.25');
  await expect(root.locator('tr.selected th')).toHaveText('0.25');
  await page.keyboard.press('m');
  r = await settled(page);
  expect(r.multiScatter).toBe(false);
  expect(await compensation.isChecked()).toBe(false);
  expect(await seriousAxeViolations(page)).toEqual([]);
});

test('bad attributes are clamped or refused with a visible message and a console warning', async ({ page }) => {
  test.setTimeout(90_000);
  const log = captureConsole(page);
  const r = await open(page, 'roughness=0.5%202&metallic=1%20x&samples=3&geometry=ggx&resolution=25&roughnes=1');
  expect(r.spheres.map((s) => s.roughness)).toEqual([0.5, 1]);
  expect(r.spheres.map((s) => s.metallic)).toEqual([1, 1]); // the refused list keeps the default
  expect(r.targetSamples).toBe(16);
  expect(r.geometry).toBe('schlick-ggx');
  const messages = page.locator('#furnace').locator('.messages');
  await expect(messages).toBeVisible();
  for (const text of [
    '2 clamped to 1',
    '"x" is not a number',
    'samples="3" is outside [16, 16384]',
    'geometry="ggx" is not one of',
    'roughnes is not an attribute',
  ])
    await expect(messages, text).toContainText(text);
  expect(log.warnings.filter((w) => w.startsWith('[pbr]')).length).toBeGreaterThanOrEqual(5);
  // It still renders and converges with what it kept.
  expect(r.converged).toBe(true);
  expect(Number.isFinite(r.spheres[1]!.truth.centre)).toBe(true);
});

test.describe('screenshots', () => {
  // Both sum their ground truth to the end (1,024 and 256 samples a pixel) before the picture is
  // taken: a minute or two on SwiftShader, more on a busy machine; the limit only catches a hang.
  test('default furnace (as in lesson 2)', async ({ page }) => {
    test.setTimeout(300_000);
    await page.setViewportSize({ width: 800, height: 1000 });
    await open(page, '');
    await waitIdle(page);
    await expect(page.locator('#furnace')).toHaveScreenshot('furnace-default.png');
  });

  test('heat map with compensation', async ({ page }) => {
    test.setTimeout(300_000);
    await page.setViewportSize({ width: 800, height: 1000 });
    await open(page, 'view=heat-map&multi-scatter&samples=256');
    await waitIdle(page);
    await expect(page.locator('#furnace')).toHaveScreenshot('furnace-heat-compensated.png');
  });
});
