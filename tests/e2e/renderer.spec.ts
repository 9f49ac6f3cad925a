/**
 * The page's one renderer: one WebGL context whatever the widget count, draw on demand (zero
 * draws while idle, a slider redraws only its widget), out-of-view widgets skipped, device
 * pixel ratio and resize followed, a lost context restored without a reload.
 */
import type { PbrMaterial } from '../../src/widgets/material/element.ts';
import { expect, test, type Page } from '@playwright/test';
import { type Stats, canvasPixels, captureConsole, contextCounts, countContexts, expectRendered, stats, waitIdle } from './helpers';

/**
 * Below the two materials of two.html, a compact 3D lobe (drawn with the shared context: stats key
 * 'lobe3d-3d') and a compact 2D-only one (no GL); the viewport grows so that all are in view.
 */
async function addLobes(page: Page): Promise<void> {
  await page.evaluate(() => {
    document
      .querySelector('main')!
      .insertAdjacentHTML('beforeend', '<pbr-lobe id="lobe3d" view="3d" compact></pbr-lobe><pbr-lobe id="lobe2d" compact></pbr-lobe>');
  });
  const height = await page.evaluate(() => document.documentElement.scrollHeight);
  await page.setViewportSize({ width: page.viewportSize()!.width, height });
  // The 3D view's GL part loads when a lobe first shows it: wait for its first frame.
  await expect.poll(async () => (await waitIdle(page)).perWidget['lobe3d-3d']?.frames ?? 0, { timeout: 30_000 }).toBeGreaterThan(0);
}

/** Wait until each of `keys` has drawn more frames than in `before` (a redraw may wait for data the new context needs). */
async function expectRedrawn(page: Page, before: Stats, keys: readonly string[]): Promise<Stats> {
  for (const key of keys) {
    await expect
      .poll(async () => (await waitIdle(page)).perWidget[key]?.frames ?? 0, { message: `${key} redrawn`, timeout: 30_000 })
      .toBeGreaterThan(before.perWidget[key]!.frames);
  }
  return waitIdle(page);
}

/** The widgets of two.html plus addLobes that draw with the shared context. */
const GL_WIDGETS = ['#a', '#b', '#lobe3d'];

test('zero draw calls while nothing changes', async ({ page }) => {
  await page.goto('/tests/e2e/fixtures/two.html');
  const before = await waitIdle(page);
  expect(before.drawCalls).toBeGreaterThan(0);
  // Move the pointer over the page (not over a canvas) and wait a second: nothing may draw.
  await page.mouse.move(5, 5);
  await page.mouse.move(600, 20, { steps: 5 });
  await page.waitForTimeout(1000);
  const after = await stats(page);
  expect(after.drawCalls).toBe(before.drawCalls);
  expect(after.frames).toBe(before.frames);
});

test('a slider redraws its widget and nothing else, without compiling', async ({ page }) => {
  await page.goto('/tests/e2e/fixtures/two.html');
  const before = await waitIdle(page);
  const pixelsBefore = await canvasPixels(page, '#a');
  const slider = page.locator('#a').getByRole('slider', { name: 'Roughness' });
  await slider.focus();
  await slider.press('ArrowRight'); // one step: 0.40 -> 0.41
  await expect.poll(() => page.evaluate(() => document.querySelector<PbrMaterial>('#a')!.roughness)).toBeCloseTo(0.41, 10);
  const after = await waitIdle(page);
  expect(after.perWidget['a']!.frames - before.perWidget['a']!.frames).toBe(1);
  expect(after.perWidget['b']!.frames).toBe(before.perWidget['b']!.frames);
  expect(after.programs).toBe(before.programs);
  expect((await canvasPixels(page, '#a')).hash).not.toBe(pixelsBefore.hash);
  await expect(page.locator('#a').locator('output').filter({ hasText: '0.41' })).toBeVisible();
});

