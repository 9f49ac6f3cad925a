/**
 * <pbr-material> as a person uses it: equation links isolate a term, a click reads the BRDF at
 * that point (the same numbers as the TS reference), bad attributes give a visible message and
 * a warning and the widget keeps rendering, keyboard and `change` events work.
 */
import type { PbrMaterial } from '../../src/widgets/material/element.ts';
import { expect, test, type Page } from '@playwright/test';
import type { BrdfTerms, Material, Model, Vec3 } from '../../src/brdf/index.ts';
import { MIN_ROUGHNESS_MEDIUMP } from '../../src/brdf/constants.ts';
import { srgbToLinear } from '../../src/color/srgb.ts';
import { canvasPixels, captureConsole, expectRendered, waitIdle } from './helpers';

const deg = Math.PI / 180;
const lightDir = (azDeg: number, elDeg: number): Vec3 => [
  Math.cos(elDeg * deg) * Math.sin(azDeg * deg),
  Math.sin(elDeg * deg),
  Math.cos(elDeg * deg) * Math.cos(azDeg * deg),
];

/**
 * The TS reference, called in the page on the module Vite serves (src/brdf imports JSON data,
 * which Node's ESM loader would need an import attribute for): an independent call at the
 * inputs the widget reports, not the widget's own numbers.
 */
async function reference(
  page: Page,
  m: { albedoHex: string; metallic: number; roughness: number },
  n: Vec3,
  v: Vec3,
  l: Vec3,
  model: Model,
): Promise<BrdfTerms | null> {
  return page.evaluate(
    async ([m, n, v, l, model]) => {
      const brdf = (await import('/src/brdf/index.ts' as string)) as typeof import('../../src/brdf/index.ts');
      const color = (await import('/src/color/srgb.ts' as string)) as typeof import('../../src/color/srgb.ts');
      const material: Material = { albedo: color.hexToLinear(m.albedoHex), metallic: m.metallic, roughness: m.roughness };
      return JSON.parse(JSON.stringify(brdf.evaluateTerms(material, n, v, l, model)));
    },
    [m, n, v, l, model] as const,
  );
}

async function readout(page: Page, sel: string) {
  return page.evaluate((s) => JSON.parse(JSON.stringify(document.querySelector<PbrMaterial>(s)!.readout)), sel);
}

/** A widget's canvas as the page shows it: RGBA bytes, top row first. */
interface CanvasImage {
  width: number;
  height: number;
  data: number[];
}

async function canvasImage(page: Page, sel: string): Promise<CanvasImage> {
  return page.evaluate((s) => {
    const canvas = document.querySelector<PbrMaterial>(s)!.canvas;
    const { width, height, data } = canvas.getContext('2d')!.getImageData(0, 0, canvas.width, canvas.height);
    return { width, height, data: Array.from(data) };
  }, sel);
}

const rgbAt = (img: CanvasImage, i: number, j: number): Vec3 => {
  const k = 4 * (j * img.width + i);
  return [img.data[k]!, img.data[k + 1]!, img.data[k + 2]!];
};

/** The pixel whose R + G + B is largest (the first such, in row order). */
function brightestPixel(img: CanvasImage): [number, number] {
  let best: [number, number] = [0, 0];
  let max = -1;
  for (let j = 0; j < img.height; j++) {
    for (let i = 0; i < img.width; i++) {
      const [r, g, b] = rgbAt(img, i, j);
      if (r + g + b > max) [max, best] = [r + g + b, [i, j]];
    }
  }
  return best;
}

/**
 * Pick the centre of device pixel (i, j), where the fragment shader evaluated it: pickAt (what a
 * click calls) in CSS pixels, so the pick's ray is the pixel's and not a click's whole-pixel
 * position, a pixel corner, half a pixel away.
 */
