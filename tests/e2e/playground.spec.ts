/**
 * <pbr-playground> as a reader uses it, in Chromium (ANGLE on SwiftShader compiles the GLSL):
 * every compile error at its own line, the last good picture kept, an annotated uniform's slider
 * moving the picture, an unbounded loop that cannot hang the page, the other widgets untouched by
 * a broken text, the text kept across a reload, keyboard-only use, axe, and ten playgrounds on
 * the page's one WebGL context.
 */
import { expect, type Page, test } from '@playwright/test';
import type { PlaygroundReadout } from '../../src/widgets/playground/element.ts';
import { ERROR_RAMP, sampleColorMap } from '../../src/color/colorMaps';
import { decodeLink } from '../../src/state/link';
import { fragmentState } from '../../src/site/page-links';
import { canvasPixels, captureConsole, contextCounts, countContexts, expectRendered, seriousAxeViolations, stats, waitIdle } from './helpers';

const FIXTURE = '/tests/e2e/fixtures/playground.html';

/** The library's D_GGX (shaders/brdf/D_GGX.glsl) line for line, for texts built from it. */
const D_GGX_LINES = [
  'float D_GGX(float NdotH, float NxH2, float alpha) {',
  '  if (NdotH <= 0.0) return 0.0;',
  '  float a = NdotH * alpha;',
  '  float k = alpha / (NxH2 + a * a);',
  '  return saturateMediump(k * k * INV_PI);',
  '}',
];

async function readout(page: Page, sel = '#pg'): Promise<PlaygroundReadout> {
  return page.evaluate((s) => JSON.parse(JSON.stringify((document.querySelector(s) as unknown as { readout: unknown }).readout)), sel);
}

/** Wait for the first compile of a playground (good or not). */
async function firstCompile(page: Page, sel = '#pg'): Promise<PlaygroundReadout> {
  await page.waitForFunction((s) => ((document.querySelector(s) as unknown as { readout?: PlaygroundReadout }).readout?.attempts ?? 0) > 0, sel, {
    timeout: 60_000,
  });
  return readout(page, sel);
}

/** Replace the text (as a paste would) and wait for the compile it starts; its read-out. */
async function compileText(page: Page, text: string, sel = '#pg'): Promise<PlaygroundReadout> {
  const before = (await readout(page, sel)).attempts;
  await page.evaluate(([s, t]) => ((document.querySelector(s!) as unknown as { source: string }).source = t!), [sel, text]);
  await page.waitForFunction(
    ([s, n]) => (document.querySelector(s as string) as unknown as { readout: PlaygroundReadout }).readout.attempts > (n as number),
    [sel, before] as const,
    { timeout: 60_000 },
  );
  await waitIdle(page);
  return readout(page, sel);
}

