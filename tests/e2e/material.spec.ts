/**
 * <pbr-material> as a person uses it: equation links isolate a term, a click reads the BRDF at
 * that point (the same numbers as the TS reference), bad attributes give a visible message and
 * a warning and the widget keeps rendering, keyboard and `change` events work.
 */
import type { PbrMaterial } from '../../src/widgets/material/element.ts';
import { expect, test, type Page } from '@playwright/test';
import type { BrdfTerms, Material, Model, Vec3 } from '../../src/brdf/index.ts';
import { MIN_ROUGHNESS_MEDIUMP } from '../../src/brdf/constants.ts';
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