async function pickPixel(page: Page, sel: string, i: number, j: number) {
  return page.evaluate(
    ([s, i, j]) => {
      const el = document.querySelector<PbrMaterial>(s)!;
      const box = el.canvas.getBoundingClientRect();
      el.pickAt(((i + 0.5) * box.width) / el.canvas.width, ((j + 0.5) * box.height) / el.canvas.height);
      return JSON.parse(JSON.stringify(el.readout.pick));
    },
    [sel, i, j] as const,
  );
}

/** Along the row of `peak`, rightwards, the first pixel whose radiance (from its green byte) is below `fraction` of the peak's. */
function pixelBelow(img: CanvasImage, peak: [number, number], fraction: number): number {
  const radiance = (i: number) => srgbToLinear(rgbAt(img, i, peak[1])[1] / 255);
  let i = peak[0] + 1;
  while (i < img.width - 1 && radiance(i) >= fraction * radiance(peak[0])) i++;
  return i;
}

/**
 * The radiances an 8-bit channel of a picture drawn with tone mapping 'none' stands for, given a
 * tolerance in quantisation steps: that shader writes encodeSRGB(clamp(L 2^EV, 0, 1))
 * (shaders/color/toneMapping.glsl), so L lies in srgbToLinear((byte -+ steps) / 255) / 2^EV.
 */
function radianceOfByte(byte: number, exposureEv: number, steps: number): [number, number] {
  const decode = (x: number) => srgbToLinear(Math.min(1, Math.max(0, x / 255))) / 2 ** exposureEv;
  return [decode(byte - steps), decode(byte + steps)];
}

/**
 * How far, in 8-bit steps, a pick's radiance may sit from the byte the picture shows near the
 * sphere's centre. Rounding to the nearest byte takes half a step (GL ES 3.0, "Conversion from
 * floating-point to normalized fixed-point", prefers the nearest of the two neighbours). The
 * other half is for what the two evaluate differently. The GPU shades the 96 x 64 mesh, whose
 * triangles lie up to (a^2 + b^2) / 8 = 8.4e-4 inside the unit sphere (cells of a = 2 pi / 96
 * by b = pi / 64), so a camera ray at angle psi to the normal meets it where the normal is off
 * the sphere's by < 8.4e-4 psi. On this 300-pixel canvas a pixel turns the normal by 0.0064 rad
 * and the ray by 0.0018, so psi < 0.033 rad within 4 pixels of the centre: < 2.8e-5 rad, which
 * moves D by at most |d ln D / d theta| = 2 / alpha times that, 0.7%. A relative change e moves
 * an sRGB byte d by (d + 14) e / 2.4 (the encoding's power 1 / 2.4): off the highlight, below a
 * tenth of an unclipped peak (under 0.1, bytes below 90), that is under 0.3 of a step; at the
 * peak (psi < 0.012 rad: 0.25%) under 0.3 of a step for any byte. Float32 rounds n and h by
 * ~1e-7 rad (D takes |n x h|^2, not 1 - (n.h)^2, so nothing cancels): (2 / alpha) 1e-7, nothing.
 */
const PIXEL_STEPS = 1;

/** The pick's radiance against the picture's at one pixel, every channel, within PIXEL_STEPS. */
function expectRadianceOfPixel(radiance: Vec3, img: CanvasImage, [i, j]: [number, number], exposureEv: number): void {
  const bytes = rgbAt(img, i, j);
  for (let c = 0; c < 3; c++) {
    const [lo, hi] = radianceOfByte(bytes[c]!, exposureEv, PIXEL_STEPS);
    const at = `pixel (${i}, ${j}) channel ${c}: byte ${bytes[c]}`;
    expect(radiance[c], at).toBeGreaterThanOrEqual(lo);
    expect(radiance[c], at).toBeLessThanOrEqual(hi);
  }
}

