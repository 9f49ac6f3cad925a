/**
 * <pbr-lobe> as a person uses it: the drawn curves are the TS reference (read back out of the
 * SVG through its tick labels), the handle moves v by keyboard and pointer, the CSV holds the
 * plotted numbers, bad attributes are clamped with a visible message, a pick is followed, and
 * the widget is accessible. Numbers on the Node side are computed here from src/brdf.
 */
import { expect, test, type Page } from '@playwright/test';
import { readFile } from 'node:fs/promises';
import { evaluateBrdf, resolveModel, type Material, type Model, type Vec3 } from '../../src/brdf/index.ts';
import { hexToLinear } from '../../src/color/srgb.ts';
import { parseCsv } from '../../src/plots/csv.ts';
import type { PbrLobe } from '../../src/widgets/lobe/element.ts';
import { captureConsole, readoutOf, seriousAxeViolations } from './helpers';
import { pathPoints } from './helpers/svg';

const PAGE = '/tests/e2e/pages/plots.html?only=lobe';
const DEG = Math.PI / 180;
/** d3-path writes coordinates with 3 decimals (line.digits default): each is off by <= 5e-4 px. */
const COORD_ROUNDING = 5e-4;

// Rec. 709 luminance of linear RGB (ITU-R BT.709-6), the lobe's default channel, written out here
// so the test does not borrow the widget's own helper.
const Y = (c: Vec3) => 0.2126 * c[0] + 0.7152 * c[1] + 0.0722 * c[2];

interface Readout {
  theta: number;
  phi: number;
  roughness: number;
  metallic: number;
  albedoHex: string;
  mirror: number;
  quantity: 'fr-cos' | 'fr';
  scale: 'linear' | 'log';
  axis: [number, number];
  main: {
    model: string;
    peak: { angle: number; value: number };
    specularPeak: { angle: number; value: number };
    offSpecular: number;
    directionalAlbedo: number | null;
  };
  compare: { model: string; peak: { angle: number; value: number } } | null;
  pickedLight: number | null;
  messages: string[];
}

async function readout(page: Page, sel = '#lobe'): Promise<Readout> {
  return readoutOf<Readout>(page, sel);
}

/** Everything a person sees of the plot, as numbers: tick labels with their radii, curve vertices. */
async function drawn(page: Page, sel = '#lobe') {
  return page.evaluate((s) => {
    const root = document.querySelector(s)!.shadowRoot!;
    const ticks = [...root.querySelectorAll('.radial-tick')].map((g) => ({
      label: g.querySelector('text')!.textContent!,
      x: Number(g.querySelector('text')!.getAttribute('x')),
    }));
    const d = (cls: string) => root.querySelector(`path.${cls}`)?.getAttribute('d') ?? '';
    const line = (cls: string) => {
      const l = root.querySelector(`line.${cls}`)!;
      return { x: Number(l.getAttribute('x2')), y: Number(l.getAttribute('y2')) };
    };
    const dot = root.querySelector('circle.dot-peak')!;
    return {
      ticks,
      total: d('curve-total'),
      specular: d('curve-specular'),
      compareTotal: d('curve-compare-total'),
      view: line('ray-view'),
      mirror: line('ray-mirror'),
      peakDot: { x: Number(dot.getAttribute('cx')), y: Number(dot.getAttribute('cy')) },
      title: root.querySelector('svg.plot > title')!.textContent!,
      desc: root.querySelector('svg.plot > desc')!.textContent!,
    };
  }, sel);
}

/** The radial scale as the tick labels state it: linear through the labelled radii, or log. */
function scaleFromTicks(ticks: { label: string; x: number }[], kind: 'linear' | 'log') {
  const a = ticks[0]!;
  const b = ticks[ticks.length - 1]!;
  const [va, vb] = [Number(a.label), Number(b.label)];
  if (kind === 'linear') {
    const k = (b.x - a.x) / (vb - va);
    return (v: number) => a.x + (v - va) * k;
  }
  const k = (b.x - a.x) / Math.log10(vb / va);
  return (v: number) => Math.max(0, a.x + Math.log10(v / va) * k);
}

