/**
 * <pbr-energy> as a person uses it: the headline numbers and every drawn curve are the TS
 * reference (read back from the SVG through its tick labels), the shaded band is the lost energy
 * 1 - E, the read-out cursor works by keyboard and pointer, bad or unknown attributes give a
 * message, `change` carries { name, value, source }, and the widget is accessible. Node-side
 * numbers are computed here from src/brdf.
 */
import { expect, test, type Page } from '@playwright/test';
import { averageAlbedo, directionalAlbedo, type GeometryModel } from '../../src/brdf/index.ts';
import type { PbrEnergy } from '../../src/widgets/energy/element.ts';
import { captureConsole, seriousAxeViolations } from './helpers';
import { pathPoints } from './helpers/svg';

const PAGE = '/tests/e2e/pages/plots.html?only=energy';
/** d3-path writes coordinates with 3 decimals: each is off by <= 5e-4 px. */
const COORD_ROUNDING = 5e-4;
const HC = { geometry: 'smith-height-correlated' as GeometryModel, multiScatter: false };

async function ready(page: Page) {
  await page.evaluate(() => document.querySelector<PbrEnergy>('#energy')!.ready);
}

async function readout(page: Page) {
  await ready(page);
  return page.evaluate(() => JSON.parse(JSON.stringify(document.querySelector<PbrEnergy>('#energy')!.readout)));
}

/** Tick labels with their pixel positions, and curve paths, as drawn in one panel. */
async function panel(page: Page, kind: 'albedo' | 'average') {
  return page.evaluate((k) => {
    const root = document.querySelector('#energy')!.shadowRoot!;
    const fig = root.querySelector(`figure.panel.${k}`)!;
    const texts = [...fig.querySelectorAll('svg.plot .grid > text')].map((t) => ({
      label: t.textContent!,
      x: Number(t.getAttribute('x')),
      y: Number(t.getAttribute('y')),
      anchor: t.getAttribute('text-anchor'),
    }));
    const paths: Record<string, string> = {};
    for (const p of fig.querySelectorAll('path.curve')) paths[p.getAttribute('data-curve')!] = p.getAttribute('d')!;
    const lost = fig.querySelector('path.lost');
    return { texts, paths, lost: lost ? { curve: lost.getAttribute('data-curve')!, d: lost.getAttribute('d')! } : null };
  }, kind);
}

/** Inverse axis maps from the tick labels a person reads (y ticks end-anchored, x ticks centred). */
function axesFromTicks(texts: { label: string; x: number; y: number; anchor: string | null }[]) {
  const numeric = texts.filter((t) => t.label !== '' && Number.isFinite(Number(t.label)));
  // The y labels end at the left axis (one x for all); the x axis's last label also ends (at the
  // plot's right edge, below it), and its first starts at the axis: the centred x labels are enough.
  const ends = numeric.filter((t) => t.anchor === 'end');
  const leftAxis = Math.min(...ends.map((t) => t.x));
  const yT = ends.filter((t) => t.x === leftAxis).sort((a, b) => Number(a.label) - Number(b.label));
  const xT = numeric.filter((t) => t.anchor === 'middle').sort((a, b) => Number(a.label) - Number(b.label));
  const lin = (p0: number, v0: number, p1: number, v1: number) => (p: number) => v0 + ((p - p0) * (v1 - v0)) / (p1 - p0);
  const x0 = xT[0]!;
  const x1 = xT[xT.length - 1]!;
  const y0 = yT[0]!;
  const y1 = yT[yT.length - 1]!;
  const xPerPx = (Number(x1.label) - Number(x0.label)) / (x1.x - x0.x);
  const yPerPx = (Number(y1.label) - Number(y0.label)) / (y0.y - y1.y);
  return {
    x: lin(x0.x, Number(x0.label), x1.x, Number(x1.label)),
    y: lin(y0.y, Number(y0.label), y1.y, Number(y1.label)),
    xPerPx,
    yPerPx,
  };
}