test.describe('equation links', () => {
  test('hovering D in an equation shows D alone in every widget, and leaving restores', async ({ page }) => {
    const log = captureConsole(page);
    await page.goto('/lessons/00-sample.html');
    await waitIdle(page);
    const full = await canvasPixels(page, '#sample-a');
    const termD = (await page.locator('.katex-display .katex-html [data-term="D"]').first().boundingBox())!;
    await page.mouse.move(termD.x + termD.width / 2, termD.y + termD.height / 2);
    await expect(page.locator('#sample-a').getByText('Showing D, the normal distribution, alone')).toBeVisible();
    await waitIdle(page);
    const hovered = await canvasPixels(page, '#sample-a');
    expect(hovered.hash).not.toBe(full.hash);
    // Every widget on the page follows, compact ones included.
    const views = await page.evaluate(() => [...document.querySelectorAll<PbrMaterial>('pbr-material')].map((w) => w.readout.view));
    expect(views.every((v) => v === 'D')).toBe(true);
    // The hover is transient: the `view` parameter is untouched.
    expect((await readout(page, '#sample-a')).params.view).toBe('none');

    // The picture is exactly the D debug view: the same as setting view="D" by hand.
    await page.mouse.move(2, 2);
    await expect(page.locator('#sample-a').getByText('Showing D')).toHaveCount(0);
    await waitIdle(page);
    expect((await canvasPixels(page, '#sample-a')).hash).toBe(full.hash);
    await page.evaluate(() => {
      document.querySelector<PbrMaterial>('#sample-a')!.view = 'D';
    });
    await waitIdle(page);
    expect((await canvasPixels(page, '#sample-a')).hash).toBe(hovered.hash);
    expect(log.errors).toEqual([]);
  });

  test('keyboard: the term buttons isolate on focus and restore on blur', async ({ page }) => {
    await page.goto('/lessons/00-sample.html');
    await waitIdle(page);
    const button = page.getByRole('button', { name: 'Show G, masking and shadowing alone' }).first();
    await button.focus();
    await expect.poll(async () => (await readout(page, '#sample-a')).view).toBe('G');
    const label = await page.locator('#sample-a canvas').getAttribute('aria-label');
    expect(label).toContain('showing G alone (from the equation)');
    await button.blur();
    await expect.poll(async () => (await readout(page, '#sample-a')).view).toBe('none');
  });

  test('the denominator has no picture of its own: the widget says so and keeps the render', async ({ page }) => {
    await page.goto('/lessons/00-sample.html');
    const before = await waitIdle(page);
    // Point at the middle of the denominator (a plain mouse move: KaTeX's fraction rows overlap,
    // so Playwright's hover() would see the numerator's row "intercept" the pointer).
    const box = (await page.locator('.katex-display .katex-html [data-term="denominator"]').boundingBox())!;
    await page.mouse.move(box.x + box.width / 2, box.y + box.height / 2);
    await expect(page.locator('#sample-a').getByText('has no picture of its own')).toBeVisible();
    const after = await waitIdle(page);
    expect(after.perWidget['sample-a']!.frames).toBe(before.perWidget['sample-a']!.frames);
  });
});