/** The reference lobe value toward signed angle t in the slice phi (the test's own construction). */
function referenceLobe(m: Material, model: Model, thetaV: number, phi: number, t: number, quantity: 'fr-cos' | 'fr', part: 'total' | 'specular' = 'total') {
  const v: Vec3 = [-Math.sin(thetaV), 0, Math.cos(thetaV)];
  const l: Vec3 = [Math.sin(t) * Math.cos(phi), Math.sin(t) * Math.sin(phi), Math.cos(t)];
  const f = evaluateBrdf(m, [0, 0, 1], v, l, model);
  const value = part === 'total' ? Y(f.diffuse) + Y(f.specular) : Y(f.specular);
  return value * (quantity === 'fr-cos' ? Math.max(0, Math.cos(t)) : 1);
}

/**
 * Every vertex of a drawn curve (radius >= 20 px) lies where the reference puts it. A vertex's
 * coordinates are rounded to COORD_ROUNDING, so its angle is known to within
 * dt = sqrt(2) COORD_ROUNDING / r; the radius may differ from the reference by the rounding plus
 * the lobe's slope over dt.
 */
function expectCurveIsReference(d: string, radiusOf: (v: number) => number, value: (t: number) => number) {
  const pts = pathPoints(d).filter(([x, y]) => Math.hypot(x, y) >= 20);
  expect(pts.length).toBeGreaterThan(50);
  for (const [x, y] of pts) {
    const r = Math.hypot(x, y);
    const t = Math.atan2(x, -y);
    const dt = (Math.SQRT2 * COORD_ROUNDING) / r;
    const r0 = radiusOf(value(t));
    const slope = Math.max(Math.abs(radiusOf(value(t + dt)) - r0), Math.abs(radiusOf(value(t - dt)) - r0));
    expect(Math.abs(r - r0), `vertex at ${(t / DEG).toFixed(3)} deg`).toBeLessThanOrEqual(Math.SQRT2 * COORD_ROUNDING + slope + 1e-9);
  }
}

const pageMaterial = (): Material => ({ albedo: hexToLinear('#d8b070'), metallic: 1, roughness: 0.4 });

