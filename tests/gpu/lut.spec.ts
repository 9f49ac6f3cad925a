/**
 * The split-sum DFG LUT rendered by shaders/lut/dfgLut.frag (GGX importance sampling, NDF or
 * VNDF at Hammersley points, or the clipped VNDF product rule; evaluation count as a define) at
 * the TS table's nodes i / (N - 1), read back as floats and compared with the TS reference: splitSum (deterministic quadrature, the truth) for the Monte
 * Carlo error, and splitSumMonteCarlo / splitSumClipped with the same points (the TS twins of the
 * shader) for the GLSL code itself; and its third channel, the fitted dominant direction, with
 * dominantDirectionMix. Prints max and mean error per strategy and sample count.
 */
import { expect, test } from '@playwright/test';
import type { GeometryModel } from '../../src/brdf/index';
// The reference runs in the page (brdfProbe.referenceSplitSum); Node imports only what has no
// data files (the dominant-direction correlation needs none).
import { GEOMETRY_MODELS } from '../../src/brdf/models';
import { alphaFromRoughness } from '../../src/brdf/roughness';
import { tableNdotV, tableRoughness } from '../../src/brdf/integrate/lutCoords';
import type { LutResult } from './probe';
import { useSerialProbePage } from './compare';
import { DFG_LUT_STRATEGIES, type DfgLutStrategy } from '../../src/gl/lut/defines';
import { DOMINANT_DIRECTION_MIN_VIEW_ANGLE } from '../../src/brdf/constants';
import { kernelCorrelation, trueLobePoints } from '../../src/brdf/integrate/dominantDirection';

const SIZE = 32;
const SAMPLES = [64, 256, 1024, 4096];
/**
 * The bar: 2e-3 against the exact split sum at 256 evaluations, and better at more. Met
 * by the clipped VNDF product rule (splitSumClipped; TS measures 8.8e-4 at 256, 2.2e-4 at 1024
 * on this grid), which is what the site's LUT uses. Hammersley VNDF, the textbook estimator kept
 * for comparison, gives 3.8e-3 .. 4.3e-3 at 256 (its kink at the horizon limits QMC to ~1/N).
 */
const MAX_ERROR = 2e-3;
const MAX_ERROR_AT = 256;
/**
 * GLSL vs its TS twin at the same points (Hammersley, or the clipped rule's nodes, whose ray ends
 * fp32 bisection may place a step away: the integrand is ~0 there). What differs is fp32 and
 * SwiftShader's sin/cos. Their error is a deterministic function of the angle, so it is
 * correlated across samples and does not average out: this test sees a few 1e-4 for VNDF, whose
 * sample directions use sin/cos, and 5e-5 for NDF. A wrong weight, pdf, Fresnel split or point
 * set moves it by the MC error itself or more (>= 1e-3).
 */
const TWIN_MAX_ERROR = 5e-4;

/**
 * GPU vs TS dominant direction, judged by what t is for: the correlation C(t) between the
 * prefilter's lobe and the true one (kernelCorrelation), which the fit maximises, as the
 * relative loss (C(t_TS) - C(t_GPU)) / C(t_TS). Both run the same scan and golden-section steps;
 * fp32 noise in C can make one comparison go the other way and move t within the final bracket
 * (1e-3), which where the lobe is narrowest (roughness 0.01 .. 0.03, grazing: C is sharply
 * peaked) costs up to ~1e-3 of C; measured 1e-6. Filament's t = alpha^2 in place of the fit
 * loses 0.5 (asserted below, so the comparison can fail).
 */
const DIRECTION_TWIN_MAX_LOSS = 1e-3;

const page = useSerialProbePage();

