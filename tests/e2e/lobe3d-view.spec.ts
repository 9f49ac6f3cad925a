/**
 * The 3D view of <pbr-lobe> as a person meets it: it draws a coloured surface through the page's
 * one WebGL context (shared with a <pbr-material>), draws nothing while idle, redraws once when
 * a lobe parameter changes and not for what it does not show, orbits by keyboard and pointer,
 * describes its state, switches by a labelled control, is axe clean, and has a screenshot golden.
 */
import { expect, test, type Page } from '@playwright/test';
import type { PbrLobe, Lobe3dState } from '../../src/widgets/lobe/element.ts';
import { canvasPixels, captureConsole, contextCounts, countContexts, seriousAxeViolations, stats, waitIdle } from './helpers';

const PAGE = '/tests/e2e/pages/plots.html?only=lobe';
/** A settle time long enough for a few animation frames (60 Hz: ~30) that must not draw. */
const IDLE_WAIT_MS = 500;
/** Least fraction of viridis-coloured pixels of a drawn lobe (see the first test). */
const MIN_COLOURED = 0.005;

async function open(page: Page, view: '3d' | 'both' = '3d'): Promise<void> {
  await page.goto(PAGE);
  await page.waitForFunction(() => customElements.get('pbr-lobe') !== undefined);
  await page.evaluate((v) => document.querySelector('#lobe')!.setAttribute('view', v), view);
  await waitIdle(page);
}

async function state3d(page: Page): Promise<Lobe3dState> {
  return page.evaluate(() => JSON.parse(JSON.stringify(document.querySelector<PbrLobe>('#lobe')!.view3dState)));
}

async function frames3d(page: Page): Promise<number> {
  const s = await stats(page);
  const key = Object.keys(s.perWidget).find((k) => k.endsWith('-3d'));
  if (!key) throw new Error('the 3D view is not registered');
  return s.perWidget[key]!.frames;
}

/** Fraction of canvas pixels that are clearly viridis-coloured (blue-green-yellow, not grey). */
async function colouredFraction(page: Page): Promise<number> {
  return page.evaluate(() => {
    const canvas = document.querySelector('#lobe')!.shadowRoot!.querySelector('canvas')!;
    const { data } = canvas.getContext('2d')!.getImageData(0, 0, canvas.width, canvas.height);
    let n = 0;
    for (let i = 0; i < data.length; i += 4) {
      const r = data[i]!;
      const g = data[i + 1]!;
      const b = data[i + 2]!;
      // Grey background, grid and white arrow have max - min < 30; viridis has max - min > 60.
      if (Math.max(r, g, b) - Math.min(r, g, b) > 60) n++;
    }
    return n / (data.length / 4);
  });
}

test('the 3D view renders a coloured surface and describes its state', async ({ page }) => {
  const log = captureConsole(page);
  await open(page);
  const px = await canvasPixels(page, '#lobe');
  expect(px.width).toBeGreaterThan(0);
  // The gold lobe (roughness 0.4, theta 60) is a narrow spike: it covers ~2% of the view
  // (measured 2.1% here). 0.5% is a quarter of that and far above a blank or grey-only canvas (0).
  expect(await colouredFraction(page)).toBeGreaterThan(MIN_COLOURED);
  const s = await state3d(page);
  expect(s.label).toMatch(/roughness 0\.40/);
  expect(s.label).toMatch(/view angle 60\.0°/);
  expect(s.label).toMatch(/peak toward/);
  const aria = await page.evaluate(() => document.querySelector('#lobe')!.shadowRoot!.querySelector('canvas')!.getAttribute('aria-label'));
  expect(aria).toBe(s.label);
  // The 2D plot is hidden in 3D-only mode, shown with it in "both".
  const hidden = () => page.evaluate(() => (document.querySelector('#lobe')!.shadowRoot!.querySelector('.plot-wrap') as HTMLElement).hidden);
  expect(await hidden()).toBe(true);
  await page.evaluate(() => document.querySelector('#lobe')!.setAttribute('view', 'both'));
  expect(await hidden()).toBe(false);
  expect(log.errors).toEqual([]);
});