test.describe('plotted values are the reference', () => {
  test('linear scale: total and specular curves, the comparison, the peak and the mirror', async ({ page }) => {
    await page.goto(PAGE);
    const r = await readout(page);
    expect(r.theta).toBe(60);
    const s = await drawn(page);
    const radiusOf = scaleFromTicks(s.ticks, 'linear');
    const m = pageMaterial();
    const main = resolveModel({ geometry: 'smith-height-correlated' });
    const cmp = resolveModel({ geometry: 'schlick-ggx' });
    expectCurveIsReference(s.total, radiusOf, (t) => referenceLobe(m, main, 60 * DEG, 0, t, 'fr-cos'));
    expectCurveIsReference(s.specular, radiusOf, (t) => referenceLobe(m, main, 60 * DEG, 0, t, 'fr-cos', 'specular'));
    expectCurveIsReference(s.compareTotal, radiusOf, (t) => referenceLobe(m, cmp, 60 * DEG, 0, t, 'fr-cos'));

    // The peak read-out is the reference's value there, and nothing on a fine grid beats it.
    const peakT = r.main.peak.angle * DEG;
    expect(r.main.peak.value).toBeCloseTo(referenceLobe(m, main, 60 * DEG, 0, peakT, 'fr-cos'), 12);
    let gridMax = 0;
    for (let i = 0; i <= 36000; i++) gridMax = Math.max(gridMax, referenceLobe(m, main, 60 * DEG, 0, -Math.PI / 2 + (Math.PI * i) / 36000, 'fr-cos'));
    expect(gridMax).toBeLessThanOrEqual(r.main.peak.value * (1 + 1e-12));
    // The peak dot is drawn at that angle and value (to the coordinate rounding).
    const dotR = Math.hypot(s.peakDot.x, s.peakDot.y);
    expect(Math.abs(Math.atan2(s.peakDot.x, -s.peakDot.y) - peakT)).toBeLessThan((2 * COORD_ROUNDING) / dotR);
    expect(Math.abs(dotR - radiusOf(r.main.peak.value))).toBeLessThan(2 * COORD_ROUNDING);
    // Mirror ray at +theta_v, v at -theta_v.
    expect(r.mirror).toBeCloseTo(60, 12);
    expect(Math.atan2(s.mirror.x, -s.mirror.y) / DEG).toBeCloseTo(60, 3);
    expect(Math.atan2(s.view.x, -s.view.y) / DEG).toBeCloseTo(-60, 3);
    expect(r.compare?.model).toContain('Schlick-GGX');
  });

  test('log scale, f_r alone, out-of-plane slice', async ({ page }) => {
    await page.goto(PAGE);
    await page.evaluate(() => {
      const el = document.querySelector('#lobe')!;
      el.setAttribute('scale', 'log');
      el.setAttribute('quantity', 'fr');
      el.setAttribute('phi', '30');
      el.setAttribute('theta', '75');
    });
    const r = await readout(page);
    expect([r.scale, r.quantity, r.phi, r.theta]).toEqual(['log', 'fr', 30, 75]);
    const s = await drawn(page);
    // Decade labels only, four decades (src/plots/polar.ts LOG_DECADES).
    const values = s.ticks.map((t) => Number(t.label));
    for (let i = 1; i < values.length; i++) expect(values[i]! / values[i - 1]!).toBeCloseTo(10, 10);
    expect(values.length).toBe(5);
    const radiusOf = scaleFromTicks(s.ticks, 'log');
    const m = pageMaterial();
    const main = resolveModel({ geometry: 'smith-height-correlated' });
    // Below the inner decade the curve sits at the centre; compare only vertices above it.
    const floor = values[0]!;
    expectCurveIsReference(s.total, radiusOf, (t) => Math.max(floor, referenceLobe(m, main, 75 * DEG, 30 * DEG, t, 'fr')));
    // Out of plane the mirror direction is projected onto the slice: atan(tan(theta) cos(phi)).
    expect(r.mirror).toBeCloseTo(Math.atan(Math.tan(75 * DEG) * Math.cos(30 * DEG)) / DEG, 10);
    expect(s.title).toContain('slice at φ = 30°');
  });

  test('at grazing view the peak and the mirror are marked apart (off-specular peak)', async ({ page }) => {
    await page.goto(PAGE);
    await page.evaluate(() => {
      const el = document.querySelector('#lobe')!;
      el.setAttribute('quantity', 'fr');
      el.setAttribute('theta', '80');
      el.setAttribute('roughness', '0.5');
      el.removeAttribute('compare');
    });
    const r = await readout(page);
    const s = await drawn(page);
    // Torrance and Sparrow 1967: the f_r peak moves toward grazing, beyond the mirror direction.
    expect(r.main.specularPeak.angle).toBeGreaterThan(r.mirror + 2);
    const peakAngle = Math.atan2(s.peakDot.x, -s.peakDot.y) / DEG;
    const mirrorAngle = Math.atan2(s.mirror.x, -s.mirror.y) / DEG;
    expect(peakAngle - mirrorAngle).toBeGreaterThan(2);
    await expect(page.locator('#lobe .readout')).toContainText(`+${r.main.offSpecular.toFixed(1)}° from the mirror`);
  });
});