test.describe('pixel picking', () => {
  test('a click at the centre reads n = v = +z and the TS reference terms there', async ({ page }) => {
    await page.goto('/tests/e2e/fixtures/two.html');
    await waitIdle(page);
    const picked = page.evaluate(
      () =>
        new Promise<unknown>((resolve) => {
          document.addEventListener('pbr-pick', (e) => resolve(JSON.parse(JSON.stringify((e as CustomEvent).detail))), { once: true });
        }),
    );
    const canvas = page.locator('#a canvas');
    const box = (await canvas.boundingBox())!;
    await canvas.click({ position: { x: box.width / 2, y: box.height / 2 } });
    const detail = (await picked) as { n: Vec3; v: Vec3; l: Vec3 };
    const r = await readout(page, '#a');
    const pick = r.pick;
    expect(pick).not.toBeNull();
    expect(detail.n).toEqual(pick.n);

    // Geometry, independently: the default camera looks down -z at the unit sphere, so the
    // centre pixel sees the point (0, 0, 1) with n = v = +z. One CSS pixel spans about
    // 1 / (0.85 * 150) = 0.008 of the radius (a 300 px canvas, sphere at 85% of the view), so
    // the click rounding can move n by up to ~0.01: tolerance 0.02.
    for (const [got, want] of [
      [pick.n, [0, 0, 1]],
      [pick.v, [0, 0, 1]],
    ] as const) {
      for (let i = 0; i < 3; i++) expect(Math.abs(got[i] - want[i]!)).toBeLessThan(0.02);
    }
    // The key light of the fixture: azimuth 40, elevation 35 degrees (the schema defaults).
    const l = lightDir(40, 35);
    for (let i = 0; i < 3; i++) expect(pick.l[i]).toBeCloseTo(l[i]!, 12);

    // The numbers shown are the TS reference at exactly those inputs: the same float64 code on
    // the same inputs gives the same bits, so the only tolerance is for the JSON round trip
    // (exact for doubles); 1e-15 relative leaves room for nothing but rounding.
    const model = { geometry: r.params.geometry, fresnel: r.params.fresnel, diffuse: r.params.diffuse, multiScatter: r.params.multiScatter };
    const ref = (await reference(
      page,
      { albedoHex: r.params.albedo, metallic: r.params.metallic, roughness: r.params.roughness },
      pick.n,
      pick.v,
      pick.l,
      model,
    ))!;
    expect(ref).not.toBeNull();
    const close = (a: number, b: number) => expect(Math.abs(a - b)).toBeLessThanOrEqual(1e-15 * Math.max(1, Math.abs(b)));
    for (const k of ['D', 'G', 'V', 'NdotL', 'NdotV', 'NdotH', 'VdotH', 'alpha'] as const) close(pick.terms[k], ref[k]);
    for (const k of ['F', 'diffuse', 'specular', 'h'] as const) for (let i = 0; i < 3; i++) close(pick.terms[k][i], ref[k][i]!);
    // At n = v the half vector bisects v and l, so n.h = cos(angle(v, l) / 2): checked from geometry.
    const cosVL = l[2];
    expect(pick.terms.NdotH).toBeCloseTo(Math.sqrt((1 + cosVL) / 2), 1);

    // The panel shows them, and the marker sits where the click was.
    const panel = page.locator('#a').getByRole('region', { name: 'Picked point' });
    await expect(panel).toBeVisible();
    const dText = ref.D.toPrecision(4);
    await expect(panel.getByRole('row', { name: /^D / })).toContainText(dText);
  });

  test('the pick describes the picture: the mediump roughness floor and the mistake switches apply to it', async ({ page }) => {
    await page.goto('/tests/e2e/fixtures/two.html');
    await waitIdle(page);
    await page.evaluate(() => {
      const a = document.querySelector('#a')!;
      a.setAttribute('precision', 'mediump');
      a.setAttribute('roughness', '0');
      a.setAttribute('mistake-no-fresnel', '');
    });
    await waitIdle(page);
    const canvas = page.locator('#a canvas');
    const box = (await canvas.boundingBox())!;
    await canvas.click({ position: { x: box.width / 2, y: box.height / 2 } });
    const pick = (await readout(page, '#a')).pick;
    // The picture draws roughness 0 at mediump's floor, 0.089 (alpha = 0.089^2), not highp's 0.01.
    expect(pick.terms.alpha).toBe(MIN_ROUGHNESS_MEDIUMP ** 2);
    // F = F0 (the mistake) at every angle: 0.04 for this dielectric.
    for (let i = 0; i < 3; i++) expect(pick.terms.F[i]).toBe(pick.terms.F0[i]);
    expect(pick.terms.F0[0]).toBeCloseTo(0.04, 12);
  });

  test("a picked pixel's radiance is the picture's at mediump, at the highlight and off it", async ({ page }) => {
    await page.goto('/tests/e2e/fixtures/two.html');
    await waitIdle(page);
    // Roughness 0 at mediump is drawn at mediump's floor, alpha = 0.089^2 = 0.0079: the highlight
    // is a few pixels wide, and a pick at highp's floor (alpha = 1e-4) differs there by orders of
    // magnitude. The light sits behind the camera (azimuth and elevation 0, the camera's), so the
    // highlight is at the centre of the sphere, where the mesh the GPU shades and the analytic
    // sphere the pick intersects agree best (see PIXEL_STEPS). Tone mapping 'none' keeps the
    // picture invertible below 1: the peak radiance is about F0 D(0) / 4 = 0.04 / (4 pi alpha^2)
    // = 51 times the irradiance, so light intensity 1 and exposure -6 EV (1 / 64) keep it under 1.
    const ev = -6;
    await page.evaluate((ev) => {
      const a = document.querySelector('#a')!;
      const attrs = {
        precision: 'mediump',
        roughness: '0',
        'tone-mapping': 'none',
        exposure: `${ev}`,
        'light-intensity': '1',
        'light-azimuth': '0',
        'light-elevation': '0',
      };
      for (const [name, value] of Object.entries(attrs)) a.setAttribute(name, value);
    }, ev);
    await waitIdle(page);
    const img = await canvasImage(page, '#a');
    const peak = brightestPixel(img);
    expect(Math.max(...rgbAt(img, ...peak)), 'the highlight is not clipped').toBeLessThan(255);
    // The estimate of PIXEL_STEPS holds within 4 pixels of the centre: the peak is one of the
    // pixels beside it (the highlight's exact centre is the canvas's, a pixel corner).
    expect(Math.abs(peak[0] + 0.5 - img.width / 2)).toBeLessThanOrEqual(1);
    expect(Math.abs(peak[1] + 0.5 - img.height / 2)).toBeLessThanOrEqual(1);
    // Off the highlight: where the picture's radiance has fallen below a tenth of the peak's; the
    // specular is still most of it there, so the floor still matters.
    const off: [number, number] = [pixelBelow(img, peak, 0.1), peak[1]];
    expect(off[0] - peak[0]).toBeLessThanOrEqual(3);
    for (const pixel of [peak, off]) {
      const pick = await pickPixel(page, '#a', ...pixel);
      expect(pick.terms.alpha).toBe(MIN_ROUGHNESS_MEDIUMP ** 2);
      expect(pick.terms.specular[1]).toBeGreaterThan(pick.terms.diffuse[1]);
      expectRadianceOfPixel(pick.radiance, img, pixel, ev);
    }
  });

  test('picking follows the material: a new roughness updates the terms at the same point', async ({ page }) => {
    await page.goto('/tests/e2e/fixtures/two.html');
    await waitIdle(page);
    await page.locator('#a canvas').click({ position: { x: 120, y: 110 } });
    const first = (await readout(page, '#a')).pick;
    await page.evaluate(() => {
      document.querySelector<PbrMaterial>('#a')!.roughness = 0.9;
    });
    const second = (await readout(page, '#a')).pick;
    expect(second.n).toEqual(first.n);
    const ref = (await reference(page, { albedoHex: '#c4704a', metallic: 0, roughness: 0.9 }, second.n, second.v, second.l, {}))!;
    expect(second.terms.D).toBeCloseTo(ref.D, 12);
    expect(second.terms.D).not.toBeCloseTo(first.terms.D, 3);
  });

  test('picking a legacy Blinn-Phong sphere reads its own lobes and a reflected energy above 1 (lesson 2)', async ({ page }) => {
    await page.goto('/tests/e2e/fixtures/two.html');
    await waitIdle(page);
    await page.evaluate(() => {
      const el = document.querySelector<PbrMaterial>('#a')!;
      el.setAttribute('albedo', '#ffffff');
      el.setAttribute('metallic', '0');
      el.setAttribute('roughness', '0.6');
    });
    const canvas = page.locator('#a canvas');
    const box = (await canvas.boundingBox())!;
    await canvas.click({ position: { x: box.width / 2, y: box.height / 2 } });
    const ct = (await readout(page, '#a')).pick;
    await page.evaluate(() => document.querySelector<PbrMaterial>('#a')!.setAttribute('shading', 'blinn-phong'));
    const bp = (await readout(page, '#a')).pick;
    expect(bp.shading).toBe('blinn-phong');
    // The lobes are the reference's legacy model at the picked inputs, not Cook-Torrance's terms.
    const ref = await page.evaluate(
      async ([n, v, l]) => {
        const brdf = (await import('/src/brdf/index.ts' as string)) as typeof import('../../src/brdf/index.ts');
        return brdf.evaluateBlinnPhong({ albedo: [1, 1, 1], metallic: 0, roughness: 0.6 }, n, v, l);
      },
      [bp.n, bp.v, bp.l] as const,
    );
    for (let i = 0; i < 3; i++) expect(bp.lobes.specular[i]).toBeCloseTo(ref.specular[i]!, 12);
    // Energy: the white Cook-Torrance dielectric keeps R(v) <= 1 (Lambert's 1 less what the
    // specular takes, plus the specular); unnormalised Blinn-Phong adds a highlight of weight 1
    // on top of a full diffuse and reflects about 2.3 times the light (lesson 2's table).
    expect(ct.reflectance[0]).toBeLessThanOrEqual(1);
    expect(ct.reflectance[0]).toBeGreaterThan(0.9);
    expect(bp.reflectance[0]).toBeGreaterThan(2);
    const panel = page.locator('#a').getByRole('region', { name: 'Picked point' });
    await expect(panel.getByRole('row', { name: /^reflected energy/ })).toContainText(bp.reflectance[0].toFixed(3).slice(0, 4));
    await expect(panel.getByRole('row', { name: /^D / })).toHaveCount(0);
  });

  test('a click off the sphere picks nothing and says so', async ({ page }) => {
    await page.goto('/tests/e2e/fixtures/two.html');
    await waitIdle(page);
    await page.locator('#a canvas').click({ position: { x: 3, y: 3 } });
    expect((await readout(page, '#a')).pick).toBeNull();
    await expect(page.locator('#a').getByText('No surface under that point.')).toBeVisible();
  });
});