test('the headline numbers are the reference: 1 - ln 2 facing the viewer, about 41% on average', async ({ page }) => {
  await page.goto(PAGE);
  const r = await readout(page);
  expect(r.roughness).toBe(1);
  // Same float64 code in the page and in Node: equal to the last bits (1e-12 relative).
  const facing = directionalAlbedo(1, 1, HC);
  const average = averageAlbedo(1, HC);
  expect(r.single.facing).toBeCloseTo(facing, 12);
  expect(r.single.average).toBeCloseTo(average, 12);
  // The physics the plot is there to show (REFERENCES: split sum, known values).
  expect(r.single.facing).toBeCloseTo(1 - Math.LN2, 9);
  expect(Math.abs(r.single.average - 0.41)).toBeLessThan(0.005);
  expect(r.oneMinusLn2).toBe(1 - Math.LN2);
  const headline = page.locator('#energy .headline');
  await expect(headline.locator('.facing')).toHaveText(`${(100 * facing).toFixed(1)}%`);
  await expect(headline.locator('.average')).toHaveText(`${(100 * average).toFixed(1)}%`);
  await expect(headline.locator('.lost')).toHaveText(`${(100 * (1 - average)).toFixed(1)}%`);
  await expect(headline).toContainText(`1 − ln 2 = ${(100 * (1 - Math.LN2)).toFixed(2)}%`);
  // Compensated: the energy comes back (to the 32 x 32 table's interpolation error, < 0.01).
  expect(Math.abs(r.compensated.facing - 1)).toBeLessThan(0.01);
  expect(Math.abs(r.compensated.average - 1)).toBeLessThan(0.01);
});

test('every drawn curve is the reference, read back through the tick labels', async ({ page }) => {
  await page.goto(PAGE);
  await page.evaluate(() => document.querySelector('#energy')!.setAttribute('roughness', '0.6'));
  const r = await readout(page);
  expect(r.complete).toBe(true);
  for (const kind of ['albedo', 'average'] as const) {
    const p = await panel(page, kind);
    const axes = axesFromTicks(p.texts);
    expect(Object.keys(p.paths).length).toBe(6);
    for (const [id, d] of Object.entries(p.paths)) {
      const [geometry, sc] = id.split('/') as [GeometryModel, string];
      const model = { geometry, multiScatter: sc === 'ms' };
      const pts = pathPoints(d);
      expect(pts.length).toBe(kind === 'albedo' ? 65 : 21);
      // Sample a third of the vertices (the E_avg ones cost ~50 integrals each in Node).
      for (const [px, py] of pts.filter((_, i) => i % 3 === 0)) {
        const x = axes.x(px);
        const f = (t: number) => (kind === 'albedo' ? directionalAlbedo(t, 0.6, model) : averageAlbedo(t, model));
        const expected = f(x);
        // x is known to COORD_ROUNDING px: allow the curve's change over that (measured on the
        // reference), plus the rounding of y.
        const dx = COORD_ROUNDING * axes.xPerPx;
        const slope = Math.max(Math.abs(f(x + dx) - expected), Math.abs(f(Math.max(1e-6, x - dx)) - expected));
        const tol = slope + COORD_ROUNDING * axes.yPerPx + 1e-9;
        expect(Math.abs(axes.y(py) - expected), `${id} at x = ${x}`).toBeLessThanOrEqual(tol);
      }
    }
  }
});