test.describe('the view direction handle', () => {
  test('arrow keys, Page keys, Home and End move theta_v, with the value in degrees', async ({ page }) => {
    await page.goto(PAGE);
    const handle = page.locator('#lobe .handle');
    await page.evaluate(() => {
      const w = window as unknown as { changes: number; lastChange: unknown };
      w.changes = 0;
      document.querySelector('#lobe')!.addEventListener('change', (e) => {
        w.changes++;
        w.lastChange = (e as CustomEvent).detail;
      });
    });
    await handle.focus();
    for (let i = 0; i < 5; i++) await handle.press('ArrowRight');
    await expect(handle).toHaveAttribute('aria-valuenow', '65');
    await expect(handle).toHaveAttribute('aria-valuetext', '65.0° from the normal');
    await handle.press('ArrowLeft');
    await handle.press('PageDown');
    expect((await readout(page)).theta).toBe(54);
    await handle.press('End');
    expect((await readout(page)).theta).toBe(89);
    await handle.press('PageUp'); // already at the end: stays
    expect((await readout(page)).theta).toBe(89);
    await handle.press('Home');
    const r = await readout(page);
    expect(r.theta).toBe(0);
    expect(r.mirror).toBeCloseTo(0, 12);
    const s = await drawn(page);
    expect(Math.atan2(s.view.x, -s.view.y) / DEG).toBeCloseTo(0, 3);
    expect(s.desc).toContain('View direction at 0.0° from the normal');
    // One change event per key press that changed the value (the PageUp at the end did not),
    // each naming the parameter, its new value and the source (the base element's detail).
    expect(await page.evaluate(() => (window as unknown as { changes: number }).changes)).toBe(9);
    expect(await page.evaluate(() => (window as unknown as { lastChange: unknown }).lastChange)).toEqual({ name: 'theta', value: 0, source: 'keyboard' });
  });

  test('dragging the handle sets theta_v to the pointer angle', async ({ page }) => {
    await page.goto(PAGE);
    const handle = page.locator('#lobe .handle');
    const box = (await handle.boundingBox())!;
    // The plot centre from the overlay's CTM: drag to 30 deg from the normal on the left.
    const target = await page.evaluate(() => {
      const svg = document.querySelector('#lobe')!.shadowRoot!.querySelector<SVGSVGElement>('svg.overlay')!;
      const ctm = svg.getScreenCTM()!;
      const at = (x: number, y: number) => new DOMPoint(x, y).matrixTransform(ctm);
      const c = at(320, 298);
      const p = at(320 - 150 * Math.sin(Math.PI / 6), 298 - 150 * Math.cos(Math.PI / 6));
      return { c: { x: c.x, y: c.y }, p: { x: p.x, y: p.y } };
    });
    await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
    await page.mouse.down();
    await page.mouse.move((box.x + target.p.x) / 2, (box.y + target.p.y) / 2);
    await page.mouse.move(target.p.x, target.p.y);
    await page.mouse.up();
    // Pointer positions are whole CSS pixels at ~150 px from the centre: within 0.5 deg, then
    // rounded to the 0.1 deg the widget keeps.
    expect(Math.abs((await readout(page)).theta - 30)).toBeLessThanOrEqual(0.5);
    await expect(handle).toBeFocused();
  });
});

test('Download CSV saves the plotted numbers, which are the reference', async ({ page }) => {
  await page.goto(PAGE);
  const downloadP = page.waitForEvent('download');
  await page.locator('#lobe').getByRole('button', { name: 'Download CSV' }).click();
  const download = await downloadP;
  expect(download.suggestedFilename()).toMatch(/^pbr-lobe-theta60-phi0-r0\.4\.csv$/);
  const text = await readFile(await download.path(), 'utf8');
  const csv = parseCsv(text);
  expect(csv.meta.theta_v_deg).toBe('60');
  expect(csv.columns).toEqual(['theta_l_deg', 'l_x', 'l_y', 'l_z', 'diffuse', 'specular', 'total', 'compare_diffuse', 'compare_specular', 'compare_total']);
  expect(csv.rows.length).toBeGreaterThan(360);
  const m = pageMaterial();
  const main = resolveModel({ geometry: 'smith-height-correlated' });
  const cmp = resolveModel({ geometry: 'schlick-ggx' });
  for (const row of csv.rows) {
    const t = row[0]! * DEG;
    // Same float64 arithmetic in the page and in Node; 1e-12 relative allows only the degree
    // round trip of the angle column.
    const tol = (x: number) => 1e-12 * Math.max(1, Math.abs(x));
    const total = referenceLobe(m, main, 60 * DEG, 0, t, 'fr-cos');
    expect(Math.abs(row[6]! - total)).toBeLessThanOrEqual(tol(total));
    expect(row[6]).toBe(row[4]! + row[5]!);
    const cTotal = referenceLobe(m, cmp, 60 * DEG, 0, t, 'fr-cos');
    expect(Math.abs(row[9]! - cTotal)).toBeLessThanOrEqual(tol(cTotal));
  }
  // The file is what the `csv` property gives: a second export round-trips to the same rows.
  const again = parseCsv(await page.evaluate(() => document.querySelector<PbrLobe>('#lobe')!.csv));
  expect(again.rows).toEqual(csv.rows);
});