test.describe('bad input', () => {
  test('bad attributes are clamped or refused with a visible message and a warning; the widget renders', async ({ page }) => {
    const log = captureConsole(page);
    await page.goto('/tests/e2e/fixtures/bad.html');
    await waitIdle(page);
    const bad = page.locator('#bad');
    const messages = bad.locator('div.messages');
    await expect(messages).toBeVisible();
    await expect(messages).toContainText('roughness="abc" is not a number; kept 0.40.');
    await expect(messages).toContainText('metallic="7" is outside [0, 1]; clamped to 1.00.');
    await expect(messages).toContainText('geometry="bogus" is not one of schlick-ggx, smith-separable, smith-height-correlated');
    await expect(messages).toContainText('debug-view is not an attribute of <pbr-material> (did you mean view');
    const p = (await readout(page, '#bad')).params;
    expect([p.roughness, p.metallic, p.geometry]).toEqual([0.4, 1, 'schlick-ggx']);
    for (const w of ['roughness="abc"', 'metallic="7"', 'geometry="bogus"', 'debug-view']) {
      expect(
        log.warnings.some((m) => m.includes(w)),
        `console.warn for ${w}`,
      ).toBe(true);
    }
    expect(log.errors).toEqual([]);
    await expectRendered(page, '#bad');
    // The good widget next to it shows no message.
    await expect(page.locator('#good div.messages')).toBeHidden();
  });

  test('bad properties: refused or clamped, never passed on; a good value clears the message', async ({ page }) => {
    const log = captureConsole(page);
    await page.goto('/tests/e2e/fixtures/two.html');
    await waitIdle(page);
    const set = (name: string, value: unknown) =>
      page.evaluate(
        ([n, v]) => {
          const w = document.querySelector('pbr-material#a') as unknown as Record<string, unknown>;
          w[n as string] = v;
          return w[n as string];
        },
        [name, value] as const,
      );
    expect(await set('roughness', Number.NaN)).toBe(0.4);
    expect(await set('roughness', -3)).toBe(0);
    expect(await set('fresnel', 'fancy')).toBe('schlick');
    expect(await set('albedo', 'red')).toBe('#c4704a');
    await expect(page.locator('#a div.messages')).toContainText('roughness=-3 is outside [0, 1]; clamped to 0.00.');
    expect(log.warnings.length).toBeGreaterThanOrEqual(4);
    expect(await set('roughness', 0.5)).toBe(0.5);
    await expect(page.locator('#a').getByText('clamped to 0.00')).toHaveCount(0);
    await waitIdle(page);
    await expectRendered(page, '#a');
  });
});