test('the peak the 3D view reports is the 2D readout peak (within one 2° grid step)', async ({ page }) => {
  await open(page, 'both');
  for (const theta of [30, 60, 80]) {
    await page.evaluate((t) => {
      document.querySelector<PbrLobe>('#lobe')!.theta = t;
    }, theta);
    const s = await state3d(page);
    const peak2d = await page.evaluate(() => document.querySelector<PbrLobe>('#lobe')!.readout.main.peak.angle);
    // The grid steps 90 / (rows - 1) deg in polar angle; the best vertex of a unimodal lobe is
    // within one step of its maximum.
    const step = 90 / (s.rows - 1);
    expect(Number.isNaN(s.peakIncidenceDeg), `theta ${theta}: peak in the plane of incidence`).toBe(false);
    expect(Math.abs(s.peakIncidenceDeg - peak2d), `theta ${theta}`).toBeLessThanOrEqual(step + 1e-9);
  }
});

test('one WebGL context with a <pbr-material>; zero draws idle; redraws only for what it shows', async ({ page }) => {
  await countContexts(page);
  await open(page, 'both');
  await page.addScriptTag({ type: 'module', content: "import '/src/widgets/material/element.ts';" });
  await page.waitForFunction(() => customElements.get('pbr-material') !== undefined);
  await page.evaluate(() => {
    const m = document.createElement('pbr-material');
    m.id = 'mat';
    m.setAttribute('roughness', '0.4');
    document.querySelector('main')!.prepend(m);
  });
  let s = await waitIdle(page);
  expect(s.perWidget['mat']?.frames ?? 0).toBeGreaterThan(0);
  expect(await frames3d(page)).toBeGreaterThan(0);
  expect((await contextCounts(page)).webgl).toBe(1);
  expect(s.contexts).toBe(1);

  // Idle: nothing changes, nothing is drawn.
  const before = s.drawCalls;
  await page.waitForTimeout(IDLE_WAIT_MS);
  s = await stats(page);
  expect(s.drawCalls).toBe(before);

  // Roughness: one redraw of the 3D view, a rebuilt mesh, a different picture. (The sphere above
  // it, with its panel and tools row, can push the 3D view below the fold: bring it into view,
  // where a change is drawn.)
  await page.locator('#lobe .view3d canvas').scrollIntoViewIfNeeded();
  await waitIdle(page);
  const f0 = await frames3d(page);
  const r0 = (await state3d(page)).rebuilds;
  const h0 = (await canvasPixels(page, '#lobe')).hash;
  await page.evaluate(() => {
    document.querySelector<PbrLobe>('#lobe')!.roughness = 0.2;
  });
  await waitIdle(page);
  expect(await frames3d(page)).toBe(f0 + 1);
  expect((await state3d(page)).rebuilds).toBe(r0 + 1);
  expect((await canvasPixels(page, '#lobe')).hash).not.toBe(h0);
  expect((await state3d(page)).label).toMatch(/roughness 0\.20/);

  // The comparison model is drawn in 2D only: the 3D view does not redraw for it.
  await page.evaluate(() => document.querySelector('#lobe')!.setAttribute('compare', 'fresnel:exact'));
  await waitIdle(page);
  await page.waitForTimeout(100);
  expect(await frames3d(page)).toBe(f0 + 1);
  expect((await stats(page)).contexts).toBe(1);
});

