/**
 * What a widget saves (issue 12): a PNG of the sphere drawn again at twice its CSS size, with
 * its state link in the PNG's text chunk; the furnace's converging picture at 2x, each computed
 * pixel repeated; the plots as SVG files that look like the widget; the
 * numbers as CSV equal to the readout's. One page with one of each widget.
 */
import { readFileSync } from 'node:fs';
import { expect, test, type Locator, type Page } from '@playwright/test';
import { parseCsv } from '../../src/plots/csv';
import { decodeLink } from '../../src/state/link';
import { fragmentState } from '../../src/site/page-links';
import { captureConsole, readoutOf, waitIdle } from './helpers';
import type { EnergyReadout, FurnaceReadout, IblReadout } from '../../src/widgets';

const FIXTURE = '/tests/e2e/fixtures/share.html';

/** Click a tools-row button and return the downloaded file's name and bytes. */
async function save(page: Page, widget: Locator, button: 'png' | 'svg' | 'csv'): Promise<{ name: string; bytes: Buffer }> {
  const [download] = await Promise.all([page.waitForEvent('download'), widget.locator(`.tools .save-${button}`).click()]);
  return { name: download.suggestedFilename(), bytes: readFileSync((await download.path())!) };
}

interface PngInfo {
  width: number;
  height: number;
  texts: Record<string, string>;
}

/** Read a PNG's header and text chunks (PNG specification §11.2.2 IHDR, §11.3.3.2 tEXt). */
function readPng(bytes: Buffer): PngInfo {
  expect([...bytes.subarray(0, 8)]).toEqual([0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a]);
  const texts: Record<string, string> = {};
  let width = 0;
  let height = 0;
  for (let at = 8; at < bytes.length; ) {
    const length = bytes.readUInt32BE(at);
    const type = bytes.toString('latin1', at + 4, at + 8);
    const data = bytes.subarray(at + 8, at + 8 + length);
    if (type === 'IHDR') [width, height] = [data.readUInt32BE(0), data.readUInt32BE(4)];
    if (type === 'tEXt') {
      const nul = data.indexOf(0);
      texts[data.toString('latin1', 0, nul)] = data.toString('latin1', nul + 1);
    }
    at += 12 + length;
  }
  return { width, height, texts };
}

/**
 * A converging widget's CSV and readout read in one task, so they describe the same moment and
 * must agree exactly (the furnace and the IBL comparison change from frame to frame).
 */
const sameMoment = (page: Page, sel: string) =>
  page.locator(sel).evaluate((el) => {
    const w = el as unknown as { readout: unknown; exports: { csv: () => { text: string } } };
    return { readout: JSON.parse(JSON.stringify(w.readout)), text: w.exports.csv().text };
  });

test.beforeEach(async ({ page }) => {
  await page.goto(FIXTURE);
  await waitIdle(page);
});

test('Save PNG: the sphere drawn again at twice its CSS size, with its link in the file', async ({ page }) => {
  const log = captureConsole(page);
  const material = page.locator('pbr-material');
  await material.evaluate((el) => Object.assign(el, { metallic: 1, roughness: 0.25 }));
  const css = await material.evaluate((el) => {
    const c = el.shadowRoot!.querySelector('canvas')!;
    return { width: c.clientWidth, height: c.clientHeight };
  });
  const { name, bytes } = await save(page, material, 'png');
  expect(name).toBe('pbr-material.png');
  const png = readPng(bytes);
  expect([png.width, png.height]).toEqual([2 * css.width, 2 * css.height]);
  expect(png.texts.Software).toBe('PBR Lab');
  // The link in the file opens this sphere as it was.
  const state = decodeLink(fragmentState(new URL(png.texts.Source!).hash)!);
  expect(state.ok && state.state.w.find((e) => e.t === 'pbr-material')?.p).toMatchObject({ metallic: 1, roughness: 0.25 });
  // The picture is the sphere, not an empty canvas: decode it in the page and count lit pixels.
  const lit = await page.evaluate(async (b64) => {
    const bitmap = await createImageBitmap(await (await fetch(`data:image/png;base64,${b64}`)).blob());
    const c = new OffscreenCanvas(bitmap.width, bitmap.height);
    const ctx = c.getContext('2d')!;
    ctx.drawImage(bitmap, 0, 0);
    const d = ctx.getImageData(0, 0, c.width, c.height).data;
    let n = 0;
    for (let i = 0; i < d.length; i += 4) if (d[i]! + d[i + 1]! + d[i + 2]! > 3 * 40) n++;
    return n / (c.width * c.height);
  }, bytes.toString('base64'));
  // A lit metal sphere at roughness 0.25 under one light: its highlight and lit side are a few
  // percent of the square at least; an empty or black export would be 0.
  expect(lit).toBeGreaterThan(0.01);
  expect(log.errors).toEqual([]);
});

test('Save SVG and PNG of the energy plots: a standalone SVG with the same curves, and the PNG at 2x', async ({ page }) => {
  const energy = page.locator('pbr-energy');
  await energy.evaluate((el) => (el as unknown as { ready: Promise<void> }).ready);
  const shown = await energy.evaluate((el) => el.shadowRoot!.querySelectorAll('svg.plot path, svg.overlay path').length);
  const { bytes } = await save(page, energy, 'svg');
  const parsed = await page.evaluate((text) => {
    const doc = new DOMParser().parseFromString(text, 'image/svg+xml');
    const root = doc.documentElement;
    return {
      error: doc.querySelector('parsererror') !== null,
      name: root.localName,
      paths: doc.querySelectorAll('path').length,
      width: Number(root.getAttribute('width')),
      height: Number(root.getAttribute('height')),
      styled: [...doc.querySelectorAll('path')].some((p) => /stroke-width/.test(p.getAttribute('style') ?? '')),
    };
  }, bytes.toString('utf8'));
  expect(parsed).toMatchObject({ error: false, name: 'svg', paths: shown, styled: true });
  const png = readPng((await save(page, energy, 'png')).bytes);
  expect([png.width, png.height]).toEqual([Math.round(2 * parsed.width), Math.round(2 * parsed.height)]);
});