test.describe('<pbr-playground>', () => {
  test.beforeEach(async ({ page }) => {
    await page.goto(FIXTURE);
    await page.evaluate(() => localStorage.clear());
    await page.reload();
    const first = await firstCompile(page);
    expect(first.compiled, JSON.stringify(first.errors)).toBe(true);
    // The editor is loaded on demand (the playground is in view, so at once): the tests below use it.
    await expect(page.locator('#pg').locator('.cm-content')).toBeVisible();
    await waitIdle(page);
  });

  test('the starting text (the library D_GGX) draws the reference exactly, and the sphere is there', async ({ page }) => {
    const r = await readout(page);
    expect(r.replaced).toEqual(['D_GGX(float, float, float)']);
    expect(r.errors).toEqual([]);
    // Same GLSL as the library: the two float pictures agree bit for bit, no pixel NaN or negative.
    expect(r.measures).toMatchObject({ nonFinite: 0, negative: 0, maxDifference: 0 });
    expect(r.measures!.pixels).toBeGreaterThan(1000);
    // Both spheres side by side fill well over a quarter of the 2:1 canvas (each about 57% of its half).
    await expectRendered(page, '#pg');
  });

  test('errors on lines 3 and 6 are both reported, each at its line and token, inline and in the list, with hints', async ({ page }) => {
    const text = [
      '// two mistakes',
      'float D_GGX(float NdotH, float NxH2, float alpha) {',
      '  float a = NdotH * alfa;',
      '  float k = alpha / (NxH2 + NdotH * NdotH);',
      '  float d = k * k;',
      '  return d * INV_PI * 2;',
      '}',
    ].join('\n');
    const r = await compileText(page, text);
    expect(r.compiled).toBe(false);
    expect(r.errors.map((e) => e.line)).toEqual([3, 6]);
    expect(r.errors[0]).toMatchObject({ line: 3, column: text.split('\n')[2]!.indexOf('alfa') + 1, message: expect.stringContaining('alfa') });
    expect(r.errors[1]!.hint).toMatch(/int and float/);
    const shadow = page.locator('#pg');
    await expect(shadow.locator('.problem-list li')).toHaveCount(2);
    await expect(shadow.locator('.problem-list li').first()).toContainText('Line 3:');
    await expect(shadow.locator('.problem-list li').nth(1)).toContainText('Line 6:');
    // Inline: one lint mark under each offending token, on the lines reported.
    const marks = shadow.locator('.cm-lintRange-error');
    await expect(marks).toHaveCount(2);
    await expect(marks.first()).toHaveText('alfa');
  });

  test("a compile error keeps the last good picture and leaves the other widget's pixels unchanged, with no console error", async ({ page }) => {
    const log = captureConsole(page);
    const playground = await canvasPixels(page, '#pg');
    const other = await canvasPixels(page, '#other');
    const r = await compileText(page, [...D_GGX_LINES.slice(0, 4), '  return k * k * INV_PI', '}'].join('\n'));
    expect(r.compiled).toBe(false);
    expect(r.errors.length).toBeGreaterThan(0);
    // Something else on the page redraws meanwhile: the other widget, with a new roughness, and back.
    await page.evaluate(() => ((document.querySelector('#other') as unknown as { roughness: number }).roughness = 0.8));
    await waitIdle(page);
    await page.evaluate(() => ((document.querySelector('#other') as unknown as { roughness: number }).roughness = 0.4));
    await waitIdle(page);
    expect((await canvasPixels(page, '#other')).hash).toBe(other.hash);
    expect((await canvasPixels(page, '#pg')).hash).toBe(playground.hash);
    expect(log.errors).toEqual([]);
  });

  test('an annotated uniform makes a labelled slider; moving it by keyboard moves the picture away from the reference', async ({ page }) => {
    const text = [
      'uniform float uScale; // @slider 0 2 1 "NDF scale"',
      ...D_GGX_LINES.slice(0, 4),
      '  return saturateMediump(k * k * INV_PI) * uScale;',
      '}',
    ].join('\n');
    const r = await compileText(page, text);
    expect(r.compiled, JSON.stringify(r.errors)).toBe(true);
    // At the default 1 the text computes the library's value: the same picture as the reference.
    expect(r.measures!.maxDifference).toBe(0);
    const before = await canvasPixels(page, '#pg');
    const slider = page.locator('#pg').getByLabel('NDF scale');
    await expect(slider).toHaveAttribute('type', 'range');
    await slider.focus();
    await page.keyboard.press('End');
    await expect(slider).toHaveValue('2');
    await waitIdle(page);
    const after = await readout(page);
    expect(after.measures!.maxDifference).toBeGreaterThan(0);
    expect((await canvasPixels(page, '#pg')).hash).not.toBe(before.hash);
  });

  test("the page's link carries the text and the reader's own uniforms: a browser with nothing stored opens the same playground", async ({ page, browser }) => {
    const text = [
      'uniform float uScale; // @slider 0 2 1 "NDF scale"',
      ...D_GGX_LINES.slice(0, 4),
      '  return saturateMediump(k * k * INV_PI) * uScale;',
      '}',
    ].join('\n');
    await compileText(page, text);
    const slider = page.locator('#pg').getByLabel('NDF scale');
    await slider.focus();
    await page.keyboard.press('End');
    // The fragment follows the reader (after its pause): the text and the slider are in it.
    await expect
      .poll(async () => {
        const state = decodeLink(fragmentState(await page.evaluate(() => location.hash)) ?? '');
        const x = state.ok ? state.state.w.find((e) => e.k === 'pg')?.x : undefined;
        return x ? [x.source, x['uniform.uScale']] : null;
      })
      .toEqual([text, 2]);
    // A new browser context has storage of its own, empty: what it shows came from the link.
    const fresh = await browser.newContext();
    try {
      const other = await fresh.newPage();
      await other.goto(page.url());
      await other.waitForFunction(() => (document.querySelector('#pg') as unknown as { source?: string } | null)?.source?.includes('uScale'), null, {
        timeout: 60_000,
      });
      expect(await other.evaluate(() => (document.querySelector('#pg') as unknown as { source: string }).source)).toBe(text);
      await expect(other.locator('#pg').getByLabel('NDF scale')).toHaveValue('2');
    } finally {
      await fresh.close();
    }
  });

  test('the difference view: the bottom of the map where yours equals the reference, coloured where it does not, with its scale', async ({ page }) => {
    /** RGB at the centre of the right-hand sphere (3/4 across, half way down), and the brightest channel of the right half. */
    const right = () =>
      page.evaluate(() => {
        const canvas = document.querySelector('#pg')!.shadowRoot!.querySelector('canvas')!;
        const ctx = canvas.getContext('2d')!;
        const c = ctx.getImageData(Math.floor(canvas.width * 0.75), Math.floor(canvas.height / 2), 1, 1).data;
        const half = ctx.getImageData(Math.ceil(canvas.width / 2), 0, Math.floor(canvas.width / 2), canvas.height).data;
        let brightest = 0;
        for (let i = 0; i < half.length; i += 4) brightest = Math.max(brightest, half[i]!, half[i + 1]!, half[i + 2]!);
        return { centre: [c[0]!, c[1]!, c[2]!], brightest };
      });
    await page.evaluate(() => ((document.querySelector('#pg') as unknown as { compare: string }).compare = 'difference'));
    await waitIdle(page);
    await expect(page.locator('#pg').locator('.scale')).toBeVisible();
    // The library's own text: the difference is exactly 0, the bottom of the error map (not the backdrop).
    expect((await right()).centre).toEqual(ERROR_RAMP.stops[0]!.map((c) => Math.round(c * 255)));
    const r = await compileText(page, [...D_GGX_LINES.slice(0, 4), '  return 4.0 * k * k * INV_PI;', '}'].join('\n'));
    expect(r.measures!.maxDifference).toBeGreaterThan(0);
    await waitIdle(page);
    // The scale is fitted to the largest difference: the next of its steps (about 3x apart) above
    // it, so that pixel sits in the top two thirds of the map and is drawn in the map's colour there.
    await expect(page.locator('#pg').locator('.scale-text')).toContainText('0 to');
    const scale = Number((await page.locator('#pg').locator('.scale-text').textContent())!.match(/0 to ([\d.e-]+)/)![1]);
    const t = r.measures!.maxDifference / scale;
    expect(t).toBeGreaterThan(0.3);
    expect(t).toBeLessThanOrEqual(1);
    // The brightest channel of the half is at least the map's at t (3 levels: 8-bit rounding of the stops and the sum's float32).
    const atT = Math.max(...sampleColorMap(ERROR_RAMP, t).map((c) => c * 255));
    expect((await right()).brightest).toBeGreaterThanOrEqual(atT - 3);
  });

  test('a bad annotation is a note at its line and makes no control', async ({ page }) => {
    const annotated = 'uniform float uScale; // @slider 2 0 1 "Scale"';
    const r = await compileText(page, [annotated, ...D_GGX_LINES].join('\n'));
    expect(r.annotationProblems).toEqual([{ line: 1, column: annotated.indexOf('@') + 1, message: expect.stringMatching(/min 2 must be below max 0/) }]);
    await expect(page.locator('#pg').locator('.own-controls')).toBeHidden();
    await expect(page.locator('#pg').locator('.cm-lintRange-warning')).toHaveCount(1);
  });

  test('an unbounded loop is capped: the text compiles, the page stays responsive and the other widget still draws', async ({ page }) => {
    const text = [
      'float D_GGX(float NdotH, float NxH2, float alpha) {',
      '  float s = 0.0;',
      '  while (true) { s += 1e-9; }',
      '  for (;;) { s += 1e-9; }',
      '  float a = NdotH * alpha;',
      '  float k = alpha / (NxH2 + a * a);',
      '  return k * k * INV_PI + s * 0.0;',
      '}',
    ].join('\n');
    const r = await compileText(page, text);
    expect(r.compiled, JSON.stringify(r.errors)).toBe(true);
    // The page answers, and the other widget draws a new picture when asked.
    expect(await page.evaluate(() => 1 + 1)).toBe(2);
    const other = await canvasPixels(page, '#other');
    await page.evaluate(() => ((document.querySelector('#other') as unknown as { roughness: number }).roughness = 0.9));
    await waitIdle(page);
    expect((await canvasPixels(page, '#other')).hash).not.toBe(other.hash);
    await expectRendered(page, '#pg');
  });

  test('NaN and negative values are counted and marked on the sphere', async ({ page }) => {
    const nan = await compileText(
      page,
      ['float D_GGX(float NdotH, float NxH2, float alpha) {', '  float z = NdotH - NdotH;', '  return z / z;', '}'].join('\n'),
    );
    expect(nan.compiled).toBe(true);
    // n.h > 0 over the lit part of the sphere: 0/0 there. Every surface pixel the light reaches is NaN.
    expect(nan.measures!.nonFinite).toBeGreaterThan(nan.measures!.pixels / 4);
    const neg = await compileText(page, ['float D_GGX(float NdotH, float NxH2, float alpha) {', '  return -1.0;', '}'].join('\n'));
    expect(neg.measures).toMatchObject({ nonFinite: 0 });
    expect(neg.measures!.negative).toBeGreaterThan(neg.measures!.pixels / 4);
    await expect(page.locator('#pg').locator('.status')).toContainText('negative');
  });

  test('the energy-gain overlay: three times the reference BRDF is marked on its pixels; the reference and a white Lambert are not', async ({ page }) => {
    /** The read-out once the energy table of the current text and sliders is in, and drawn. */
    const withTable = async () => {
      await page.waitForFunction(() => (document.querySelector('#pg') as unknown as { readout: PlaygroundReadout }).readout.energyTable !== null, null, {
        timeout: 60_000,
      });
      await waitIdle(page);
      return readout(page);
    };
    /** Pixels of the left (reader's) half in the overlay's yellow (#ffdb00, within 8-bit rounding). */
    const yellowPixels = () =>
      page.evaluate(() => {
        const canvas = document.querySelector('#pg')!.shadowRoot!.querySelector('canvas')!;
        const d = canvas.getContext('2d')!.getImageData(0, 0, Math.floor(canvas.width / 2), canvas.height).data;
        let n = 0;
        for (let i = 0; i < d.length; i += 4) if (d[i]! > 250 && Math.abs(d[i + 1]! - 219) <= 2 && d[i + 2]! < 5) n++;
        return n;
      });
    const lobes = (specular: string, diffuse: string) =>
      ['void brdfLobes(inout BrdfTerms t, Material m, vec3 diffuseF, float roughness) {', `  t.specular = ${specular};`, `  t.diffuse = ${diffuse};`, '}'].join(
        '\n',
      );
    // The reference at the default material (a dielectric, roughness 0.4) reflects at most ~0.75 of what arrives.
    const reference = await withTable();
    expect(Math.max(...reference.energyTable!)).toBeLessThan(1);
    expect(reference.measures!.energyGain).toBe(0);
    expect(await yellowPixels()).toBe(0);
    // Three times the reference's lobes: the red channel reflects 3 x 0.57 at normal incidence and more toward
    // grazing, above 1 at every n.v, so every surface pixel is marked (lit or not: the furnace is light from all round).
    await compileText(page, lobes('3.0 * t.D * t.V * t.F', '3.0 * (1.0 - diffuseF) * (1.0 - m.metallic) * m.albedo * Fd_Lambert()'));
    const tripled = await withTable();
    expect(Math.min(...tripled.energyTable!)).toBeGreaterThan(1.5);
    expect(tripled.measures!.energyGain).toBe(tripled.measures!.pixels);
    // Striped: about half the marked pixels are yellow, the others still show the picture.
    expect(await yellowPixels()).toBeGreaterThan(tripled.measures!.pixels / 4);
    await expect(page.locator('#pg').locator('.status')).toContainText('reflect more light than arrives');
    // A white Lambert reflects exactly what arrives: the GPU's albedo is 1 to 1e-4 (fp32 evaluation ~1e-6, the rule
    // exact on n.l / pi), well inside the limit of 1 + 1e-3, so nothing is marked.
    await page.evaluate(() => ((document.querySelector('#pg') as unknown as { albedo: string }).albedo = '#ffffff'));
    await compileText(page, lobes('vec3(0.0)', 'm.albedo * Fd_Lambert()'));
    const lambert = await withTable();
    for (const E of lambert.energyTable!) expect(Math.abs(E - 1)).toBeLessThan(1e-4);
    expect(lambert.measures!.energyGain).toBe(0);
    expect(await yellowPixels()).toBe(0);
  });

  test('the text is kept across a reload; Reset brings the start back (and is kept too)', async ({ page }) => {
    const text = [...D_GGX_LINES.slice(0, 4), '  return 2.0 * k * k * INV_PI; // kept', '}'].join('\n');
    await compileText(page, text);
    await page.waitForFunction(() => Object.keys(localStorage).some((k) => k.startsWith('pbr-playground:')));
    await page.reload();
    await firstCompile(page);
    expect(await page.evaluate(() => (document.querySelector('#pg') as unknown as { source: string }).source)).toBe(text);
    await page.locator('#pg').getByRole('button', { name: 'Reset to the start' }).click();
    await expect
      .poll(() => page.evaluate(() => (document.querySelector('#pg') as unknown as { source: string }).source))
      .toContain('saturateMediump(k * k * INV_PI);');
    // The page's link follows the reader after its pause (300 ms): once it has, it no longer holds the text.
    await expect
      .poll(async () => {
        const state = decodeLink(fragmentState(await page.evaluate(() => location.hash)) ?? '');
        return state.ok ? (state.state.w.find((e) => e.k === 'pg')?.x?.source ?? null) : null;
      })
      .toBeNull();
    await page.reload();
    await firstCompile(page);
    expect(await page.evaluate(() => (document.querySelector('#pg') as unknown as { source: string }).source)).not.toContain('// kept');
  });

  test('keyboard only: Tab into the editor, type, Tab indents, Escape then Tab leaves; the focus is visible; the diff shows changes', async ({ page }) => {
    const diff = page.locator('#pg').getByRole('button', { name: 'Show changes from the start' });
    await diff.focus();
    await page.keyboard.press('Tab');
    const inEditor = () => page.evaluate(() => document.querySelector('#pg')!.shadowRoot!.activeElement?.classList.contains('cm-content') ?? false);
    expect(await inEditor()).toBe(true);
    const outline = await page
      .locator('#pg')
      .locator('.editor')
      .evaluate((e) => getComputedStyle(e).outlineStyle);
    expect(outline).not.toBe('none');
    await page.keyboard.press('Control+End');
    await page.keyboard.type('\n// typed');
    await page.keyboard.press('Tab');
    expect(await inEditor()).toBe(true);
    await page.keyboard.press('Escape');
    await page.keyboard.press('Tab');
    expect(await inEditor()).toBe(false);
    expect(await page.evaluate(() => (document.querySelector('#pg') as unknown as { source: string }).source)).toMatch(/\n {2}\/\/ typed$/); // Tab indented the typed line
    // Enter on the focused diff button: the inserted line is marked as a change.
    await diff.focus();
    await page.keyboard.press('Enter');
    await expect(diff).toHaveAttribute('aria-pressed', 'true');
    await expect(page.locator('#pg').locator('.cm-changedLine').first()).toBeVisible();
  });
});