test('bad attributes are clamped or refused with a visible message and a console warning', async ({ page }) => {
  const log = captureConsole(page);
  await page.goto(PAGE);
  await page.evaluate(() => {
    const el = document.querySelector('#lobe')!;
    el.setAttribute('roughness', '7');
    el.setAttribute('theta', 'steep');
    el.setAttribute('compare', 'geometry:beckmann');
  });
  const r = await readout(page);
  expect(r.roughness).toBe(1);
  expect(r.theta).toBe(60); // refused: the previous value stays
  expect(r.compare).toBeNull();
  const messages = page.locator('#lobe .messages li');
  await expect(messages).toHaveCount(3);
  await expect(messages.nth(0)).toContainText('roughness="7" is outside [0, 1]; clamped to 1.00');
  await expect(messages.nth(1)).toContainText('theta="steep" is not a number');
  await expect(messages.nth(2)).toContainText('"geometry:beckmann"');
  expect(log.warnings.filter((w) => w.startsWith('[pbr]')).length).toBe(3);
  // A good value clears its message.
  await page.evaluate(() => document.querySelector('#lobe')!.setAttribute('roughness', '0.3'));
  await expect(messages).toHaveCount(2);
  expect(log.errors).toEqual([]);
});

test('the comparison picker sets compare and fires change with its name, value and source', async ({ page }) => {
  await page.goto(PAGE);
  await page.evaluate(() => {
    const w = window as unknown as { details: unknown[] };
    w.details = [];
    document.querySelector('#lobe')!.addEventListener('change', (e) => w.details.push((e as CustomEvent).detail));
  });
  await page.locator('#lobe').getByLabel('Compare with').selectOption('fresnel:exact');
  expect(await page.evaluate(() => document.querySelector<PbrLobe>('#lobe')!.compare)).toBe('fresnel:exact');
  expect((await readout(page)).compare?.model).toContain('exact Fresnel');
  expect(await page.evaluate(() => (window as unknown as { details: unknown[] }).details)).toEqual([
    { name: 'compare', value: 'fresnel:exact', source: 'control' },
  ]);
});

test('Blinn-Phong comparison (lesson 2): its highlight peaks at k_s = 1 (white) on a dielectric whatever the roughness', async ({ page }) => {
  await page.goto(PAGE);
  const peaks: number[] = [];
  for (const roughness of ['0.3', '0.7']) {
    await page.evaluate((rough) => {
      const el = document.querySelector('#lobe')!;
      el.setAttribute('compare', 'shading:blinn-phong');
      el.setAttribute('quantity', 'fr');
      el.setAttribute('metallic', '0');
      el.setAttribute('theta', '30');
      el.setAttribute('roughness', rough);
    }, roughness);
    const r = await readout(page);
    expect(r.compare?.model).toBe('Blinn-Phong');
    peaks.push(r.compare!.peak.value);
  }
  // The legacy highlight colour of a dielectric is white (k_s = mix(1, albedo, metallic) = 1),
  // plus the Lambert diffuse (1 - metallic) albedo / pi at the peak direction. The total peaks at
  // the mirror (n.h = 1), where the highlight is k_s whatever the exponent.
  const diffuse = Y(hexToLinear('#d8b070')) / Math.PI;
  expect(peaks[0]! - diffuse).toBeCloseTo(1, 9);
  expect(peaks[1]! - diffuse).toBeCloseTo(1, 9);
  await expect(page.locator('#lobe .legend')).toContainText('Blinn-Phong');
});