for (const [how, hide] of [
  ['visibility: hidden on the widget', '#a { visibility: hidden }'],
  ['opacity 0 on an ancestor', 'main { opacity: 0 }'],
] as const) {
  test(`a widget nobody can see is not drawn (${how}), and is drawn once it shows`, async ({ page }) => {
    await page.goto('/tests/e2e/fixtures/two.html');
    const before = await waitIdle(page);
    const style = await page.addStyleTag({ content: hide });
    await page.evaluate(() => {
      document.querySelector<PbrMaterial>('#a')!.roughness = 0.7;
    });
    const hidden = await waitIdle(page);
    await page.waitForTimeout(600); // two of the renderer's looks at hidden widgets
    expect((await stats(page)).perWidget['a']!.frames, 'no draw while hidden').toBe(before.perWidget['a']!.frames);
    expect(hidden.drawCalls).toBe(before.drawCalls);
    await style.evaluate((el) => (el as ChildNode).remove());
    await expect.poll(async () => (await stats(page)).perWidget['a']!.frames).toBe(before.perWidget['a']!.frames + 1);
  });
}

test('25 compact widgets share one WebGL context and all render', async ({ page }) => {
  await countContexts(page);
  const log = captureConsole(page);
  await page.setViewportSize({ width: 1200, height: 1100 });
  await page.goto('/tests/e2e/fixtures/grid.html');
  const s = await waitIdle(page);
  const ctx = await contextCounts(page);
  expect(ctx.webgl).toBe(1);
  expect(ctx.lost).toBe(0);
  expect(s.contexts).toBe(1);
  expect(s.contextLosses).toBe(0);
  // The 25 widgets differ only in uniforms: one program serves them all.
  expect(s.programs).toBe(1);
  for (let i = 0; i < 25; i++) {
    expect(s.perWidget[`g${i}`]?.frames, `g${i} drawn once`).toBe(1);
    await expectRendered(page, `#g${i}`);
  }
  // Neighbouring cells differ (different metallic / roughness), so no blit went to the wrong canvas.
  const hashes = new Set<number>();
  for (let i = 0; i < 25; i++) hashes.add((await canvasPixels(page, `#g${i}`)).hash);
  expect(hashes.size).toBe(25);
  expect(log.errors).toEqual([]);
  // What src/gl/core/renderer.ts weighs its per-widget canvases by: the render against the copy.
  console.log(
    `25 widgets: ${s.frames} frames (time-sliced); per widget, draw ${(s.drawMs / 25).toFixed(1)} ms, drawImage incl. GPU wait ${(s.blitMs / 25).toFixed(1)} ms`,
  );
});

test('a widget out of view is not drawn until it scrolls in', async ({ page }) => {
  await page.goto('/tests/e2e/fixtures/far.html');
  const s = await waitIdle(page);
  expect(s.perWidget['near']!.frames).toBe(1);
  expect(s.perWidget['far']!.frames).toBe(0);
  await page.locator('#far').scrollIntoViewIfNeeded();
  await expect.poll(async () => (await stats(page)).perWidget['far']!.frames).toBe(1);
  await waitIdle(page);
  await expectRendered(page, '#far');
  // Scrolling back costs no draw: the pixels live in the widget's own canvas.
  const drawn = (await stats(page)).drawCalls;
  await page.locator('#near').scrollIntoViewIfNeeded();
  await page.waitForTimeout(300);
  expect((await stats(page)).drawCalls).toBe(drawn);
});

test.describe('device pixel ratio 2', () => {
  test.use({ deviceScaleFactor: 2 });
  test('backing store follows CSS size x devicePixelRatio', async ({ page }) => {
    await page.goto('/tests/e2e/fixtures/far.html');
    await waitIdle(page);
    const size = await page.evaluate(() => {
      const c = document.querySelector('#near')!.shadowRoot!.querySelector('canvas')!;
      return { w: c.width, h: c.height, cssW: c.getBoundingClientRect().width };
    });
    expect(size.w).toBe(Math.round(size.cssW * 2));
    expect(size.h).toBe(size.w);
    await expectRendered(page, '#near');
  });
});