test("a lost WebGL context comes back: the reader's sphere draws the same picture and a new text still compiles", async ({ page }) => {
  test.setTimeout(120_000);
  await page.goto(FIXTURE);
  await page.evaluate(() => localStorage.clear());
  await page.reload();
  const scaled = [...D_GGX_LINES.slice(0, 4), '  return 3.0 * k * k * INV_PI;', '}'].join('\n');
  await firstCompile(page);
  const before = await compileText(page, scaled);
  expect(before.compiled).toBe(true);
  await page.evaluate(() => {
    const gl = window.__pbrRenderer!.renderer.getContext();
    (window as unknown as { __lose: WEBGL_lose_context }).__lose = gl.getExtension('WEBGL_lose_context')!;
    (window as unknown as { __lose: WEBGL_lose_context }).__lose.loseContext();
  });
  await expect.poll(async () => (await stats(page)).contextLosses).toBe(1);
  await page.evaluate(() => (window as unknown as { __lose: WEBGL_lose_context }).__lose.restoreContext());
  await expect.poll(async () => (await stats(page)).contextRestores).toBe(1);
  await waitIdle(page);
  await expectRendered(page, '#pg');
  await expectRendered(page, '#other');
  // Redrawn on the new context from the same text: the same measured difference (one program, same inputs).
  expect((await readout(page)).measures!.maxDifference).toBe(before.measures!.maxDifference);
  const after = await compileText(page, D_GGX_LINES.join('\n'));
  expect(after.compiled).toBe(true);
  expect(after.measures!.maxDifference).toBe(0);
});