const exactCache = new Map<GeometryModel, number[]>();
async function exactTable(geometry: GeometryModel): Promise<number[]> {
  let t = exactCache.get(geometry);
  if (!t) {
    t = await page().evaluate((o) => window.brdfProbe.referenceSplitSum(o), { size: SIZE, geometry, strategy: 'quadrature' as const, samples: 0 });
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
  return {
    max,
    mean: sum / gpu.length,
    where: `n.v=${tableNdotV(texel % SIZE, SIZE).toFixed(3)} r=${tableRoughness(Math.floor(texel / SIZE), SIZE).toFixed(3)} ${at % 2 ? 'bias' : 'scale'}`,
  };
}

async function monteCarloTable(geometry: GeometryModel, strategy: DfgLutStrategy, samples: number): Promise<number[]> {
  return page().evaluate((o) => window.brdfProbe.referenceSplitSum(o), { size: SIZE, geometry, strategy, samples });
}

async function tsMonteCarloError(geometry: GeometryModel, strategy: 'ndf' | 'vndf', samples: number): Promise<number> {
  const e = errors(await monteCarloTable(geometry, strategy, samples), await exactTable(geometry));
  console.log(`${geometry} TS splitSumMonteCarlo ${strategy} ${samples} spp: max ${e.max.toExponential(2)} (${e.where})`);
  return e.max;
}

async function lut(geometry: GeometryModel, strategy: DfgLutStrategy, samples: number): Promise<LutResult> {
  return page().evaluate((o) => window.brdfProbe.splitSumLut(o), { size: SIZE, samples, strategy, geometry });
}

for (const geometry of GEOMETRY_MODELS)
  test(`DFG LUT vs splitSum: ${geometry}`, async () => {
    test.setTimeout(180_000);
    const exact = await exactTable(geometry);
    const maxError: Record<string, number> = {};
    for (const strategy of DFG_LUT_STRATEGIES)
      for (const samples of SAMPLES) {
        const result = await lut(geometry, strategy, samples);
        expect(result.data.every(Number.isFinite), 'every texel finite').toBe(true);
        const e = errors(result.data, exact);
        maxError[`${strategy}/${samples}`] = e.max;
        console.log(
          `${geometry} ${strategy} ${String(samples).padStart(4)} spp: max ${e.max.toExponential(2)} (${e.where}), mean ${e.mean.toExponential(2)}, ${result.ms.toFixed(0)} ms`,
        );
      }
    expect(maxError[`vndf-clipped/${MAX_ERROR_AT}`]!).toBeLessThanOrEqual(MAX_ERROR);
    // More evaluations, smaller error, for both VNDF estimators (demand a strict decrease).
    for (const strategy of ['vndf-clipped', 'vndf'] as const) {
      expect(maxError[`${strategy}/1024`]!).toBeLessThan(maxError[`${strategy}/256`]!);
      expect(maxError[`${strategy}/4096`]!).toBeLessThan(maxError[`${strategy}/1024`]!);
    }
    // Hammersley VNDF at 256: no worse than the TS estimator it implements, up to the twin tolerance.
    expect(maxError['vndf/256']!).toBeLessThanOrEqual((await tsMonteCarloError(geometry, 'vndf', 256)) + TWIN_MAX_ERROR);
    // Clipping the kink beats Hammersley at equal cost; visible-normal sampling beats half-vector
    // sampling (Heitz 2018).
    expect(maxError['vndf-clipped/256']!).toBeLessThan(maxError['vndf/256']!);
    expect(maxError['vndf/256']!).toBeLessThan(maxError['ndf/256']!);
  });

for (const strategy of DFG_LUT_STRATEGIES)
  test(`DFG LUT shader vs its TS twin: ${strategy}, 256 evaluations, every geometry`, async () => {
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

test("the LUT's third channel, the fitted dominant-direction mix, matches its TS twin", async () => {
  for (const geometry of GEOMETRY_MODELS) {
    const result = await lut(geometry, 'vndf-clipped', 256);
    const twin = await page().evaluate((o) => window.brdfProbe.referenceDominantDirection(o), { size: SIZE, geometry });
    let worst = { loss: 0, dt: 0, where: '' };
    let filamentWorst = 0;
    for (let k = 0; k < twin.length; k++) {
      const mu = Math.min(tableNdotV(k % SIZE, SIZE), Math.cos(DOMINANT_DIRECTION_MIN_VIEW_ANGLE));
      const r = tableRoughness(Math.floor(k / SIZE), SIZE);
      const alpha = alphaFromRoughness(r);
      const lobe = trueLobePoints(mu, alpha, { geometry });
      const best = kernelCorrelation(mu, alpha, twin[k]!, lobe);
      const loss = (best - kernelCorrelation(mu, alpha, result.direction[k]!, lobe)) / best;
      if (loss > worst.loss) worst = { loss, dt: result.direction[k]! - twin[k]!, where: `n.v=${mu.toFixed(3)} r=${r.toFixed(3)}` };
      filamentWorst = Math.max(filamentWorst, (best - kernelCorrelation(mu, alpha, alpha * alpha, lobe)) / best);
    }
    console.log(
      `dominant direction ${geometry}: worst relative loss of correlation ${worst.loss.toExponential(2)} (t off by ${worst.dt.toFixed(4)}) at ${worst.where}; Filament's alpha^2 loses up to ${filamentWorst.toExponential(2)}`,
    );
    expect(result.direction.every((t) => t >= 0 && t <= 1)).toBe(true);
    expect(worst.loss).toBeLessThanOrEqual(DIRECTION_TWIN_MAX_LOSS);
    expect(filamentWorst).toBeGreaterThan(10 * DIRECTION_TWIN_MAX_LOSS);
  }
});