test('a resized widget gets a new backing store and is redrawn', async ({ page }) => {
  await page.goto('/tests/e2e/fixtures/far.html');
  const before = await waitIdle(page);
  await page.evaluate(() => {
    (document.querySelector('#near') as HTMLElement).style.width = '120px';
  });
  await expect.poll(() => page.evaluate(() => document.querySelector('#near')!.shadowRoot!.querySelector('canvas')!.width)).toBe(120);
  const after = await waitIdle(page);
  expect(after.perWidget['near']!.frames).toBe(before.perWidget['near']!.frames + 1);
  await expectRendered(page, '#near');
});

test('a resize never shows a blank frame: the canvas keeps its picture until the redraw replaces it', async ({ page }) => {
  await page.goto('/tests/e2e/fixtures/far.html');
  await waitIdle(page);
  // Sample the canvas in every animation frame while the widget grows 10 px a frame, and at
  // each ResizeObserver delivery (the renderer's observer was made first, so it has run).
  const lit = await page.evaluate(
    () =>
      new Promise<number[]>((resolve) => {
        const host = document.querySelector('#near') as HTMLElement;
        const canvas = host.shadowRoot!.querySelector('canvas')!;
        const ctx = canvas.getContext('2d')!;
        const litFraction = () => {
          const { data } = ctx.getImageData(0, 0, canvas.width, canvas.height);
          let lit = 0;
          for (let i = 0; i < data.length; i += 4) if (data[i]! + data[i + 1]! + data[i + 2]! > 3 * 0x30) lit++;
          return lit / (data.length / 4);
        };
        const samples: number[] = [];
        new ResizeObserver(() => samples.push(litFraction())).observe(canvas);
        let width = 160;
        const step = () => {
          samples.push(litFraction());
          width += 10;
          host.style.width = `${width}px`;
          if (width < 260) requestAnimationFrame(step);
          else setTimeout(() => resolve(samples), 200);
        };
        requestAnimationFrame(step);
      }),
  );
  // A cleared canvas is 0% lit; the sphere lights about half of it (the 25% bar of expectRendered).
  expect(Math.min(...lit), lit.map((x) => x.toFixed(2)).join(' ')).toBeGreaterThan(0.1);
});

test('a lost WebGL context is restored without a reload and every widget redrawn', async ({ page }) => {
  await countContexts(page);
  const log = captureConsole(page);
  await page.goto('/tests/e2e/fixtures/two.html');
  await addLobes(page);
  const before = await waitIdle(page);
  expect(before.perWidget['lobe3d-3d']!.frames, 'the 3D lobe drew before the loss').toBeGreaterThan(0);
  await page.evaluate(() => {
    (window as unknown as { __sameDocument: boolean }).__sameDocument = true;
  });
  await page.evaluate(() => {
    const gl = window.__pbrRenderer!.renderer.getContext();
    (window as unknown as { __lose: WEBGL_lose_context }).__lose = gl.getExtension('WEBGL_lose_context')!;
    (window as unknown as { __lose: WEBGL_lose_context }).__lose.loseContext();
  });
  await expect.poll(async () => (await stats(page)).contextLosses).toBe(1);
  // Every widget that draws with the context says so while it waits, the 3D lobe too; the
  // 2D-only lobe draws no GL and has nothing to say.
  const restoring = 'The graphics context was lost; restoring';
  for (const id of GL_WIDGETS) await expect(page.locator(id).locator('.messages')).toContainText(restoring);
  await expect(page.locator('#lobe2d').locator('.messages')).toBeHidden();
  // Switched to 2D the lobe uses no GL and the message goes; back in 3D it comes back.
  const lobeView = (mode: string) => page.evaluate((m) => document.querySelector('#lobe3d')!.setAttribute('view', m), mode);
  await lobeView('2d');
  await expect(page.locator('#lobe3d').locator('.messages')).toBeHidden();
  await lobeView('3d');
  await expect(page.locator('#lobe3d').locator('.messages')).toContainText(restoring);
  // A change while the context is lost must not throw and must show after the restore.
  await page.evaluate(() => {
    document.querySelector<PbrMaterial>('#a')!.roughness = 0.8;
  });
  await page.evaluate(() => (window as unknown as { __lose: WEBGL_lose_context }).__lose.restoreContext());
  await expect.poll(async () => (await stats(page)).contextRestores).toBe(1);
  await expectRedrawn(page, before, ['a', 'b', 'lobe3d-3d']);
  await expectRendered(page, '#a');
  await expectRendered(page, '#b');
  for (const id of [...GL_WIDGETS, '#lobe2d']) await expect(page.locator(id).locator('.messages')).toBeHidden();
  expect(await page.evaluate(() => (window as unknown as { __sameDocument?: boolean }).__sameDocument)).toBe(true);
  expect((await contextCounts(page)).webgl).toBe(1);
  expect(log.errors).toEqual([]);
});