test('the playground page: every exercise listed, the exercise graded, passing remembered; no serious axe violation', async ({ page }) => {
  test.setTimeout(180_000);
  await page.goto('/playground.html?exercise=fresnel-schlick');
  await page.evaluate(() => localStorage.clear());
  await page.reload();
  await expect(page.locator('.exercise-list li')).toHaveCount(6);
  const sel = '#exercise-playground';
  await page.locator(sel).scrollIntoViewIfNeeded();
  await page.waitForFunction((s) => ((document.querySelector(s) as unknown as { readout: PlaygroundReadout }).readout.checks.length ?? 0) > 0, sel, {
    timeout: 120_000,
  });
  const starter = await readout(page, sel);
  expect(starter.compiled).toBe(true);
  expect(starter.passed).toBe(false);
  expect(starter.checks.some((c) => !c.passed)).toBe(true);
  // Each failed check shows where: the starter's F_Schlick differs from the reference, so its check plots
  // yours against the reference over v.h (a curve per side, a ring at the worst input), and says so in words.
  const failedFigure = page.locator(sel).locator('.check-list li.fail .check-figure').first();
  await expect(failedFigure).toBeVisible();
  await expect(failedFigure.locator('path.yours')).toHaveCount(1);
  await expect(failedFigure.locator('path.reference')).toHaveCount(1);
  await expect(failedFigure.locator('circle.worst')).toHaveCount(1);
  await expect(failedFigure.locator('figcaption')).toContainText('against the reference');
  expect(await seriousAxeViolations(page)).toEqual([]);
  // The exercise's own solution passes every check, and the pass is remembered after a reload.
  const solution = await page.evaluate(async () => {
    const m = (await import('/src/widgets/playground/exercises/index.ts' as string)) as typeof import('../../src/widgets/playground/exercises/index.ts');
    return m.exerciseById('fresnel-schlick')!.solution;
  });
  await page.evaluate(([s, t]) => ((document.querySelector(s!) as unknown as { source: string }).source = t!), [sel, solution]);
  await page.waitForFunction((s) => (document.querySelector(s) as unknown as { readout: PlaygroundReadout }).readout.passed, sel, { timeout: 120_000 });
  // Nothing fails, so nothing is plotted.
  await expect(page.locator(sel).locator('.check-figure')).toHaveCount(0);
  await page.reload();
  await expect(page.locator(sel).locator('.passed')).toBeVisible();
});

test('ten playgrounds share the one WebGL context, and each draws its own F90', async ({ page }) => {
  test.setTimeout(180_000);
  await countContexts(page);
  await page.setViewportSize({ width: 1280, height: 900 });
  await page.goto('/tests/e2e/fixtures/playground-ten.html');
  for (let i = 0; i < 10; i++) {
    await page.locator(`#p${i}`).scrollIntoViewIfNeeded();
    const r = await firstCompile(page, `#p${i}`);
    expect(r.compiled, `#p${i}: ${JSON.stringify(r.errors)}`).toBe(true);
  }
  await waitIdle(page);
  expect((await contextCounts(page)).webgl).toBe(1);
  // F90 = 0 and F90 = 1 give different pictures (a rim that does or does not brighten).
  await page.locator('#p0').scrollIntoViewIfNeeded();
  await waitIdle(page);
  const first = await readout(page, '#p0');
  await page.locator('#p9').scrollIntoViewIfNeeded();
  await waitIdle(page);
  const last = await readout(page, '#p9');
  expect(first.measures!.maxDifference).toBeGreaterThan(last.measures!.maxDifference);
});
