/**
 * <pbr-ibl> against known answers: the furnace (a compensated white metal reflects exactly what
 * it receives), a single bright texel (the ground truth must be the reference BRDF under a
 * directional light), the split sum's error against the ground truth beside three.js PMREM's on
 * the same pixels, the DFG LUT against the TS quadrature, and the stretched reflection at a
 * grazing view that n = v = r cannot make.
 * Sample counts are small for SwiftShader on two shared cores; each tolerance says why it is
 * that size.
 */
import { expect, test, type Page } from '@playwright/test';
import { captureConsole } from './helpers';
import { images, maskedValues, openIbl, readout, waitConverged } from './helpers/ibl';

test.describe.configure({ mode: 'serial' });

const WHITE_METAL = { albedo: '#ffffff', metallic: 1 };

/** Wait until the split-sum image exists (the ground truth may still be converging). */
async function waitSplitSum(page: Page): Promise<void> {
  await page.waitForFunction(() => (document.getElementById('ibl') as HTMLElement & { comparisonImages(): unknown }).comparisonImages() !== null, null, {
    timeout: 120_000,
  });
}

for (const roughness of [0.1, 0.5, 1]) {
  test(`furnace: the split-sum sphere of a compensated white metal reads 1 within 0.005 (roughness ${roughness})`, async ({ page }) => {
    test.setTimeout(150_000);
    const log = captureConsole(page);
    await openIbl(page, { environment: 'furnace', ...WHITE_METAL, roughness, 'multi-scatter': 'on', 'ground-truth-samples': 1 });
    await waitSplitSum(page);
    const im = await images(page);
    const values = maskedValues(im, im.splitSum);
    expect(values.length).toBeGreaterThan(3 * 10_000); // the sphere covers ~13 900 of 160^2 pixels
    // 0.005 (the bar): in a uniform white environment prefiltered = 1 and E(n) = pi
    // exactly, so what is left is the LUT's scale + bias (256 evaluations of the horizon-clipped
    // VNDF rule per texel, src/gl/lut/dfgLut.ts DFG_LUT_SAMPLES / DFG_LUT_STRATEGY: about 1e-3 from the
    // quadrature, measured at 128^2 by npm run bench; tests/gpu/lut.spec.ts holds it to 2e-3 on
    // 32^2) against the energy table's E(v) that the compensation adds back.
    const worst = Math.max(...values.map((v) => Math.abs(v - 1)));
    expect(worst).toBeLessThanOrEqual(0.005);
    expect(log.errors).toEqual([]);
  });
}

test('furnace: without compensation the same metal loses energy (the furnace check can fail)', async ({ page }) => {
  test.setTimeout(150_000);
  await openIbl(page, { environment: 'furnace', ...WHITE_METAL, roughness: 1, 'multi-scatter': 'off', 'ground-truth-samples': 1 });
  await waitSplitSum(page);
  const im = await images(page);
  const values = maskedValues(im, im.splitSum);
  const mean = values.reduce((a, b) => a + b, 0) / values.length;
  // Single-scatter GGX at roughness 1 keeps ~41% on average (E_avg, the energy widget's headline,
  // tests/e2e/energy-widget.spec.ts): far below 1.
  expect(mean).toBeLessThan(0.9);
});

test('furnace: the ground truth of a compensated white metal averages to 1', async ({ page }) => {
  test.setTimeout(170_000);
  await openIbl(page, { environment: 'furnace', ...WHITE_METAL, roughness: 0.5, 'multi-scatter': 'on', 'ground-truth-samples': 64 });
  await waitConverged(page);
  const im = await images(page);
  const values = maskedValues(im, im.groundTruth);
  const mean = values.reduce((a, b) => a + b, 0) / values.length;
  const rms = Math.sqrt(values.reduce((a, v) => a + (v - 1) ** 2, 0) / values.length);
  // The Kulla-Conty lobe integrates to 1 - E_table(v) exactly, so the truth is 1 up to the
  // table's E against the true single-scatter albedo (< 1e-3) and noise. The mean of ~42 000
  // values averages the noise out (2e-3 allows for the table); 64 Sobol samples per pixel measured
  // 0.008 to 0.013 RMS per pixel, and 0.02 bounds that with room.
  expect(Math.abs(mean - 1)).toBeLessThanOrEqual(2e-3);
  expect(rms).toBeLessThanOrEqual(0.02);
});

