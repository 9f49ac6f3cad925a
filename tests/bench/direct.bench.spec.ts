/**
 * The direct-lighting benchmark (npm run bench; `npm run bench -- -g direct` alone). For every
 * material variant a <pbr-material> can compile (benchVariants: geometry, Fresnel, diffuse,
 * multiple scattering, precision) and for three.js's MeshStandardMaterial and
 * MeshPhysicalMaterial, on the widget's 512 x 512 sphere with one and with three lights: the
 * frame time (ratio to the default variant in the same run, and ms) and the error of the
 * radiance against the float64 reference (REFERENCE_MODEL) on the pixels wholly inside the
 * silhouette. Asserts only that three.js's light units match ours (a Lambert-only case agrees);
 * never fails on a slow machine. Writes tests/bench/results/direct.json, direct.md and
 * direct.svg, and public/bench/direct.json and direct.svg for the "Performance and accuracy" page.
 */
import { expect, test } from '@playwright/test';
import { mkdirSync, writeFileSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { DEFAULT_VARIANT, type MaterialVariant } from '../../src/gl/material/variants';
import type { PeerKind, Timing } from './direct-bench';
import { BENCH_ROWS, benchVariants, median, paretoFront, REFERENCE_MODEL, SILHOUETTE_MARGIN, variantLabel } from './direct-metrics';
import { timeErrorSvg } from './direct-plot';

const here = dirname(fileURLToPath(import.meta.url));
const LIGHT_COUNTS = [1, 3];
/**
 * Per configuration: one untimed draw of it and of the default variant (the compile), then 3 runs
 * of one draw of each, alternated; medians. Cut to this so the 100 configurations stay near 5
 * minutes on 2 shared SwiftShader cores (each new variant's first draw is also its compile).
 */
const TIMING: Timing = { warmup: 1, frames: 1, repeats: 3 };
const PEERS: { kind: PeerKind; name: string }[] = [
  { kind: 'standard', name: 'three.js MeshStandardMaterial' },
  { kind: 'physical', name: 'three.js MeshPhysicalMaterial' },
];
/** The Lambert-only check: three.js's MeshLambertMaterial against albedo / pi, relative RMSE (tessellation alone is ~1e-3; a factor pi would be 2.1). */
const LAMBERT_TOLERANCE = 0.01;

interface Row {
  name: string;
  peer: boolean;
  variant: MaterialVariant | null;
  ms: number;
  samples: number[];
  baselineSamples: number[];
  /** the default variant's ms, timed alternately with this row */
  baselineMs: number;
  /** median of the per-repeat ratios ms / baselineMs */
  ratio: number;
  rmse: number;
  max: number;
  relativeRmse: number;
  clipped: number;
  pareto: boolean;
}
interface Scene {
  lights: number;
  pixels: number;
  exposure: number;
  referenceMean: number;
  referencePeak: number;
  /** the default variant's ms: the median of every baseline run of this light count */
  defaultMs: number;
  lambertCheck: { relativeRmse: number; max: number; tolerance: number };
  rows: Row[];
}
interface DirectResults {
  generated: string;
  machine: string;
  size: number;
  timing: Timing;
  reference: typeof REFERENCE_MODEL;
  scenes: Scene[];
  notes: string[];
}

test('direct-lighting benchmark: every variant and three.js, time against error', async ({ page }) => {
  test.setTimeout(15 * 60_000);
  await page.goto('/tests/bench/direct-bench.html');
  await page.waitForFunction(() => window.directBench !== undefined);
  const { machine, size } = await page.evaluate(() => ({ machine: window.directBench.renderer, size: window.directBench.size }));
  const variants = benchVariants();
  const scenes: Scene[] = [];
  for (const lights of LIGHT_COUNTS) {
    const prep = await page.evaluate((o) => window.directBench.prepare(o), { lights });
    console.log(`${lights} light(s): ${prep.pixels} pixels, reference peak ${prep.referencePeak.toFixed(3)}, EV ${prep.exposure}, ${prep.ms.toFixed(0)} ms`);
    const lambert = await page.evaluate((o) => window.directBench.peer(o), {
      kind: 'lambert' as const,
      baseline: DEFAULT_VARIANT,
      lights,
      timing: { warmup: 1, frames: 1, repeats: 1 },
    });
    console.log(`  Lambert check: relative RMSE ${lambert.relativeRmse.toExponential(2)}`);
    expect(lambert.relativeRmse, 'three.js MeshLambertMaterial against albedo / pi: the light units agree').toBeLessThan(LAMBERT_TOLERANCE);
    const rows: Omit<Row, 'pareto'>[] = [];
    for (const variant of variants) {
      const r = await page.evaluate((o) => window.directBench.ours(o), { variant, baseline: DEFAULT_VARIANT, lights, timing: TIMING });
      rows.push({ name: variantLabel(variant), peer: false, variant, ...pick(r) });
      console.log(`  ${variantLabel(variant)}: ${r.ratio.toFixed(2)}x, ${r.ms.toFixed(1)} ms, RMSE ${r.rmse.toExponential(2)}`);
    }
    for (const p of PEERS) {
      const r = await page.evaluate((o) => window.directBench.peer(o), { kind: p.kind, baseline: DEFAULT_VARIANT, lights, timing: TIMING });
      rows.push({ name: p.name, peer: true, variant: null, ...pick(r) });
      console.log(`  ${p.name}: ${r.ratio.toFixed(2)}x, ${r.ms.toFixed(1)} ms, RMSE ${r.rmse.toExponential(2)}`);
    }
    const withRatio = rows.map((r) => ({ ...r, pareto: false }));
    for (const i of paretoFront(withRatio.map((r) => ({ time: r.ratio, error: r.rmse })))) withRatio[i]!.pareto = true;
    scenes.push({
      lights,
      pixels: prep.pixels,
      exposure: prep.exposure,
      referenceMean: prep.referenceMean,
      referencePeak: prep.referencePeak,
      defaultMs: median(rows.flatMap((r) => r.baselineSamples)),
      lambertCheck: { relativeRmse: lambert.relativeRmse, max: lambert.max, tolerance: LAMBERT_TOLERANCE },
      rows: withRatio,
    });
  }

  const results: DirectResults = {
    generated: new Date().toISOString(),
    machine,
    size,
    timing: TIMING,
    reference: REFERENCE_MODEL,
    scenes,
    notes: notes(size),
  };
  const svg = timeErrorSvg(
    scenes.map((s) => ({
      title: `${s.lights} light${s.lights > 1 ? 's' : ''}`,
      points: s.rows.map((r) => ({ label: r.name, ratio: r.ratio, rmse: r.rmse, peer: r.peer })),
    })),
    `Direct lighting on a ${size} x ${size} sphere: frame time against RMSE, ${machine}`,
  );
  const resultsDir = join(here, 'results');
  const publicDir = join(here, '..', '..', 'public', 'bench');
  mkdirSync(resultsDir, { recursive: true });
  mkdirSync(publicDir, { recursive: true });
  const json = `${JSON.stringify(results, null, 2)}\n`;
  writeFileSync(join(resultsDir, 'direct.json'), json);
  writeFileSync(join(resultsDir, 'direct.md'), markdown(results));
  writeFileSync(join(resultsDir, 'direct.svg'), svg);
  writeFileSync(join(publicDir, 'direct.json'), `${JSON.stringify(withoutSamples(results))}\n`);
  writeFileSync(join(publicDir, 'direct.svg'), svg);
});

/** The page's copy (precached by the service worker): no per-run samples, which it does not show. */
function withoutSamples(r: DirectResults): DirectResults {
  return { ...r, scenes: r.scenes.map((s) => ({ ...s, rows: s.rows.map((row) => ({ ...row, samples: [], baselineSamples: [] })) })) };
}

function pick(r: Omit<Row, 'name' | 'peer' | 'variant' | 'pareto'>) {
  return {
    ms: r.ms,
    samples: r.samples,
    baselineSamples: r.baselineSamples,
    baselineMs: r.baselineMs,
    ratio: r.ratio,
    rmse: r.rmse,
    max: r.max,
    relativeRmse: r.relativeRmse,
    clipped: r.clipped,
  };
}

function notes(size: number): string[] {
  const ref = REFERENCE_MODEL;
  return [
    `Variants: every combination of ${BENCH_ROWS.join(', ')} (src/gl/material/variants.ts), the other rows at their defaults; the default variant is ${variantLabel(DEFAULT_VARIANT)}. The scene is a <pbr-material>'s at its defaults (src/gl/material/view.ts: its 96 x 64 sphere mesh, camera and lights; material and light parameters from MATERIAL_SCHEMA), tone mapping none.`,
    `Time: ${TIMING.warmup} untimed draws and a read-back first (the pipeline compile), then ${TIMING.repeats} runs of ${TIMING.frames} draws each ended by a 1-pixel readPixels (no timer query here, gl.finish returns at once), per frame, CPU side of three.js's render included. Each run alternates with one of the default variant, so the machine's drift hits both: the ratio is the median of the per-run ratios, ms the median of the row's runs (the default's own row is timed against itself, so its distance from 1 shows the noise). All draws go to a ${size} x ${size} RGBA32F target with a depth buffer and no MSAA, ours and three.js's alike.`,
    `Error: linear radiance against the float64 TS reference (src/brdf: ${ref.geometry} G, ${ref.fresnel} Fresnel, ${ref.diffuse} diffuse, multiple scattering ${ref.multiScatter ? 'on' : 'off'}) evaluated per pixel at the pixel centre's n and v on the analytic unit sphere (camera ray through the centre), RMSE and max over R, G, B of the pixels whose four corners all see the sphere shrunk by ${SILHOUETTE_MARGIN} (edge pixels are partly covered and the mesh is inscribed in the sphere, so they are left out). The error includes the mesh's interpolated normals, which every row shares.`,
    "Our shader always ends in exposure, clamp and sRGB encoding: it is drawn at a whole-number EV that keeps the reference's peak at or under 0.5, and its output decoded (IEC 61966-2-1) and divided by 2^EV; 'clipped' counts channels that reached 1. three.js's materials write linear radiance to a float target (NoToneMapping, no output encoding off-screen).",
    "Light units: three.js (r165 and later, no legacy lights) gives a DirectionalLight's shader color x intensity, irradiance = (n.l) color x intensity, Lambert diffuse = albedo / pi: the same E as ours (irradiance at normal incidence), so intensities pass unchanged, with no factor pi (the legacy lights multiplied by pi). Checked each run: MeshLambertMaterial against albedo / pi (lambertCheck).",
    'SwiftShader runs mediump at full precision, so the mediump rows measure the same arithmetic as highp here; on a GPU with true half-precision ALUs they differ.',
  ];
}

function markdown(r: DirectResults): string {
  const e = (x: number) => x.toExponential(2);
  const lines: string[] = [`<!-- generated by tests/bench/direct.bench.spec.ts (npm run bench), ${r.generated}, ${r.machine} -->`, ''];
  lines.push(
    `Direct lighting, ${r.size} x ${r.size} sphere, every variant and three.js: frame time (median of ${r.timing.repeats} x ${r.timing.frames} draws; ratio to the default variant, same run) and error of the radiance against the float64 reference (${r.reference.geometry}, ${r.reference.fresnel} Fresnel, ${r.reference.diffuse}, multiple scattering). Renderer: ${r.machine}.`,
    '',
    '![frame time against RMSE](direct.svg)',
  );
  for (const s of r.scenes) {
    lines.push(
      '',
      `${s.lights} light${s.lights > 1 ? 's' : ''}: ${s.pixels} pixels, reference mean ${s.referenceMean.toPrecision(3)}, peak ${s.referencePeak.toPrecision(3)}; Lambert check (three.js vs albedo / pi) relative RMSE ${e(s.lambertCheck.relativeRmse)}.`,
      '',
      '| variant | × default | ms | default ms (paired) | RMSE | max | relative RMSE | Pareto |',
      '|---|---|---|---|---|---|---|---|',
    );
    for (const row of s.rows)
      lines.push(
        `| ${row.name} | ${row.ratio.toFixed(3)} | ${row.ms.toFixed(1)} | ${row.baselineMs.toFixed(1)} | ${e(row.rmse)} | ${e(row.max)} | ${e(row.relativeRmse)} | ${row.pareto ? '●' : ''} |`,
      );
  }
  lines.push('', ...r.notes.map((n) => `- ${n}`));
  return `${lines.join('\n')}\n`;
}