test('a context that never comes back: after a wait every widget offers a retry, which starts a new context and redraws', async ({ page }) => {
  await countContexts(page);
  const log = captureConsole(page);
  await page.goto('/tests/e2e/fixtures/two.html');
  await addLobes(page);
  const before = await waitIdle(page);
  await page.evaluate(() => window.__pbrRenderer!.renderer.getContext().getExtension('WEBGL_lose_context')!.loseContext());
  // Never restored: after CONTEXT_RESTORE_WAIT_MS (3 s) the message changes and offers a button,
  // on every widget that draws with the context (the 3D lobe too), not on the 2D-only lobe.
  const retryOn = (id: string) => page.locator(id).getByRole('button', { name: 'Start the graphics again' });
  await expect(retryOn('#b')).toBeVisible({ timeout: 10_000 });
  for (const id of GL_WIDGETS) {
    await expect(page.locator(id).locator('.messages')).toContainText('has not come back');
    await expect(retryOn(id)).toBeVisible();
  }
  await expect(page.locator('#lobe2d').locator('.messages')).toBeHidden();
  // A material's button, from the keyboard, restarts the graphics of the whole page. (The 3D
  // lobe's own button redraws only the lobe: a known bug, held by the test.fail below.)
  await retryOn('#b').focus();
  await page.keyboard.press('Enter');
  for (const id of GL_WIDGETS) await expect(page.locator(id).locator('.messages')).toBeHidden();
  const after = await expectRedrawn(page, before, ['a', 'b', 'lobe3d-3d']);
  await expectRendered(page, '#a');
  await expectRendered(page, '#b');
  expect(after.contexts, 'a new context').toBe(2);
  expect(
    log.warnings.filter((w) => w.includes('WebGL context')),
    'one warning for the page per state',
  ).toHaveLength(2);
  expect(log.errors).toEqual([]);
});

// Known bug (found 2026-12-17, since the 3D lobe's GL part loads on demand): the retry button on a
// 3D lobe starts a new context that only the lobe draws with; the materials stay undrawn. This
// test states what should happen and is marked as failing until it does (Playwright reports it
// when it starts to pass, so the mark cannot outlive the fix).
test.fail("the 3D lobe's retry button restarts every widget of the page", async ({ page }) => {
  await page.goto('/tests/e2e/fixtures/two.html');
  await addLobes(page);
  const before = await waitIdle(page);
  await page.evaluate(() => window.__pbrRenderer!.renderer.getContext().getExtension('WEBGL_lose_context')!.loseContext());
  const retry = page.locator('#lobe3d').getByRole('button', { name: 'Start the graphics again' });
  await expect(retry).toBeVisible({ timeout: 10_000 });
  await retry.click();
  await expectRedrawn(page, before, ['lobe3d-3d', 'a', 'b']);
});

test('a draw may ask for another frame: a progressive client is drawn until it stops asking', async ({ page }) => {
  await page.goto('/tests/e2e/fixtures/progressive.html');
  await page.waitForFunction(() => (window as unknown as { progressive?: unknown }).progressive !== undefined);
  const s = await waitIdle(page);
  const { passes, PASSES } = await page.evaluate(() => {
    const p = (window as unknown as { progressive: { client: { passes: number }; PASSES: number } }).progressive;
    return { passes: p.client.passes, PASSES: p.PASSES };
  });
  // Each pass in its own frame, and no more once the client stops asking.
  expect(passes).toBe(PASSES);
  expect(s.perWidget['p']!.frames).toBe(PASSES);
  await page.waitForTimeout(300);
  expect((await stats(page)).perWidget['p']!.frames).toBe(PASSES);
});