for (const material of [
  { name: 'gold-coloured metal', albedo: '#f0c080', metallic: 1, roughness: 0.5 },
  { name: 'red plastic', albedo: '#c03020', metallic: 0, roughness: 0.3 },
]) {
  test(`single bright texel: the ground truth is the reference BRDF under that light (${material.name})`, async ({ page }) => {
    test.setTimeout(170_000);
    await openIbl(page, {
      environment: 'texel',
      albedo: material.albedo,
      metallic: material.metallic,
      roughness: material.roughness,
      'ground-truth-samples': 32,
    });
    await waitConverged(page);
    const im = await images(page);
    // The reference (src/brdf, float64) evaluated in the page at the same points: f_r(v, l) (n.l) E
    // with l the texel's centre and E = L x Omega of the texel.
    const expected = await page.evaluate(
      async ({ material, size }) => {
        // Vite serves the sources; a string path keeps tsc from resolving them as files.
        const load = (path: string) => import(/* @vite-ignore */ path);
        const brdf = (await load('/src/brdf/index.ts')) as typeof import('../../src/brdf/index');
        const env = (await load('/src/gl/ibl/environments.ts')) as typeof import('../../src/gl/ibl/environments');
        const scene = (await load('/src/gl/ibl/scene.ts')) as typeof import('../../src/gl/ibl/scene');
        const color = (await load('/src/color/srgb.ts')) as typeof import('../../src/color/srgb');
        const l = env.brightTexelDirection();
        const out: { k: number; rgb: number[] }[] = [];
        for (let y = 8; y < size; y += 16)
          for (let x = 8; x < size; x += 16) {
            const hit = scene.tracePixel('sphere', x, y, size, size);
            if (!hit) continue;
            const m = { albedo: color.hexToLinear(material.albedo), metallic: material.metallic, roughness: material.roughness };
            const f = brdf.evaluateBrdf(m, hit.n, hit.v, l, { geometry: 'smith-height-correlated', multiScatter: true });
            const cos = Math.max(0, hit.n[0] * l[0] + hit.n[1] * l[1] + hit.n[2] * l[2]);
            out.push({ k: y * size + x, rgb: [0, 1, 2].map((c) => (f.diffuse[c]! + f.specular[c]!) * cos * env.BRIGHT_TEXEL.irradiance) });
          }
        return out;
      },
      { material, size: im.size },
    );
    let compared = 0;
    for (const { k, rgb } of expected) {
      if (!im.mask[k]) continue;
      for (let c = 0; c < 3; c++) {
        const gt = im.groundTruth[3 * k + c]!;
        // 2% + 2e-3: the texel spans 0.7 degrees, over which f_r (n.l) changes by well under 1%
        // for these lobes; the environment sampler draws that texel every time, so noise is tiny
        // (measured within 1%). One of 32 samples lost, a wrong pdf, MIS weight or BRDF term
        // errs by 3% or more.
        expect(Math.abs(gt - rgb[c]!), `pixel ${k} channel ${c}: ${gt} vs ${rgb[c]}`).toBeLessThanOrEqual(0.02 * rgb[c]! + 2e-3);
      }
      compared++;
    }
    expect(compared).toBeGreaterThan(40);
  });
}

for (const setup of [
  { environment: 'studio', roughness: 0.3, albedo: '#e8d4b0', metallic: 1 },
  { environment: 'sun-sky', roughness: 0.35, albedo: '#ffffff', metallic: 1 },
  // The case three.js won before the dominant direction was fitted (Filament's alpha^2 read
  // too close to the mirror direction at the rim): a rough white metal under the sun.
  { environment: 'sky', roughness: 0.6, albedo: '#ffffff', metallic: 1 },
]) {
  test(`split sum beats three.js PMREM against the ground truth on the same pixels, in less precompute time (${setup.environment})`, async ({ page }) => {
    test.setTimeout(180_000);
    await openIbl(page, { ...setup, 'ground-truth-samples': 256 });
    const r = await waitConverged(page);
    const [ours, three] = [r.modes.find((m) => m.name === 'split-sum')!, r.modes.find((m) => m.name === 'three-pmrem')!];
    console.log(
      `${setup.environment}: split sum RMSE ${ours.rmse.toPrecision(3)} max ${ours.maxAbsError.toPrecision(3)} in ${ours.precomputeMs.toFixed(0)} ms; three.js RMSE ${three.rmse.toPrecision(3)} max ${three.maxAbsError.toPrecision(3)} in ${three.precomputeMs.toFixed(0)} ms; ${r.pixels} pixels, ground-truth mean ${r.groundTruth.mean.toPrecision(3)}`,
    );
    expect(r.pixels).toBeGreaterThan(10_000);
    expect(Number.isFinite(ours.rmse) && Number.isFinite(three.rmse)).toBe(true);
    expect(ours.rmse).toBeLessThan(three.rmse);
    expect(ours.precomputeMs).toBeLessThanOrEqual(three.precomputeMs);
  });
}