test('the shaded band is the lost energy 1 - E of the highlighted model', async ({ page }) => {
  await page.goto(PAGE);
  const r = await readout(page);
  const p = await panel(page, 'albedo');
  expect(p.lost?.curve).toBe('smith-height-correlated/ss');
  const axes = axesFromTicks(p.texts);
  // Shoelace area of the band polygon, in plot units, against the trapezoid integral of 1 - E
  // over the same nodes (both piecewise linear, so they agree to the coordinate rounding).
  const poly = pathPoints(p.lost!.d).map(([x, y]) => [axes.x(x), axes.y(y)] as const);
  let area = 0;
  for (let i = 0; i < poly.length; i++) {
    const [x0, y0] = poly[i]!;
    const [x1, y1] = poly[(i + 1) % poly.length]!;
    area += x0 * y1 - x1 * y0;
  }
  area = Math.abs(area) / 2;
  const curve = r.albedo.find((c: { geometry: string; multiScatter: boolean }) => c.geometry === 'smith-height-correlated' && !c.multiScatter).points as {
    x: number;
    y: number;
  }[];
  let lost = 0;
  for (let i = 1; i < curve.length; i++) lost += ((2 - curve[i]!.y - curve[i - 1]!.y) / 2) * (curve[i]!.x - curve[i - 1]!.x);
  expect(Math.abs(area - lost)).toBeLessThan(1e-4);
  // Its upper edge is the line E = 1 (what a lossless BRDF would reflect), to the y rounding.
  const top = poly.filter(([, y]) => y > 0.999);
  expect(top.length).toBe(curve.length);
  for (const [, y] of top) expect(Math.abs(y - 1)).toBeLessThan(COORD_ROUNDING * axes.yPerPx + 1e-12);
});

test('the read-out cursor: keyboard and hover', async ({ page }) => {
  await page.goto(PAGE);
  await ready(page);
  const cursor = page.locator('#energy figure.albedo').getByRole('slider', { name: 'Read-out position n·v' });
  await cursor.focus();
  await cursor.press('Home');
  let r = await readout(page);
  const first = r.cursor.albedo;
  expect(first.x).toBeCloseTo(1 / 256, 15);
  for (const v of first.values) expect(v.y).toBe(directionalAlbedo(first.x, 1, v));
  const table = page.locator('#energy figure.albedo table.values');
  await expect(table.locator('.cursor-x')).toHaveText(first.x.toFixed(3));
  const hcCell = table.locator('td.e[data-curve="smith-height-correlated/ss"]');
  await expect(hcCell).toHaveText(directionalAlbedo(first.x, 1, HC).toFixed(3));
  await cursor.press('ArrowRight');
  r = await readout(page);
  expect(r.cursor.albedo.x).toBeCloseTo(1 / 64, 15);
  await expect(cursor).toHaveAttribute(
    'aria-valuetext',
    new RegExp(`^n·v 0\\.016: Schlick-GGX ${directionalAlbedo(1 / 64, 1, { geometry: 'schlick-ggx' }).toFixed(3)}`),
  );

  // Hover at n·v = 0.5: the cursor snaps to that node.
  const box = (await page.locator('#energy figure.albedo svg.overlay').boundingBox())!;
  const frac = await page.evaluate(() => {
    const svg = document.querySelector('#energy')!.shadowRoot!.querySelector<SVGSVGElement>('figure.albedo svg.overlay')!;
    const rect = svg.querySelector('rect')!;
    const x0 = Number(rect.getAttribute('x'));
    const w = Number(rect.getAttribute('width'));
    return (x0 + 0.5 * w) / svg.viewBox.baseVal.width;
  });
  await page.mouse.move(box.x + frac * box.width, box.y + box.height / 2);
  r = await readout(page);
  expect(r.cursor.albedo.x).toBe(0.5);
  await expect(table.locator('.cursor-x')).toHaveText('0.500');
  await expect(hcCell).toHaveText(directionalAlbedo(0.5, 1, HC).toFixed(3));
});

