/**
 * The IBL benchmark's in-page harness: window.iblBench measures, on this machine's GPU
 * (SwiftShader here), error against ground truth and run time, each timed to a read-back of its
 * result (there is no timer query, and gl.finish returns at once):
 *   lut({ geometry, size, samples, strategy })        the DFG LUT against the TS quadrature
 *   prefilter({ environment, strategy, fis, samples }) our prefiltered chain against its integral
 *   pmrem({ environment })                             three.js's PMREM against the same integral
 *   sphere({ environment, ...material })               split sum and three.js on the sphere vs ground truth
 * Times are warm: each run is made once untimed first (SwiftShader compiles on the first draw).
 */
import * as THREE from 'three';
import type { GeometryModel } from '../../src/brdf/index';
import { splitSumQuadrature, tableNdotV, tableRoughness } from '../../src/brdf/index';
import { installShaderErrorReporting } from '../../src/gl/core/programs';
import { buildDfgLut, getLut, type LutStrategy } from '../../src/gl/ibl/lut';
import { DFG_LUT_DEFAULT_SIZE, DFG_LUT_SAMPLES, DFG_LUT_STRATEGY } from '../../src/gl/lut/dfgLut';
import { loadEnvironment, type EnvironmentId } from '../../src/gl/ibl/environments';
import { EnvironmentGpu, type PrefilterSettings } from '../../src/gl/ibl/pipeline';
import { PREFILTER_LEVELS, levelRoughness } from '../../src/gl/ibl/constants';
import { iblProgram } from '../../src/gl/ibl/programs';
import { drawFullscreen } from '../../src/gl/core/fullscreenPass';
import { floatDataTexture, floatTarget } from '../../src/gl/core/targets';
import { syncRead } from '../../src/gl/core/gpuSteps';
import { IblComparison, type IblSettings } from '../../src/gl/ibl/comparison';
import { hexToLinear } from '../../src/color/srgb';

const renderer = new THREE.WebGLRenderer({ canvas: document.createElement('canvas'), antialias: false });
installShaderErrorReporting(renderer);

// ---- the DFG LUT ------------------------------------------------------------------------------

/** Nodes at which the LUT is checked: a 33 x 33 subset (every node of a 33-wide table, both edges). */
function checkedNodes(size: number): number[] {
  const step = Math.max(1, Math.floor((size - 1) / 32));
  const out: number[] = [];
  for (let i = 0; i < size; i += step) out.push(i);
  if (out[out.length - 1] !== size - 1) out.push(size - 1);
  return out;
}

const exactCache = new Map<string, { scale: number; bias: number }>();
function exact(NdotV: number, roughness: number, geometry: GeometryModel) {
  const key = `${geometry}/${NdotV}/${roughness}`;
  let v = exactCache.get(key);
  if (!v) {
    v = splitSumQuadrature(NdotV, roughness, { geometry });
    exactCache.set(key, v);
  }
  return v;
}

export interface LutResult {
  ms: number;
  maxError: number;
  meanError: number;
  nodesChecked: number;
}

function lut(o: { geometry: GeometryModel; size: number; samples: number; strategy: LutStrategy; dominantDirection: boolean }): LutResult {
  buildDfgLut(renderer, o).target.dispose(); // warm-up: compile
  const { target, ms } = buildDfgLut(renderer, o);
  const rgba = new Float32Array(o.size * o.size * 4);
  renderer.readRenderTargetPixels(target, 0, 0, o.size, o.size, rgba);
  target.dispose();
  const nodes = checkedNodes(o.size);
  let max = 0;
  let sum = 0;
  let count = 0;
  for (const j of nodes)
    for (const i of nodes) {
      const e = exact(tableNdotV(i, o.size), tableRoughness(j, o.size), o.geometry);
      const k = 4 * (j * o.size + i);
      for (const d of [Math.abs(rgba[k]! - e.scale), Math.abs(rgba[k + 1]! - e.bias)]) {
        max = Math.max(max, d);
        sum += d;
        count++;
      }
    }
  return { ms, maxError: max, meanError: sum / count, nodesChecked: nodes.length ** 2 };
}

// ---- the prefiltered chain ------------------------------------------------------------------