test('the DFG LUT the split sum reads agrees with the TS quadrature (splitSum) to 2e-3', async ({ page }) => {
  test.setTimeout(150_000);
  await openIbl(page, { environment: 'furnace', 'ground-truth-samples': 1, geometry: 'smith-height-correlated' });
  await waitSplitSum(page);
  const worst = await page.evaluate(async () => {
    const load = (path: string) => import(/* @vite-ignore */ path);
    const brdf = (await load('/src/brdf/index.ts')) as typeof import('../../src/brdf/index');
    const el = document.getElementById('ibl') as HTMLElement & { readout: { lut: { size: number } | null }; lutNodesForTest(): Float32Array | null };
    const nodes = el.lutNodesForTest()!;
    const n = el.readout.lut!.size;
    let max = 0;
    // Every 9th node in each direction (both edges included): 15 x 15 quadratures.
    for (let j = 0; j < n; j += 9)
      for (let i = 0; i < n; i += 9) {
        const s = brdf.splitSum(brdf.tableNdotV(i, n), brdf.tableRoughness(j, n), { geometry: 'smith-height-correlated' });
        max = Math.max(max, Math.abs(nodes[2 * (j * n + i)]! - s.scale), Math.abs(nodes[2 * (j * n + i) + 1]! - s.bias));
      }
    return max;
  });
  // 2e-3: the bar; src/gl/lut/dfgLut.ts renders 256 evaluations of the horizon-clipped VNDF
  // rule per texel (DFG_LUT_SAMPLES / DFG_LUT_STRATEGY), about 1e-3 from the quadrature measured
  // at 128^2 by npm run bench, and tests/gpu/lut.spec.ts holds it to 2e-3 over a whole 32^2 table.
  expect(worst).toBeLessThanOrEqual(2e-3);
});

test('n = v = r at a grazing view: the true reflection of the sun is a tall streak, the split sum a round blob', async ({ page }) => {
  test.setTimeout(180_000);
  await openIbl(page, { environment: 'sun-sky', scene: 'floor', albedo: '#181818', metallic: 0, roughness: 0.2, 'ground-truth-samples': 64 });
  await waitConverged(page);
  const im = await images(page);
  /** Height / width of the region brighter than half the image's brightest pixel. */
  const aspect = (image: number[]) => {
    const lum = im.mask.map((m, k) => (m ? 0.2126 * image[3 * k]! + 0.7152 * image[3 * k + 1]! + 0.0722 * image[3 * k + 2]! : 0));
    const peak = Math.max(...lum);
    let [x0, x1, y0, y1] = [im.size, -1, im.size, -1];
    lum.forEach((v, k) => {
      if (v < 0.5 * peak) return;
      const x = k % im.size;
      const y = Math.floor(k / im.size);
      [x0, x1, y0, y1] = [Math.min(x0, x), Math.max(x1, x), Math.min(y0, y), Math.max(y1, y)];
    });
    return (y1 - y0 + 1) / (x1 - x0 + 1);
  };
  const truth = aspect(im.groundTruth);
  const split = aspect(im.splitSum);
  console.log(`grazing highlight height / width: ground truth ${truth.toFixed(2)}, split sum ${split.toFixed(2)}`);
  // Microfacet reflections stretch along the view at grazing angles (the half vector must tilt
  // by half the angle the reflection sweeps); a lobe filtered around R with n = v = R is round
  // on the sphere of directions. Both images share the camera and pixels, so perspective cancels;
  // 1.5 times the aspect is far outside what noise moves (a few pixels of a ~20-pixel region).
  expect(truth).toBeGreaterThan(1.5 * split);
  const r = await readout(page);
  expect(r.modes[0]!.rmse).toBeGreaterThan(0);
});