test('roughness slider: a change event per accepted value, then new curves', async ({ page }) => {
  await page.goto(PAGE);
  await ready(page);
  await page.evaluate(() => {
    const w = window as unknown as { changes: unknown[] };
    w.changes = [];
    document.querySelector('#energy')!.addEventListener('change', (e) => w.changes.push((e as CustomEvent).detail));
  });
  const slider = page.locator('#energy').getByRole('slider', { name: 'Roughness', exact: true });
  await slider.focus();
  for (let i = 0; i < 10; i++) await slider.press('ArrowLeft');
  const r = await readout(page);
  expect(r.roughness).toBeCloseTo(0.9, 12);
  expect(r.single.facing).toBeCloseTo(directionalAlbedo(1, r.roughness, HC), 12);
  expect(r.albedo[0].points[64].y).toBe(directionalAlbedo(1, r.roughness, { geometry: 'schlick-ggx' }));
  // The base element's change event, the same on every widget: { name, value, source } at once
  // for every accepted value (the numbers follow once `ready` resolves).
  const changes = await page.evaluate(() => (window as unknown as { changes: unknown[] }).changes);
  expect(changes).toHaveLength(10);
  for (const c of changes) expect(c).toMatchObject({ name: 'roughness', source: 'control' });
  expect(changes.at(-1)).toEqual({ name: 'roughness', value: r.roughness, source: 'control' });
  await expect(page.locator('#energy .headline')).toContainText('roughness 0.90');
  // An attribute fires it too.
  await page.evaluate(() => document.querySelector('#energy')!.setAttribute('view', 'albedo'));
  expect(await page.evaluate(() => (window as unknown as { changes: unknown[] }).changes.at(-1))).toEqual({
    name: 'view',
    value: 'albedo',
    source: 'attribute',
  });
});

test('an unknown attribute: a visible message naming the nearest one, and one console warning', async ({ page }) => {
  const log = captureConsole(page);
  await page.goto(PAGE);
  await ready(page);
  const text = 'roughnes is not an attribute of <pbr-energy> (did you mean roughness?); ignored.';
  await page.evaluate(() => document.querySelector('#energy')!.setAttribute('roughnes', '0.5'));
  const box = page.locator('#energy .messages');
  await expect(box).toBeVisible();
  await expect(box.locator('li')).toHaveText([text]);
  // A second value of the same attribute does not warn again.
  await page.evaluate(() => document.querySelector('#energy')!.setAttribute('roughnes', '0.4'));
  const r = await readout(page);
  expect(r.roughness).toBe(1);
  expect(r.messages).toEqual([text]);
  expect(log.warnings.filter((w) => w.includes('roughnes'))).toEqual([`[pbr] ${text}`]);
  await page.evaluate(() => document.querySelector('#energy')!.removeAttribute('roughnes'));
  await expect(box).toBeHidden();
  expect(log.errors).toEqual([]);
});

test('bad attributes: clamped or refused with a visible message; view picks a panel', async ({ page }) => {
  const log = captureConsole(page);
  await page.goto(PAGE);
  await page.evaluate(() => {
    const el = document.querySelector('#energy')!;
    el.setAttribute('roughness', '2.5');
    el.setAttribute('view', 'sideways');
    el.setAttribute('geometry', 'beckmann');
  });
  const r = await readout(page);
  expect(r.roughness).toBe(1);
  expect(r.view).toBe('both');
  expect(r.geometry).toBe('smith-height-correlated');
  const messages = page.locator('#energy .messages li');
  await expect(messages).toHaveCount(3);
  await expect(messages.first()).toContainText('roughness="2.5" is outside [0, 1]');
  expect(log.warnings.filter((w) => w.startsWith('[pbr]')).length).toBe(3);
  await page.evaluate(() => document.querySelector('#energy')!.setAttribute('view', 'albedo'));
  await expect(page.locator('#energy figure.average')).toBeHidden();
  await expect(page.locator('#energy figure.albedo')).toBeVisible();
  expect(log.errors).toEqual([]);
});

test('no serious or critical accessibility violations (both widgets on one page)', async ({ page }) => {
  await page.goto('/tests/e2e/pages/plots.html');
  await ready(page);
  expect(await seriousAxeViolations(page)).toEqual([]);
  await expect(page.locator('#energy svg.plot[role="img"]')).toHaveCount(2);
});