/** K directions spread evenly over the sphere (a Fibonacci lattice, deterministic). */
const DIRECTIONS = 256;
function directionTexture(): THREE.DataTexture {
  const data = new Float32Array(DIRECTIONS * 4);
  const golden = Math.PI * (3 - Math.sqrt(5));
  for (let k = 0; k < DIRECTIONS; k++) {
    const y = 1 - (2 * (k + 0.5)) / DIRECTIONS;
    const r = Math.sqrt(1 - y * y);
    data.set([r * Math.cos(golden * k), y, r * Math.sin(golden * k), 1], 4 * k);
  }
  return floatDataTexture(data, DIRECTIONS, 1, THREE.RGBAFormat, { name: 'bench/directions' });
}
const directions = directionTexture();

/** Reference samples per direction and technique (~4e-3 relative noise for the studio's lights). */
const REFERENCE_SAMPLES = 8192;

const references = new Map<EnvironmentId, Float32Array>();
async function reference(id: EnvironmentId): Promise<Float32Array> {
  let ref = references.get(id);
  if (!ref) {
    const env = await environment(id);
    const { material, uniforms: u } = iblProgram('prefilterReference', 'schlick-ggx');
    u.uDirections.value = directions;
    u.uSamples.value = REFERENCE_SAMPLES;
    u.uEquirect.value = env.equirect;
    u.uMarginalCdf.value = env.marginal;
    u.uConditionalCdf.value = env.conditional;
    u.uEnvNorm.value = env.tables.norm;
    const target = floatTarget(DIRECTIONS, PREFILTER_LEVELS, { name: 'bench/prefilter-reference' });
    drawFullscreen(renderer, material, { target });
    ref = new Float32Array(DIRECTIONS * PREFILTER_LEVELS * 4);
    renderer.readRenderTargetPixels(target, 0, 0, DIRECTIONS, PREFILTER_LEVELS, ref);
    target.dispose();
    references.set(id, ref);
  }
  return ref;
}

function probe(cube: THREE.Texture, lodScale: number): Float32Array {
  const { material, uniforms: u } = iblProgram('cubeProbe', 'schlick-ggx');
  u.uCube.value = cube;
  u.uDirections.value = directions;
  u.uLodScale.value = lodScale;
  const target = floatTarget(DIRECTIONS, PREFILTER_LEVELS, { name: 'bench/cube-probe' });
  drawFullscreen(renderer, material, { target });
  const out = new Float32Array(DIRECTIONS * PREFILTER_LEVELS * 4);
  renderer.readRenderTargetPixels(target, 0, 0, DIRECTIONS, PREFILTER_LEVELS, out);
  target.dispose();
  return out;
}

export interface LevelError {
  level: number;
  roughness: number;
  /** RMSE over the directions and RGB, divided by the reference's mean at that level */
  relativeRmse: number;
  /** max |x - ref| / the reference's mean */
  relativeMax: number;
}

function levelErrors(values: Float32Array, ref: Float32Array): LevelError[] {
  const out: LevelError[] = [];
  for (let m = 1; m < PREFILTER_LEVELS; m++) {
    let sq = 0;
    let max = 0;
    let mean = 0;
    for (let k = 0; k < DIRECTIONS; k++)
      for (let c = 0; c < 3; c++) {
        const i = 4 * (m * DIRECTIONS + k) + c;
        const d = values[i]! - ref[i]!;
        sq += d * d;
        max = Math.max(max, Math.abs(d));
        mean += ref[i]!;
      }
    mean /= 3 * DIRECTIONS;
    out.push({ level: m, roughness: levelRoughness(m), relativeRmse: Math.sqrt(sq / (3 * DIRECTIONS)) / mean, relativeMax: max / mean });
  }
  return out;
}

const images = new Map<EnvironmentId, Awaited<ReturnType<typeof loadEnvironment>>>();
async function environment(id: EnvironmentId): Promise<EnvironmentGpu> {
  let image = images.get(id);
  if (!image) {
    image = await loadEnvironment(id);
    images.set(id, image);
  }
  return new EnvironmentGpu(id, image);
}

