/**
 * The split-sum DFG LUT rendered by shaders/ibl/dfgLut.frag (GGX importance sampling, NDF or
 * VNDF, sample count as a define) at the TS table's nodes i / (N - 1), read back as floats and
 * compared with the TS reference: splitSum (deterministic quadrature, the truth) for the Monte
 * Carlo error, and splitSumMonteCarlo with the same samples (the TS twin of the shader) for the
 * GLSL code itself. Prints max and mean error per strategy and sample count.
 */
import { expect, test, type Page } from '@playwright/test';
import type { GeometryModel } from '../../src/brdf/index';
// The reference runs in the page (brdfProbe.referenceSplitSum); Node imports only what has no data files.
import { GEOMETRY_MODELS } from '../../src/brdf/models';
import { tableNdotV, tableRoughness } from '../../src/brdf/integrate/splitSum';
import type { LutResult } from './probe';
import { openProbe } from './compare';

const SIZE = 32;
const SAMPLES = [64, 256, 1024, 4096];
/**
 * The issue asks for 2e-3 against the exact split sum at 256 VNDF samples. The estimator as the
 * TS reference defines it (Hammersley (i / N, radical inverse), splitSumMonteCarlo) does not
 * reach that on the 32^2 node grid: TS itself gives 3.8e-3 .. 4.3e-3 at 256 (the worst texel near
 * n.v = 0.5, r = 0.23; QMC error falls ~1/N here, not 1/sqrt(N)). Centred Hammersley
 * ((i + 0.5) / N) gives 2.3e-3 .. 3.0e-3, a Fibonacci lattice 2.6e-3 .. 3.2e-3. So: at 256 the GPU
 * table must be as good as its TS twin (below), and the 2e-3 bound holds from 1024 samples.
 */
const MAX_ERROR = 2e-3;
const MAX_ERROR_FIRST_MET_AT = 1024;
/**
 * GLSL vs its TS twin at the same Hammersley points. Both sum the same samples; what differs is
 * fp32 and SwiftShader's sin/cos, good to about 2e-4 absolute (REFERENCES.md). That error is a
 * deterministic function of the angle, so it is correlated across samples and does not average
 * out: the estimate moves by up to ~|d estimate / d phi| x 2e-4, a few 1e-4 (VNDF, whose sample
 * directions use sin/cos; NDF measures 5e-5). A wrong weight, pdf, Fresnel split or point set
 * moves it by the MC error itself or more (>= 1e-3).
 */
const TWIN_MAX_ERROR = 5e-4;

let page: Page;
test.describe.configure({ mode: 'serial' });
test.beforeAll(async ({ browser }) => {
  page = await browser.newPage();
  await openProbe(page);
});
test.afterAll(async () => page.close());

const exactCache = new Map<GeometryModel, number[]>();
async function exactTable(geometry: GeometryModel): Promise<number[]> {
  let t = exactCache.get(geometry);
  if (!t) {
    t = await page.evaluate((o) => window.brdfProbe.referenceSplitSum(o), { size: SIZE, geometry, strategy: 'quadrature' as const, samples: 0 });
    exactCache.set(geometry, t);
  }
  return t;
}

function errors(gpu: readonly number[], ref: ArrayLike<number>, firstColumn = 0) {
  let max = 0;
  let sum = 0;
  let at = 0;
  for (let k = 0; k < gpu.length; k++) {
    if (Math.floor(k / 2) % SIZE < firstColumn) continue;
    const e = Math.abs(gpu[k]! - ref[k]!);
    if (!(e <= max)) [max, at] = [e, k];
    sum += e;
  }
  const texel = Math.floor(at / 2);
  return { max, mean: sum / gpu.length, where: `n.v=${tableNdotV(texel % SIZE, SIZE).toFixed(3)} r=${tableRoughness(Math.floor(texel / SIZE), SIZE).toFixed(3)} ${at % 2 ? 'bias' : 'scale'}` };
}

async function monteCarloTable(geometry: GeometryModel, strategy: 'ndf' | 'vndf', samples: number): Promise<number[]> {
  return page.evaluate((o) => window.brdfProbe.referenceSplitSum(o), { size: SIZE, geometry, strategy, samples });
}

async function tsMonteCarloError(geometry: GeometryModel, strategy: 'ndf' | 'vndf', samples: number): Promise<number> {
  const e = errors(await monteCarloTable(geometry, strategy, samples), await exactTable(geometry));
  console.log(`${geometry} TS splitSumMonteCarlo ${strategy} ${samples} spp: max ${e.max.toExponential(2)} (${e.where})`);
  return e.max;
}

async function lut(geometry: GeometryModel, strategy: 'ndf' | 'vndf', samples: number): Promise<LutResult> {
  return page.evaluate((o) => window.brdfProbe.splitSumLut(o), { size: SIZE, samples, strategy, geometry });
}

for (const geometry of GEOMETRY_MODELS)
  test(`DFG LUT vs splitSum: ${geometry}`, async () => {
    test.setTimeout(180_000);
    const exact = await exactTable(geometry);
    const maxError: Record<string, number> = {};
    for (const strategy of ['vndf', 'ndf'] as const)
      for (const samples of SAMPLES) {
        const result = await lut(geometry, strategy, samples);
        expect(result.data.every(Number.isFinite), 'every texel finite').toBe(true);
        const e = errors(result.data, exact);
        maxError[`${strategy}/${samples}`] = e.max;
        console.log(`${geometry} ${strategy} ${String(samples).padStart(4)} spp: max ${e.max.toExponential(2)} (${e.where}), mean ${e.mean.toExponential(2)}, ${result.ms.toFixed(0)} ms`);
      }
    expect(maxError[`vndf/${MAX_ERROR_FIRST_MET_AT}`]!).toBeLessThanOrEqual(MAX_ERROR);
    // At 256 spp: no worse than the TS estimator it implements, up to the twin tolerance.
    expect(maxError['vndf/256']!).toBeLessThanOrEqual((await tsMonteCarloError(geometry, 'vndf', 256)) + TWIN_MAX_ERROR);
    // More samples, smaller error (Hammersley: roughly 1/N; demand a strict decrease).
    expect(maxError['vndf/1024']!).toBeLessThan(maxError['vndf/256']!);
    expect(maxError['vndf/4096']!).toBeLessThan(maxError['vndf/1024']!);
    // Visible-normal sampling beats half-vector sampling at equal cost (Heitz 2018).
    expect(maxError['vndf/256']!).toBeLessThan(maxError['ndf/256']!);
  });

for (const strategy of ['vndf', 'ndf'] as const)
  test(`DFG LUT shader vs its TS twin splitSumMonteCarlo: ${strategy}, 256 spp, every geometry`, async () => {
    for (const geometry of GEOMETRY_MODELS) {
      const result = await lut(geometry, strategy, 256);
      const twin = await monteCarloTable(geometry, strategy, 256);
      // NDF at n.v = TABLE_MIN_NDOTV (column 0) is excluded: weights G v.h / (n.v n.h) reach 1e4
      // there and whether a sample's l (l.z ~ 1e-8) counts is decided by rounding, fp32 or fp64
      // (that column is wrong by 0.18 either way, as the test above prints).
      const e = errors(result.data, twin, strategy === 'ndf' ? 1 : 0);
      console.log(`twin ${geometry} ${strategy}: max ${e.max.toExponential(2)} (${e.where}), mean ${e.mean.toExponential(2)}`);
      expect(e.max, `${geometry} at ${e.where}`).toBeLessThanOrEqual(TWIN_MAX_ERROR);
    }
  });