test('screenshot golden', async ({ page }) => {
  await page.goto(PAGE);
  await ready(page);
  // Byte-identical run to run here; 0.1% of the pixels absorbs antialiasing changes from a
  // Chromium update, while one curve or the lost-energy label covers more than that.
  await expect(page.locator('#energy')).toHaveScreenshot('energy-default.png', { maxDiffPixelRatio: 0.001 });
});

/** Page coordinates of n·v = `nv` on the albedo plot's cursor target, half-way up. */
async function albedoPoint(page: Page, nv: number): Promise<{ x: number; y: number }> {
  const box = (await page.locator('#energy figure.albedo svg.overlay').boundingBox())!;
  const frac = await page.evaluate((v) => {
    const svg = document.querySelector('#energy')!.shadowRoot!.querySelector<SVGSVGElement>('figure.albedo svg.overlay')!;
    const rect = svg.querySelector('rect')!;
    return (Number(rect.getAttribute('x')) + v * Number(rect.getAttribute('width'))) / svg.viewBox.baseVal.width;
  }, nv);
  return { x: box.x + frac * box.width, y: box.y + box.height / 2 };
}

test.describe('the read-out without a mouse', () => {
  test.use({ hasTouch: true });

  test('a tap pins the read-out, a second tap moves it, a tap outside clears it', async ({ page }) => {
    await page.goto(PAGE);
    await ready(page);
    const figure = page.locator('#energy figure.albedo');
    const cursorX = async () => (await readout(page)).cursor.albedo.x as number;
    // At rest the cursor is at n·v = 1 (facing the viewer).
    expect(await cursorX()).toBe(1);
    let p = await albedoPoint(page, 0.5);
    await page.touchscreen.tap(p.x, p.y);
    expect(await cursorX()).toBe(0.5);
    await expect(figure).toHaveClass(/\bpinned\b/);
    await expect(figure.locator('table.values .cursor-x')).toHaveText('0.500');
    // A pinned read-out stays where it was tapped while a mouse passes over the plot.
    const q = await albedoPoint(page, 0.75);
    await page.mouse.move(q.x, q.y);
    expect(await cursorX()).toBe(0.5);
    p = await albedoPoint(page, 0.25);
    await page.touchscreen.tap(p.x, p.y);
    expect(await cursorX()).toBe(0.25);
    const heading = (await page.locator('h1').boundingBox())!;
    await page.touchscreen.tap(heading.x + 5, heading.y + heading.height / 2);
    expect(await cursorX()).toBe(1);
    await expect(figure).not.toHaveClass(/\bpinned\b/);
  });

  test('keys move the read-out, with a focus ring and a live read-out; Escape clears it', async ({ page }) => {
    await page.goto(PAGE);
    await ready(page);
    const cursor = page.locator('#energy figure.albedo').getByRole('slider', { name: 'Read-out position n·v' });
    await cursor.focus();
    await page.keyboard.press('ArrowLeft');
    const r = await readout(page);
    expect(r.cursor.albedo.x).toBe(63 / 64);
    const live = page.locator('#energy figure.albedo [aria-live="polite"]');
    await expect(live).toHaveText(new RegExp(`^n·v 0\\.984: Schlick-GGX ${directionalAlbedo(63 / 64, 1, { geometry: 'schlick-ggx' }).toFixed(3)}`));
    // The focus ring: the focused plot's outline is drawn (no stroke when it is not focused).
    const stroke = () => cursor.evaluate((el) => `${getComputedStyle(el).strokeWidth} ${getComputedStyle(el).stroke}`);
    expect(await stroke()).not.toMatch(/none/);
    await page.keyboard.press('Escape');
    expect((await readout(page)).cursor.albedo.x).toBe(1);
    await cursor.blur();
    expect(await stroke()).toMatch(/none/);
  });
});