async function prefilter(o: { environment: EnvironmentId } & PrefilterSettings) {
  const settings: PrefilterSettings = { strategy: o.strategy, fis: o.fis, samples: o.samples };
  const need = { prefilter: settings, irradiance: null, pmrem: false };
  const warm = await environment(o.environment);
  warm.advance(renderer, need, Infinity);
  warm.dispose();
  const env = await environment(o.environment);
  env.advance(renderer, need, Infinity);
  const chain = env.prefilteredChain(settings)!;
  const errors = levelErrors(probe(chain.value, 1), await reference(o.environment));
  const result = { environmentMs: env.environmentMs, prefilterMs: chain.ms, levels: errors };
  env.dispose();
  return result;
}

async function pmrem(o: { environment: EnvironmentId }) {
  const gen = new THREE.PMREMGenerator(renderer);
  const env = await environment(o.environment);
  gen.fromEquirectangular(env.equirectForThree).dispose(); // warm-up: compile
  const t0 = performance.now();
  const target = gen.fromEquirectangular(env.equirectForThree);
  syncRead(renderer, target);
  const ms = performance.now() - t0;
  // three.js's level m holds roughness 1 - sqrt(1 - m / maxLod), maxLod = mips - 1: the same
  // mapping as ours for the same number of levels, so levels compare one to one.
  const levels = (target.texture as unknown as { mipmaps: unknown[] }).mipmaps.length;
  if (levels !== PREFILTER_LEVELS) throw new Error(`three.js PMREM has ${levels} levels, ours ${PREFILTER_LEVELS}`);
  const errors = levelErrors(probe(target.texture, 1), await reference(o.environment));
  target.dispose();
  gen.dispose();
  env.dispose();
  return { ms, size: target.width, levels: errors };
}

// ---- the sphere, end to end -------------------------------------------------------------------

async function sphere(o: { environment: EnvironmentId; albedo: string; metallic: number; roughness: number; samples: number; groundTruthSamples: number }) {
  const s: IblSettings = {
    environment: o.environment,
    scene: 'sphere',
    albedo: hexToLinear(o.albedo),
    metallic: o.metallic,
    roughness: o.roughness,
    geometry: 'smith-height-correlated',
    multiScatter: true,
    irradiance: 'sh',
    dominantDirection: true,
    prefilter: { strategy: 'vndf', fis: true, samples: o.samples },
    irradianceSamples: 64,
    groundTruthSamples: o.groundTruthSamples,
  };
  const lutTexture = getLut(renderer, 'smith-height-correlated');
  // Warm-up (compiles every program, three.js's included): until the PMREM exists.
  const warm = await environment(o.environment);
  const first = new IblComparison();
  while (!warm.pmremTexture()) first.update(renderer, warm, lutTexture, { ...s, groundTruthSamples: 1 }, Infinity);
  first.dispose();
  warm.dispose();
  const env = await environment(o.environment);
  const c = new IblComparison();
  while (c.update(renderer, env, lutTexture, s, Infinity));
  const state = c.state;
  c.dispose();
  env.dispose();
  return state;
}

/** The site's LUT as src/gl/lut/dfgLut.ts makes it (its size, evaluations and strategy), with the dominant-direction fit. */
function siteLut() {
  const o = {
    geometry: 'smith-height-correlated' as const,
    size: DFG_LUT_DEFAULT_SIZE,
    samples: DFG_LUT_SAMPLES,
    strategy: DFG_LUT_STRATEGY,
    dominantDirection: true,
  };
  return { ...lut(o), size: o.size, samples: o.samples, strategy: o.strategy };
}

declare global {
  interface Window {
    iblBench: { lut: typeof lut; siteLut: typeof siteLut; prefilter: typeof prefilter; pmrem: typeof pmrem; sphere: typeof sphere; renderer: string };
  }
}

function rendererName(): string {
  const gl = renderer.getContext();
  const info = gl.getExtension('WEBGL_debug_renderer_info');
  return String(gl.getParameter(info ? info.UNMASKED_RENDERER_WEBGL : gl.RENDERER));
}

window.iblBench = { lut, siteLut, prefilter, pmrem, sphere, renderer: rendererName() };