test.describe('controls and events', () => {
  test('keyboard on the canvas moves the light; every change fires `change`', async ({ page }) => {
    await page.goto('/tests/e2e/fixtures/two.html');
    await waitIdle(page);
    await page.evaluate(() => {
      (window as unknown as { __changes: unknown[] }).__changes = [];
      document.addEventListener('change', (e) => {
        const d = (e as CustomEvent).detail;
        if (d) (window as unknown as { __changes: unknown[] }).__changes.push(d);
      });
    });
    const canvas = page.locator('#a canvas');
    await canvas.focus();
    await page.keyboard.press('ArrowRight');
    await page.keyboard.press('Shift+ArrowUp');
    const p = (await readout(page, '#a')).params;
    expect(p.lightAzimuth).toBe(45);
    expect(p.cameraElevation).toBe(-5);
    const changes = await page.evaluate(() => (window as unknown as { __changes: unknown[] }).__changes);
    expect(changes).toEqual([
      { name: 'lightAzimuth', value: 45, source: 'keyboard' },
      { name: 'cameraElevation', value: -5, source: 'keyboard' },
    ]);
    // The text alternative follows the state.
    await page.evaluate(() => {
      document.querySelector<PbrMaterial>('#a')!.metallic = 1;
    });
    await expect(canvas).toHaveAttribute('aria-label', /metallic 1\.00/);
  });

  test('dragging moves the light', async ({ page }) => {
    await page.goto('/tests/e2e/fixtures/two.html');
    await waitIdle(page);
    const box = (await page.locator('#a canvas').boundingBox())!;
    await page.mouse.move(box.x + 150, box.y + 150);
    await page.mouse.down();
    await page.mouse.move(box.x + 190, box.y + 150, { steps: 4 });
    await page.mouse.up();
    const p = (await readout(page, '#a')).params;
    // 40 px at DRAG_DEG_PER_PX = 0.5 degrees per pixel, from the default 40 degrees.
    expect(p.lightAzimuth).toBeCloseTo(60, 6);
    expect((await readout(page, '#a')).pick).toBeNull(); // a drag is not a click
  });

  test('a term switched off changes the picture and the description', async ({ page }) => {
    await page.goto('/tests/e2e/fixtures/two.html');
    await waitIdle(page);
    const before = await canvasPixels(page, '#a');
    await page.locator('#a').getByRole('checkbox', { name: 'Specular' }).uncheck();
    await waitIdle(page);
    expect((await canvasPixels(page, '#a')).hash).not.toBe(before.hash);
    await expect(page.locator('#a canvas')).toHaveAttribute('aria-label', /switched off: Specular/);
  });
});