test('follow-pick shows the lobe of a picked point', async ({ page }) => {
  await page.goto(PAGE);
  await page.evaluate(() => document.querySelector('#lobe')!.setAttribute('follow-pick', ''));
  const n: Vec3 = [0, 1, 0];
  const v: Vec3 = [0, Math.cos(35 * DEG), Math.sin(35 * DEG)];
  const l: Vec3 = [Math.sin(50 * DEG), Math.cos(50 * DEG), 0];
  const material: Material = { albedo: [0.9, 0.5, 0.2], metallic: 0.5, roughness: 0.25 };
  await page.evaluate(
    ({ n, v, l, material }) => {
      const source = document.createElement('div');
      source.id = 'fake-material';
      document.body.append(source);
      source.dispatchEvent(
        new CustomEvent('pbr-pick', {
          bubbles: true,
          composed: true,
          detail: { n, v, l, material, model: { geometry: 'smith-separable', fresnel: 'exact', diffuse: 'burley', multiScatter: true } },
        }),
      );
    },
    { n, v, l, material },
  );
  const r = await readout(page);
  expect(r.theta).toBeCloseTo(35, 10);
  expect(r.roughness).toBe(0.25);
  expect(r.main.model).toContain('separable Smith');
  expect(r.main.model).toContain('exact Fresnel');
  // l is in the slice that contains it, at its angle from n (50 deg from the normal here).
  expect(Math.abs(r.pickedLight!)).toBeCloseTo(50, 10);
  const VdotL = v[0] * l[0] + v[1] * l[1] + v[2] * l[2];
  const tL = r.pickedLight! * DEG;
  const phi = r.phi * DEG;
  const vl = [-Math.sin(35 * DEG), 0, Math.cos(35 * DEG)];
  const ll = [Math.sin(tL) * Math.cos(phi), Math.sin(tL) * Math.sin(phi), Math.cos(tL)];
  expect(vl[0]! * ll[0]! + vl[1]! * ll[1]! + vl[2]! * ll[2]!).toBeCloseTo(VdotL, 10);
  await expect(page.locator('#lobe .label-light')).toHaveText('l (picked)');
});

test("picking a pixel on a <pbr-material> of the page shows that point's lobe", async ({ page }) => {
  await page.goto(PAGE);
  await page.evaluate(async () => {
    const url = '/src/widgets/material/element.ts';
    await import(/* @vite-ignore */ url);
    const m = document.createElement('pbr-material');
    m.id = 'mat';
    m.setAttribute('roughness', '0.3');
    m.setAttribute('metallic', '1');
    m.setAttribute('geometry', 'smith-separable');
    document.querySelector('main')!.append(m);
    // Follow this material only (the attribute names its id).
    document.querySelector('#lobe')!.setAttribute('follow-pick', 'mat');
  });
  await expect(page.locator('#mat canvas')).toBeVisible();
  const detail = await page.evaluate(() => {
    const m = document.querySelector<HTMLElementTagNameMap['pbr-material']>('#mat')!;
    const r = m.canvas.getBoundingClientRect();
    return JSON.parse(JSON.stringify(m.pickAt(r.width * 0.62, r.height * 0.4)));
  });
  expect(detail, 'the pick hits the sphere').not.toBeNull();
  const r = await readout(page);
  const n = detail.n as Vec3;
  const v = detail.v as Vec3;
  const NdotV = (n[0] * v[0] + n[1] * v[1] + n[2] * v[2]) / (Math.hypot(...n) * Math.hypot(...v));
  expect(Math.cos(r.theta * DEG)).toBeCloseTo(NdotV, 10);
  expect(r.roughness).toBe(0.3);
  expect(r.metallic).toBe(1);
  expect(r.main.model).toContain('separable Smith');
  expect(r.pickedLight).not.toBeNull();
});

test('no serious or critical accessibility violations', async ({ page }) => {
  await page.goto(PAGE);
  await readout(page);
  expect(await seriousAxeViolations(page)).toEqual([]);
  const svg = page.locator('#lobe svg.plot');
  await expect(svg).toHaveAttribute('role', 'img');
  await expect(page.locator('#lobe').getByRole('slider', { name: 'View direction v: angle from the normal' })).toBeVisible();
  await expect(page.locator('#lobe').getByLabel('Slice φ')).toBeVisible();
});

test('screenshot golden', async ({ page }) => {
  await page.goto(PAGE);
  await readout(page);
  // Screenshots are byte-identical run to run on this machine; 0.1% of the pixels absorbs
  // antialiasing changes from a Chromium update, while one lobe curve covers ~0.3% (a missing
  // or moved curve fails).
  await expect(page.locator('#lobe')).toHaveScreenshot('lobe-default.png', { maxDiffPixelRatio: 0.001 });
});