test('Save CSV: the energy curves and the furnace table equal the readouts', async ({ page }) => {
  const energy = page.locator('pbr-energy');
  await energy.evaluate((el) => (el as unknown as { ready: Promise<void> }).ready);
  const e = await readoutOf<EnergyReadout>(page, 'pbr-energy');
  const energyCsv = parseCsv((await save(page, energy, 'csv')).bytes.toString('utf8'));
  const points = [...e.albedo, ...e.average].flatMap((c) => c.points.map((p) => [p.x, p.y]));
  expect(energyCsv.rows.map((r) => [r[3], r[4]])).toEqual(points);

  // Until its first batch the furnace's energies are NaN (nothing summed yet): wait for numbers.
  await expect
    .poll(
      async () =>
        (await readoutOf<FurnaceReadout>(page, 'pbr-furnace')).spheres.every((s) => Number.isFinite(s.truth.centre) && Number.isFinite(s.fast.centre)),
      { timeout: 60_000 },
    )
    .toBe(true);
  const f = await sameMoment(page, 'pbr-furnace');
  const furnaceRows = parseCsv(f.text).rows;
  const spheres = (f.readout as FurnaceReadout).spheres;
  expect(furnaceRows).toEqual(
    spheres.map((s) => [s.roughness, s.metallic, s.compensated ? 1 : 0, s.truth.centre, s.truth.min, s.truth.max, s.fast.centre, s.fast.min, s.fast.max]),
  );
  expect(parseCsv((await save(page, page.locator('pbr-furnace'), 'csv')).bytes.toString('utf8')).columns).toEqual(parseCsv(f.text).columns);
});

test('Save PNG of the furnace: at twice its CSS size, each computed pixel repeated (a converging picture cannot be drawn again)', async ({ page }) => {
  const furnace = page.locator('pbr-furnace');
  await furnace.scrollIntoViewIfNeeded();
  await expect.poll(async () => (await readoutOf<FurnaceReadout>(page, 'pbr-furnace')).samples, { timeout: 60_000 }).toBeGreaterThan(0);
  const css = await furnace.evaluate((el) => {
    const c = el.shadowRoot!.querySelector('canvas')!;
    return { width: c.clientWidth, height: c.clientHeight };
  });
  const { bytes } = await save(page, furnace, 'png');
  const png = readPng(bytes);
  expect([png.width, png.height]).toEqual([2 * css.width, 2 * css.height]);
  expect(png.texts.Software).toBe('PBR Lab');
  // Nearest-neighbour: every 2 x 2 block is one colour; and the picture is not blank.
  const blocks = await page.evaluate(async (b64) => {
    const bitmap = await createImageBitmap(await (await fetch(`data:image/png;base64,${b64}`)).blob());
    const c = new OffscreenCanvas(bitmap.width, bitmap.height);
    const ctx = c.getContext('2d')!;
    ctx.drawImage(bitmap, 0, 0);
    const d = ctx.getImageData(0, 0, c.width, c.height).data;
    const at = (x: number, y: number) => 4 * (y * c.width + x);
    let uneven = 0;
    const colours = new Set<number>();
    for (let y = 0; y < c.height; y += 2) {
      for (let x = 0; x < c.width; x += 2) {
        const p = at(x, y);
        colours.add((d[p]! << 16) | (d[p + 1]! << 8) | d[p + 2]!);
        for (const q of [at(x + 1, y), at(x, y + 1), at(x + 1, y + 1)]) if (d[q] !== d[p] || d[q + 1] !== d[p + 1] || d[q + 2] !== d[p + 2]) uneven++;
      }
    }
    return { uneven, colours: colours.size };
  }, bytes.toString('base64'));
  expect(blocks.uneven).toBe(0);
  expect(blocks.colours).toBeGreaterThan(10);
});

test('Save CSV: the IBL error table equals the readout', async ({ page }) => {
  // The comparison converges only while it is on screen; the precomputation takes a while on SwiftShader.
  test.setTimeout(240_000);
  await page.locator('#ibl').scrollIntoViewIfNeeded();
  // Until both methods have an image to compare their errors are NaN: wait for numbers.
  await expect
    .poll(async () => (await readoutOf<IblReadout>(page, '#ibl')).modes.filter((m) => Number.isFinite(m.rmse) && Number.isFinite(m.precomputeMs)).length, {
      timeout: 150_000,
    })
    .toBe(2);
  const i = await sameMoment(page, '#ibl');
  const ibl = parseCsv(i.text);
  const r = i.readout as IblReadout;
  expect(ibl.meta.environment).toBe(r.environment.id);
  expect(ibl.rows).toEqual(r.modes.map((m) => [['split-sum', 'three-pmrem'].indexOf(m.name), m.rmse, m.maxAbsError, m.precomputeMs]));
  expect((await save(page, page.locator('pbr-ibl'), 'csv')).name).toMatch(/^pbr-ibl-.+\.csv$/);
});
