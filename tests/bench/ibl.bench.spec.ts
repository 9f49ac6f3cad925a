/**
 * The IBL benchmark (npm run bench; not a test: it asserts nothing but that every run finished).
 * For the DFG LUT and the prefiltered chain, error against ground truth and run time for each
 * strategy (LUT: NDF, VNDF, clipped VNDF; chain: NDF, VNDF, each with and without filtered
 * importance sampling), each sample count and
 * LUT size, and three.js's PMREM on the same environments; then the sphere end to end (split sum
 * and three.js against the Monte Carlo ground truth, same pixels). Times are warm and synchronised
 * by a read-back (SwiftShader here). Writes tests/bench/results/ibl.json and ibl.md, and
 * public/bench/ibl.json for the "Performance and accuracy" page (public/bench/index.html).
 */
import { test } from '@playwright/test';
import { mkdirSync, writeFileSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';

const here = dirname(fileURLToPath(import.meta.url));
const LUT_SIZES = [32, 64, 128];
const LUT_SAMPLES = [64, 256, 1024, 4096];
const STRATEGIES = ['ndf', 'vndf'] as const;
/** The LUT's point sets: Hammersley with NDF or VNDF sampling, and the clipped VNDF product rule (the site's). */
const LUT_STRATEGIES = ['ndf', 'vndf', 'vndf-clipped'] as const;
const LUT_STRATEGY_LABELS: Record<(typeof LUT_STRATEGIES)[number], string> = { ndf: 'NDF', vndf: 'VNDF', 'vndf-clipped': 'VNDF clipped' };
const PREFILTER_ENVIRONMENTS = ['studio', 'sky'] as const;
const PREFILTER_SAMPLES = [16, 64, 256, 1024];
const SPHERE_ENVIRONMENTS = ['studio', 'sky', 'night', 'sun-sky'] as const;
const SPHERE_MATERIALS = [
  { name: 'pale gold metal, roughness 0.3', albedo: '#e8d4b0', metallic: 1, roughness: 0.3 },
  { name: 'white metal, roughness 0.6', albedo: '#ffffff', metallic: 1, roughness: 0.6 },
];
const SPHERE_PREFILTER_SAMPLES = 128;
const SPHERE_GROUND_TRUTH_SAMPLES = 256;

interface LevelError {
  level: number;
  roughness: number;
  relativeRmse: number;
  relativeMax: number;
}
interface Mode {
  name: string;
  rmse: number;
  maxAbsError: number;
  precomputeMs: number;
}

test('IBL benchmark: LUT, prefiltered chain, PMREM, sphere', async ({ page }) => {
  await page.goto('/tests/bench/ibl-bench.html');
  await page.waitForFunction(() => window.iblBench !== undefined);
  const machine = await page.evaluate(() => window.iblBench.renderer);

  const lut: { size: number; samples: number; strategy: string; maxError: number; meanError: number; ms: number }[] = [];
  for (const size of LUT_SIZES)
    for (const samples of LUT_SAMPLES)
      for (const strategy of LUT_STRATEGIES) {
        const r = await page.evaluate((o) => window.iblBench.lut(o), {
          geometry: 'smith-height-correlated' as const,
          size,
          samples,
          strategy,
          dominantDirection: false,
        });
        lut.push({ size, samples, strategy, maxError: r.maxError, meanError: r.meanError, ms: r.ms });
        console.log(`LUT ${size}^2 ${strategy} ${samples}: max ${r.maxError.toExponential(2)} in ${r.ms.toFixed(0)} ms`);
      }
  // The site's LUT: the clipped rule and the dominant-direction fit in its third channel.
  const site = await page.evaluate(() => window.iblBench.siteLut());
  const siteLut = { size: site.size, samples: site.samples, strategy: site.strategy, maxError: site.maxError, ms: site.ms };
  console.log(`site LUT ${site.size}^2 with the dominant direction: ${site.ms.toFixed(0)} ms`);

  const prefilter: { environment: string; method: string; samples: number | null; ms: number; levels: LevelError[] }[] = [];
  for (const environment of PREFILTER_ENVIRONMENTS) {
    for (const strategy of STRATEGIES)
      for (const fis of [false, true])
        for (const samples of PREFILTER_SAMPLES) {
          const r = await page.evaluate((o) => window.iblBench.prefilter(o), { environment, strategy, fis, samples });
          const method = `${strategy.toUpperCase()}${fis ? ' + FIS' : ''}`;
          prefilter.push({ environment, method, samples, ms: r.prefilterMs + r.environmentMs, levels: r.levels });
          console.log(
            `prefilter ${environment} ${method} ${samples}: ${r.levels.map((l) => l.relativeRmse.toFixed(3)).join(' ')} in ${(r.prefilterMs + r.environmentMs).toFixed(0)} ms`,
          );
        }
    const p = await page.evaluate((o) => window.iblBench.pmrem(o), { environment });
    prefilter.push({ environment, method: `three.js PMREM (${p.size}² faces)`, samples: null, ms: p.ms, levels: p.levels });
    console.log(`PMREM ${environment}: ${p.levels.map((l) => l.relativeRmse.toFixed(3)).join(' ')} in ${p.ms.toFixed(0)} ms`);
  }

  const sphere: { environment: string; material: string; groundTruthSamples: number; pixels: number; groundTruthMean: number; modes: Mode[] }[] = [];
  for (const environment of SPHERE_ENVIRONMENTS)
    for (const m of SPHERE_MATERIALS) {
      const st = await page.evaluate((o) => window.iblBench.sphere(o), {
        environment,
        albedo: m.albedo,
        metallic: m.metallic,
        roughness: m.roughness,
        samples: SPHERE_PREFILTER_SAMPLES,
        groundTruthSamples: SPHERE_GROUND_TRUTH_SAMPLES,
      });
      sphere.push({
        environment,
        material: m.name,
        groundTruthSamples: st.groundTruthSamples,
        pixels: st.pixels,
        groundTruthMean: st.groundTruthMean,
        modes: st.modes,
      });
      console.log(`sphere ${environment} ${m.name}: ${st.modes.map((x) => `${x.name} ${x.rmse.toPrecision(3)} (${x.precomputeMs.toFixed(0)} ms)`).join(', ')}`);
    }

  const results = {
    generated: new Date().toISOString(),
    machine,
    notes: [
      'Times are warm (each configuration run once untimed first) and end with a read-back of the result: there is no timer query here and gl.finish returns at once.',
      'LUT error: max and mean |GPU - splitSumQuadrature| over a 33 x 33 subset of the nodes (both edges included), height-correlated Smith. "VNDF clipped" is the product rule clipped at the horizon (splitSumClipped), what the site uses; samples = integrand evaluations. These times are the integration alone; the site\'s LUT also fits the dominant direction into its third channel, and its time with the fit is given separately.',
      'Prefiltered chain error: RMSE over 256 Fibonacci directions and RGB, divided by the mean of the reference, per mip (mip m holds roughness 1 - sqrt(1 - m / 5)); the reference is the prefilter integral evaluated against the equirect itself with 8192 MIS samples per technique. Mip 0 (the mirror) is a copy and not listed.',
      `Sphere: ${SPHERE_GROUND_TRUTH_SAMPLES} ground-truth samples per pixel, ${SPHERE_PREFILTER_SAMPLES} VNDF + FIS prefilter samples, SH irradiance, errors in linear radiance on the same pixels; precompute = environment cube + prefiltered chain + SH (ours) or PMREMGenerator.fromEquirectangular (three.js).`,
    ],
    lut,
    siteLut,
    prefilter,
    sphere,
  };
  const resultsDir = join(here, 'results');
  mkdirSync(resultsDir, { recursive: true });
  writeFileSync(join(resultsDir, 'ibl.json'), `${JSON.stringify(results, null, 2)}\n`);
  writeFileSync(join(resultsDir, 'ibl.md'), markdown(results));
  const publicDir = join(here, '..', '..', 'public', 'bench');
  mkdirSync(publicDir, { recursive: true });
  writeFileSync(join(publicDir, 'ibl.json'), `${JSON.stringify(results, null, 2)}\n`);
});

function markdown(r: {
  generated: string;
  machine: string;
  lut: { size: number; samples: number; strategy: string; maxError: number; ms: number }[];
  siteLut: { size: number; samples: number; strategy: string; maxError: number; ms: number };
  prefilter: { environment: string; method: string; samples: number | null; ms: number; levels: LevelError[] }[];
  sphere: { environment: string; material: string; pixels: number; groundTruthMean: number; modes: Mode[] }[];
}): string {
  const e = (x: number) => x.toExponential(1);
  const lines: string[] = [`<!-- generated by tests/bench/ibl.bench.spec.ts (npm run bench), ${r.generated}, ${r.machine} -->`, ''];
  lines.push('DFG LUT, max error against the TS quadrature (height-correlated Smith) and time:', '');
  const labels = LUT_STRATEGIES.map((s) => LUT_STRATEGY_LABELS[s]);
  lines.push(`| size | samples | ${labels.map((l) => `${l} max error`).join(' | ')} | ${labels.map((l) => `${l} ms`).join(' | ')} |`);
  lines.push(`|---|---|${LUT_STRATEGIES.map(() => '---|---|').join('')}`);
  for (const size of [...new Set(r.lut.map((x) => x.size))])
    for (const samples of [...new Set(r.lut.map((x) => x.samples))]) {
      const rows = LUT_STRATEGIES.map((s) => r.lut.find((x) => x.size === size && x.samples === samples && x.strategy === s)!);
      lines.push(`| ${size}² | ${samples} | ${rows.map((x) => e(x.maxError)).join(' | ')} | ${rows.map((x) => x.ms.toFixed(0)).join(' | ')} |`);
    }
  lines.push(
    '',
    `The site's LUT (${r.siteLut.size}², ${r.siteLut.strategy}, ${r.siteLut.samples} evaluations, with the dominant-direction fit in its third channel): max error ${e(r.siteLut.maxError)}, ${r.siteLut.ms.toFixed(0)} ms.`,
  );
  lines.push('', 'Prefiltered chain, relative RMSE per mip against the prefilter integral, and time (environment cube + chain):', '');
  const levels = r.prefilter[0]?.levels ?? [];
  lines.push(`| environment | method | samples | ${levels.map((l) => `mip ${l.level} (r ${l.roughness.toFixed(2)})`).join(' | ')} | ms |`);
  lines.push(`|---|---|---|${levels.map(() => '---|').join('')}---|`);
  for (const p of r.prefilter)
    lines.push(`| ${p.environment} | ${p.method} | ${p.samples ?? '—'} | ${p.levels.map((l) => l.relativeRmse.toFixed(3)).join(' | ')} | ${p.ms.toFixed(0)} |`);
  lines.push('', 'Sphere against the Monte Carlo ground truth (linear radiance, same pixels):', '');
  lines.push(
    '| environment | material | split sum RMSE | split sum max | split sum precompute (ms) | three.js RMSE | three.js max | PMREM (ms) |',
    '|---|---|---|---|---|---|---|---|',
  );
  for (const s of r.sphere) {
    const [a, b] = [s.modes.find((m) => m.name === 'split-sum')!, s.modes.find((m) => m.name === 'three-pmrem')!];
    const g = (x: number) => x.toPrecision(3);
    lines.push(
      `| ${s.environment} | ${s.material} | ${g(a.rmse)} | ${g(a.maxAbsError)} | ${a.precomputeMs.toFixed(0)} | ${g(b.rmse)} | ${g(b.maxAbsError)} | ${b.precomputeMs.toFixed(0)} |`,
    );
  }
  return `${lines.join('\n')}\n`;
}