/** Page coordinates of the direction at `deg` from the normal (positive: the mirror's side), `r` plot units out. */
async function plotPoint(page: Page, deg: number, r: number): Promise<{ x: number; y: number }> {
  return page.evaluate(
    ([d, radius]) => {
      const svg = document.querySelector('#lobe')!.shadowRoot!.querySelector<SVGSVGElement>('svg.overlay')!;
      const p = new DOMPoint(320 + radius * Math.sin((d * Math.PI) / 180), 298 - radius * Math.cos((d * Math.PI) / 180)).matrixTransform(svg.getScreenCTM()!);
      return { x: p.x, y: p.y };
    },
    [deg, r] as const,
  );
}

/**
 * Distance (plot units) from the read-out's dot on `part` to the drawn curve of that part: the
 * dot is the curve's value at the read-out's angle when it lies on the curve.
 */
async function dotOffCurve(page: Page, part: 'total' | 'specular' | 'diffuse'): Promise<number> {
  return page.evaluate((name) => {
    const root = document.querySelector('#lobe')!.shadowRoot!;
    const dot = root.querySelector(`.readout-dot.dot-${name}`)!;
    const path = root.querySelector<SVGPathElement>(`path.curve-${name}`)!;
    const cx = Number(dot.getAttribute('cx'));
    const cy = Number(dot.getAttribute('cy'));
    let best = Number.POSITIVE_INFINITY;
    const len = path.getTotalLength();
    for (let s = 0; s <= len; s += 0.25) {
      const p = path.getPointAtLength(s);
      best = Math.min(best, Math.hypot(p.x - cx, p.y - cy));
    }
    return best;
  }, part);
}

test.describe('the direction read-out', () => {
  test.use({ hasTouch: true });
  const line = (page: Page) => page.locator('#lobe .point-readout');

  test('hovering reads every curve at the pointer, a tap pins it, a second tap moves it, a tap outside clears it', async ({ page }) => {
    await page.goto(PAGE);
    await expect(line(page)).toBeHidden();
    let p = await plotPoint(page, 30, 120);
    await page.mouse.move(p.x, p.y);
    await expect(line(page)).toHaveText(/^Toward θl = 30°: total \S+ · specular \S+ · diffuse \S+ · compared total \S+ sr⁻¹$/);
    // Each dot is on its curve (the curve is drawn through samples 1° or less apart, as straight
    // segments: within 1 plot unit of the exact value's point at this radius).
    for (const part of ['total', 'specular', 'diffuse'] as const) expect(await dotOffCurve(page, part)).toBeLessThan(1);
    // The mouse leaving a hover read-out clears it.
    await page.mouse.move(1, 1);
    await expect(line(page)).toBeHidden();
    p = await plotPoint(page, 45, 120);
    await page.touchscreen.tap(p.x, p.y);
    await expect(line(page)).toHaveText(/^Toward θl = 45°:/);
    const q = await plotPoint(page, 10, 120);
    await page.mouse.move(q.x, q.y);
    await page.mouse.move(1, 1);
    await expect(line(page), 'a pinned read-out stays while a mouse passes').toHaveText(/^Toward θl = 45°:/);
    p = await plotPoint(page, -20, 120);
    await page.touchscreen.tap(p.x, p.y);
    await expect(line(page)).toHaveText(/^Toward θl = [−-]20°:/);
    const heading = (await page.locator('h1').boundingBox())!;
    await page.touchscreen.tap(heading.x + 5, heading.y + heading.height / 2);
    await expect(line(page)).toBeHidden();
  });

  test('arrow keys move it from the mirror direction, with a focus ring and a live line; Escape clears it', async ({ page }) => {
    await page.goto(PAGE);
    const target = page.locator('#lobe').getByRole('slider', { name: /^Read-out direction/ });
    await target.focus();
    await page.keyboard.press('ArrowRight');
    // theta_v = 60: the mirror is at 60°, the first step 1° beyond it.
    await expect(line(page)).toHaveText(/^Toward θl = 61°:/);
    await expect(line(page)).toHaveAttribute('aria-live', 'polite');
    await expect(target).toHaveAttribute('aria-valuenow', '61');
    await page.keyboard.press('PageDown');
    await expect(line(page)).toHaveText(/^Toward θl = 51°:/);
    const stroke = () => target.evaluate((el) => getComputedStyle(el).stroke);
    expect(await stroke()).not.toBe('none');
    await page.keyboard.press('Escape');
    await expect(line(page)).toBeHidden();
    await target.blur();
    expect(await stroke()).toBe('none');
  });
});