test('keyboard and pointer orbit change the picture', async ({ page }) => {
  await open(page);
  const canvas = page.locator('#lobe').locator('canvas');
  const h0 = (await canvasPixels(page, '#lobe')).hash;
  const s0 = await state3d(page);
  const f0 = await frames3d(page);
  await canvas.focus();
  await page.keyboard.press('ArrowLeft');
  await waitIdle(page);
  const s1 = await state3d(page);
  expect(s1.camera.azimuth).toBe(s0.camera.azimuth + 10);
  expect(await frames3d(page)).toBe(f0 + 1);
  const h1 = (await canvasPixels(page, '#lobe')).hash;
  expect(h1).not.toBe(h0);
  expect(s1.label).not.toBe(s0.label); // the label names the camera angles
  expect(s1.rebuilds).toBe(s0.rebuilds); // orbiting does not rebuild the mesh
  await page.keyboard.press('ArrowUp');
  await waitIdle(page);
  expect((await state3d(page)).camera.elevation).toBe(s0.camera.elevation + 10);

  // Drag 40 px right: 0.5 deg per px, the camera turns 20 deg the other way.
  const box = (await canvas.boundingBox())!;
  const s2 = await state3d(page);
  await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
  await page.mouse.down();
  await page.mouse.move(box.x + box.width / 2 + 40, box.y + box.height / 2, { steps: 4 });
  await page.mouse.up();
  await waitIdle(page);
  const s3 = await state3d(page);
  expect(s3.camera.azimuth).toBeCloseTo(s2.camera.azimuth - 20, 6);
  expect((await canvasPixels(page, '#lobe')).hash).not.toBe(h1);
});

test('the view switch is a labelled control', async ({ page }) => {
  await open(page, 'both');
  const select = page.locator('#lobe').getByLabel('View', { exact: true });
  await expect(select).toBeVisible();
  await select.selectOption('2d');
  expect(await page.evaluate(() => document.querySelector<PbrLobe>('#lobe')!.view)).toBe('2d');
  await expect(page.locator('#lobe').locator('canvas')).toBeHidden();
  await select.selectOption('3d');
  await expect(page.locator('#lobe').locator('canvas')).toBeVisible();
  await waitIdle(page);
  expect(await colouredFraction(page)).toBeGreaterThan(MIN_COLOURED);
  // With the 2D handle hidden, a slider sets the view angle, and the 3D view follows it.
  const slider = page.locator('#lobe').getByLabel('View angle θv');
  await expect(slider).toBeVisible();
  const before = await page.evaluate(() => document.querySelector<PbrLobe>('#lobe')!.theta);
  await slider.focus();
  await page.keyboard.press('ArrowRight');
  const after = await page.evaluate(() => document.querySelector<PbrLobe>('#lobe')!.theta);
  expect(after).toBeGreaterThan(before);
  expect((await state3d(page)).label).toContain(`view angle ${after.toFixed(1)}°`);
  await select.selectOption('both');
  await expect(slider).toBeHidden();
});

test('the default 2D lobe makes no WebGL context until the reader switches to 3D', async ({ page }) => {
  await countContexts(page);
  await page.goto(PAGE);
  await page.waitForFunction(() => customElements.get('pbr-lobe') !== undefined);
  await page.evaluate(() => document.querySelector<PbrLobe>('#lobe')!.readout); // computed and drawn
  expect(await page.evaluate(() => document.querySelector<PbrLobe>('#lobe')!.view)).toBe('2d');
  expect((await contextCounts(page)).webgl).toBe(0);
  await expect(page.locator('#lobe').locator('canvas')).toBeHidden();
  const select = page.locator('#lobe').getByLabel('View', { exact: true });
  await expect(select).toBeVisible();
  await select.selectOption('3d');
  await expect(page.locator('#lobe').locator('canvas')).toBeVisible();
  await waitIdle(page);
  expect((await contextCounts(page)).webgl).toBe(1);
});

for (const view of ['both', '3d'] as const) {
  test(`axe: no serious or critical violations, view="${view}"`, async ({ page }) => {
    await open(page, view);
    expect(await seriousAxeViolations(page)).toEqual([]);
  });
}

test('screenshot golden of the 3D view', async ({ page }) => {
  await open(page);
  await page.locator('#lobe').screenshot({ path: test.info().outputPath('lobe-both.png') });
  // Screenshots of the same page are byte-identical here run to run; 0.1% leaves room for nothing
  // but a stray anti-aliased pixel.
  await expect(page.locator('#lobe').locator('canvas')).toHaveScreenshot('lobe3d-default.png', { maxDiffPixelRatio: 0.001 });
});
