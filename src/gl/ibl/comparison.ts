/**
 * One <pbr-ibl>'s three renders of the same scene, at COMPARE_SIZE^2, as float images:
 *   - split sum: our pipeline (shaders/ibl/iblShade.frag) from the shared precomputation;
 *   - three.js: MeshStandardMaterial with the PMREMGenerator's map of the same environment and
 *     the same material (the peer to beat);
 *   - ground truth: progressive Monte Carlo of our BRDF against the environment itself
 *     (shaders/ibl/groundTruth.frag), a few samples per pixel per frame until the target count.
 * Each is read back after it changes, and the errors (RMSE and max over the surface, in linear
 * radiance) are measured on the pixels all three cover.
 */
import * as THREE from 'three';
import type { GeometryModel, Vec3 } from '../../brdf/index';
import { energyTable, lookupEnergyLost } from '../../brdf/index';
import { compileFullscreen, drawFullscreen } from '../core/fullscreenPass';
import { compileWait, drawInBands, PRESENT_INTERVAL_MS, runSteps, startWarmUp, syncRead, warmUp, type Rect, type Steps } from '../core/gpuSteps';
import { floatTarget } from '../core/targets';
import type { Uniforms } from '../core/uniforms';
import { getEnergyTexture } from '../material/energyTexture';
import { COMPARE_SIZE, type IblScene } from './constants';
import { diffuseFresnelTexture } from './diffuseFresnel';
import type { EnvironmentId } from './environments';
import type { DfgLut } from './lut';
import type { EnvironmentGpu, Need, PrefilterSettings } from './pipeline';
import { iblProgram, type IBL_MATERIAL_UNIFORMS } from './programs';
import { sceneGeometry, setSceneUniforms, threeCamera } from './scene';
import { luminance } from './equirect';

export type IrradianceMode = 'sh' | 'convolution';

export interface IblSettings {
  environment: EnvironmentId;
  scene: IblScene;
  /** linear RGB */
  albedo: Vec3;
  metallic: number;
  roughness: number;
  geometry: GeometryModel;
  multiScatter: boolean;
  irradiance: IrradianceMode;
  /** Read the prefiltered map along the lobe's dominant direction (true) or the mirror direction. */
  dominantDirection: boolean;
  prefilter: PrefilterSettings;
  /** Samples per texel of the cosine convolution (with FIS). */
  irradianceSamples: number;
  /** Ground-truth samples per pixel to converge to. */
  groundTruthSamples: number;
}

export interface ModeError {
  name: 'split-sum' | 'three-pmrem';
  /** sqrt(mean over pixels and RGB channels of (x - truth)^2), linear radiance */
  rmse: number;
  /** max over pixels and channels of |x - truth| */
  maxAbsError: number;
  /** the environment-dependent precomputation behind this image, ms (SwiftShader, read-back synchronised) */
  precomputeMs: number;
}

export interface ComparisonState {
  phase: 'precomputing' | 'converging' | 'converged';
  groundTruthSamples: number;
  groundTruthTarget: number;
  /** RMS over the pixels of the ground truth's standard error (luminance): its own noise */
  groundTruthNoise: number;
  /** mean luminance of the ground truth over the compared pixels */
  groundTruthMean: number;
  pixels: number;
  modes: ModeError[];
  /**
   * Top of the heat-map ramp: the 99.5th percentile over the pixels of max_rgb |x - truth|, the
   * larger of the two modes, so both heat maps share one scale (and one hot pixel cannot wash
   * the rest out).
   */
  heatMax: number;
  /** ms of the precomputation parts of the split sum */
  timings: { environment: number; prefilter: number; irradiance: number; sh: number; pmrem: number };
}

const MAX_SAMPLES_PER_PASS = 256;
/** Fixed seed of the ground truth's per-pixel rotations: the same picture every run. */
export const GROUND_TRUTH_SEED = 0x2545f491;

/** A COMPARE_SIZE^2 RGBA32F image, bilinear (the display samples it at canvas resolution). */
function compareTarget(name: string, depth = false): THREE.WebGLRenderTarget {
  return floatTarget(COMPARE_SIZE, COMPARE_SIZE, { name: `ibl/compare/${name}`, filter: 'linear', depth });
}

export function needFor(s: IblSettings): Need {
  return {
    prefilter: s.prefilter,
    // The convolution is always made: the irradiance view compares it with SH.
    irradiance: { samples: s.irradianceSamples, fis: true },
    pmrem: true,
  };
}

function materialKey(s: IblSettings): string {
  return JSON.stringify([s.environment, s.scene, s.albedo, s.metallic, s.roughness, s.geometry, s.multiScatter]);
}

export class IblComparison {
  readonly splitSumTarget = compareTarget('split-sum');
  readonly threeTarget = compareTarget('three', true);
  private readonly gtTargets = [compareTarget('ground-truth-a'), compareTarget('ground-truth-b')];
  private gtIndex = 0;
  private gtCount = 0;
  /** Time of a ground-truth sample per pixel (ms), from the last pass: sizes the next one. */
  private gtMsPerSample = 0;
  /** Time of the last error measure (ms): a frame keeps it free; and when it ended. */
  private measureMs = 0;
  private measuredAt = 0;
  /** three.js's image being drawn, for the material `key`. */
  private threeJob: { key: string; steps: Steps } | null = null;
  private keys = { splitSum: '', three: '', gt: '' };
  readonly images = {
    splitSum: new Float32Array(COMPARE_SIZE * COMPARE_SIZE * 4),
    three: new Float32Array(COMPARE_SIZE * COMPARE_SIZE * 4),
    groundTruth: new Float32Array(COMPARE_SIZE * COMPARE_SIZE * 4),
  };
  private threeScene: {
    scene: THREE.Scene;
    mesh: THREE.Mesh;
    material: THREE.MeshStandardMaterial;
    camera: THREE.PerspectiveCamera;
    sceneName: IblScene;
  } | null = null;
  state: ComparisonState = emptyState();
  /** Per-pixel max-channel errors of the last measure, reused (a frame's garbage is a later frame's pause). */
  private readonly pixelErrors = { ss: new Float32Array(COMPARE_SIZE * COMPARE_SIZE), three: new Float32Array(COMPARE_SIZE * COMPARE_SIZE) };

  /** The accumulation target holding the current ground-truth sums (divide by groundTruthSamples). */
  get groundTruthTarget(): THREE.WebGLRenderTarget {
    return this.gtTargets[this.gtIndex]!;
  }

  /**
   * Bring the images up to date with `s`, doing roughly `budgetMs` of work: the shared
   * precomputation first, then the split-sum image, three.js's PMREM and image, and ground-truth
   * passes, one of these at a time. Returns true while more work remains: the caller asks for
   * another frame.
   */
  update(renderer: THREE.WebGLRenderer, env: EnvironmentGpu, lut: DfgLut, s: IblSettings, budgetMs: number): boolean {
    const start = performance.now();
    const left = () => budgetMs - (performance.now() - start);
    // Infinity is the benchmark's blocking mode: no warm-ups, no fences (a fence cannot be polled
    // within one task), whole passes, as EnvironmentGpu.advance.
    const blocking = budgetMs === Infinity;
    // A program's first draw is compiling on the GPU: wait for it rather than block the page.
    if (!blocking && compileWait(renderer).pending) return true;
    const need = needFor(s);
    if (!env.advance(renderer, { ...need, pmrem: false }, budgetMs)) {
      this.state = { ...this.state, phase: 'precomputing' };
      return true;
    }
    const done = this.step(renderer, env, lut, s, left, blocking);
    // The errors after a new image at once; after a ground-truth pass as often as a picture
    // shows them (PRESENT_INTERVAL_MS), and after the last.
    const due = done === 'image' || this.gtCount >= s.groundTruthSamples || performance.now() - this.measuredAt >= PRESENT_INTERVAL_MS;
    if (done && due) {
      const t0 = performance.now();
      this.measure(env, s);
      this.measuredAt = performance.now();
      this.measureMs = this.measuredAt - t0;
    }
    return this.gtCount < s.groundTruthSamples || this.keys.three !== materialKey(s);
  }

  /** This frame's work on the images, the most needed first. Returns what changed: an image, a ground-truth pass, or nothing. */
  private step(
    renderer: THREE.WebGLRenderer,
    env: EnvironmentGpu,
    lut: DfgLut,
    s: IblSettings,
    left: () => number,
    blocking: boolean,
  ): 'image' | 'pass' | false {
    const ssKey = JSON.stringify([materialKey(s), s.irradiance, s.dominantDirection, s.prefilter, s.irradianceSamples]);
    if (ssKey !== this.keys.splitSum) {
      const draw = (r?: Rect) => this.drawSplitSum(renderer, env, lut, s, r);
      const { material } = iblProgram('iblShade', s.geometry);
      if (!blocking && startWarmUp(renderer, material, draw, () => compileFullscreen(renderer, material, { target: this.splitSumTarget }))) return false;
      draw();
      renderer.readRenderTargetPixels(this.splitSumTarget, 0, 0, COMPARE_SIZE, COMPARE_SIZE, this.images.splitSum);
      this.keys.splitSum = ssKey;
      if (materialKey(s) !== this.keys.gt || this.gtCount > s.groundTruthSamples) {
        this.resetGroundTruth(renderer);
        this.keys.gt = materialKey(s);
      }
      return 'image';
    }
    if (this.gtCount > s.groundTruthSamples) {
      // Fewer samples asked for than the sums hold: start again.
      this.resetGroundTruth(renderer);
      return 'image';
    }
    if (!env.pmremTexture()) {
      // three.js's PMREM, step by step (./pmremSteps.ts), before its image and the ground truth.
      env.advance(renderer, needFor(s), Math.max(0, left()));
      return false;
    }
    const threeKey = materialKey(s);
    if (threeKey !== this.keys.three) {
      if (this.threeJob?.key !== threeKey) this.threeJob = { key: threeKey, steps: this.threeImage(renderer, env, s, threeKey, blocking) };
      if (!runSteps(renderer, this.threeJob.steps, left())) return false;
      this.threeJob = null;
      return 'image';
    }
    if (this.gtCount >= s.groundTruthSamples || left() <= 0) return false;
    // What is left of the frame, less the error measure that follows a pass (a pass has at least one sample).
    const budget = left() - this.measureMs;
    const { material } = iblProgram('groundTruth', s.geometry);
    const to = { target: this.gtTargets[1 - this.gtIndex]! };
    if (
      !blocking &&
      startWarmUp(
        renderer,
        material,
        (r) => this.drawGroundTruth(renderer, env, s, 1, r),
        () => compileFullscreen(renderer, material, to),
      )
    )
      return false;
    this.groundTruthPass(renderer, env, s, budget);
    return 'pass';
  }

  /** three.js's image of `s`, a band of rows per step, then read back: its key is `key` once done. */
  private *threeImage(renderer: THREE.WebGLRenderer, env: EnvironmentGpu, s: IblSettings, key: string, blocking: boolean): Steps {
    this.prepareThree(env, s);
    const draw = (r?: Rect) => this.drawThree(renderer, r);
    // The warm-up pixel must be on the mesh (a pixel it does not cover runs no fragment shader): the centre.
    const centre = { x: COMPARE_SIZE / 2, y: COMPARE_SIZE / 2, width: 1, height: 1 };
    yield* warmUp(
      renderer,
      this.threeScene!.material,
      () => draw(centre),
      () => this.compileThree(renderer),
      blocking,
    );
    const band = (r: Rect): number => {
      const t0 = performance.now();
      draw(r);
      syncRead(renderer, this.threeTarget);
      return performance.now() - t0;
    };
    yield* drawInBands('three-image', COMPARE_SIZE, COMPARE_SIZE, 1, band, blocking);
    renderer.readRenderTargetPixels(this.threeTarget, 0, 0, COMPARE_SIZE, COMPARE_SIZE, this.images.three);
    this.keys.three = key;
  }

  /** Whether three.js's image is current (its PMREM is built last). */
  get threeReady(): boolean {
    return this.keys.three !== '';
  }

  /** The split-sum image (or the pixels of `scissor`, for a warm-up). */
  private drawSplitSum(renderer: THREE.WebGLRenderer, env: EnvironmentGpu, lut: DfgLut, s: IblSettings, scissor?: Rect): void {
    const { material, uniforms: u } = iblProgram('iblShade', s.geometry);
    setSceneUniforms(u, s.scene, COMPARE_SIZE, COMPARE_SIZE);
    setMaterialUniforms(u, s);
    u.uPrefiltered.value = env.prefilteredChain(s.prefilter)!.value;
    u.uIrradianceCube.value = env.irradianceCube(needFor(s).irradiance!)!.value;
    u.uIrradianceFromSH.value = s.irradiance === 'sh';
    u.uDominantDirection.value = s.dominantDirection;
    env.sh.forEach((c, k) => {
      u.uSH.value[k]!.set(c[0], c[1], c[2]);
    });
    u.uDfgLut.value = lut.texture;
    u.uDfgLutSize.value = lut.size;
    u.uDiffuseFresnel.value = diffuseFresnelTexture();
    drawFullscreen(renderer, material, { target: this.splitSumTarget, scissor });
  }

  /** The three.js scene of `s`: its mesh, material (with the PMREM) and camera. */
  private prepareThree(env: EnvironmentGpu, s: IblSettings): void {
    if (!this.threeScene || this.threeScene.sceneName !== s.scene) {
      this.threeScene?.material.dispose();
      const material = new THREE.MeshStandardMaterial();
      const mesh = new THREE.Mesh(sceneGeometry(s.scene), material);
      mesh.frustumCulled = false;
      const scene = new THREE.Scene();
      scene.add(mesh);
      this.threeScene = { scene, mesh, material, camera: threeCamera(s.scene), sceneName: s.scene };
    }
    const { material } = this.threeScene;
    material.color.setRGB(s.albedo[0], s.albedo[1], s.albedo[2], THREE.LinearSRGBColorSpace);
    material.metalness = s.metallic;
    material.roughness = s.roughness;
    const envMap = env.pmremTexture()!.value;
    if (material.envMap !== envMap) {
      material.envMap = envMap;
      material.needsUpdate = true;
    }
  }

  /** Have three.js compile and link the scene's program for its target, without drawing. */
  private compileThree(renderer: THREE.WebGLRenderer): void {
    const previous = renderer.getRenderTarget();
    renderer.setRenderTarget(this.threeTarget);
    renderer.compile(this.threeScene!.scene, this.threeScene!.camera);
    renderer.setRenderTarget(previous);
  }

  /** three.js's image, or the pixels of `scissor` (a band, a warm-up); prepareThree first. */
  private drawThree(renderer: THREE.WebGLRenderer, scissor?: Rect): void {
    const { scene, camera } = this.threeScene!;
    const t = this.threeTarget;
    const clear = renderer.getClearColor(new THREE.Color());
    const clearAlpha = renderer.getClearAlpha();
    const previous = renderer.getRenderTarget();
    renderer.setClearColor(0x000000, 0);
    if (scissor) t.scissor.set(scissor.x, scissor.y, scissor.width, scissor.height);
    t.scissorTest = scissor !== undefined;
    renderer.setRenderTarget(t);
    renderer.clear();
    renderer.render(scene, camera);
    t.scissorTest = false;
    renderer.setRenderTarget(previous);
    renderer.setClearColor(clear, clearAlpha);
  }

  private resetGroundTruth(renderer: THREE.WebGLRenderer): void {
    const clear = renderer.getClearColor(new THREE.Color());
    const clearAlpha = renderer.getClearAlpha();
    const previous = renderer.getRenderTarget();
    renderer.setClearColor(0x000000, 0);
    for (const t of this.gtTargets) {
      renderer.setRenderTarget(t);
      renderer.clear(true, false, false);
    }
    renderer.setRenderTarget(previous);
    renderer.setClearColor(clear, clearAlpha);
    this.gtCount = 0;
    this.images.groundTruth.fill(0);
  }

  /** `count` ground-truth samples per pixel added to the current sums, into the other target (or its `scissor` pixels). */
  private drawGroundTruth(renderer: THREE.WebGLRenderer, env: EnvironmentGpu, s: IblSettings, count: number, scissor?: Rect): THREE.WebGLRenderTarget {
    const { material, uniforms: u } = iblProgram('groundTruth', s.geometry);
    setSceneUniforms(u, s.scene, COMPARE_SIZE, COMPARE_SIZE);
    setMaterialUniforms(u, s);
    u.uEquirect.value = env.equirect;
    u.uMarginalCdf.value = env.marginal;
    u.uConditionalCdf.value = env.conditional;
    u.uEnvNorm.value = env.tables.norm;
    u.uSeed.value = GROUND_TRUTH_SEED;
    u.uPrevious.value = this.gtTargets[this.gtIndex]!.texture;
    u.uSampleStart.value = this.gtCount;
    u.uSampleCount.value = count;
    const to = this.gtTargets[1 - this.gtIndex]!;
    drawFullscreen(renderer, material, { target: to, scissor });
    return to;
  }

  /** A pass of as many samples per pixel as fit in `budgetMs` (at least one), read back. */
  private groundTruthPass(renderer: THREE.WebGLRenderer, env: EnvironmentGpu, s: IblSettings, budgetMs: number): void {
    const fit = this.gtMsPerSample > 0 ? Math.floor(budgetMs / this.gtMsPerSample) : 1;
    const count = Math.max(1, Math.min(MAX_SAMPLES_PER_PASS, fit, s.groundTruthSamples - this.gtCount));
    const t0 = performance.now();
    const to = this.drawGroundTruth(renderer, env, s, count);
    renderer.readRenderTargetPixels(to, 0, 0, COMPARE_SIZE, COMPARE_SIZE, this.images.groundTruth);
    this.gtMsPerSample = (performance.now() - t0) / count;
    this.gtIndex = 1 - this.gtIndex;
    this.gtCount += count;
  }

  /**
   * Pixels compared: the analytic surface is hit (split-sum alpha) and three.js's mesh covers it
   * (once its image exists), so both modes are measured on the same pixels.
   */
  mask(k: number): boolean {
    return this.images.splitSum[4 * k + 3]! >= 0.5 && (!this.threeReady || this.images.three[4 * k + 3]! >= 0.5);
  }

  /** Ground truth at pixel k (linear RGB). */
  groundTruthAt(k: number): Vec3 {
    const n = Math.max(1, this.gtCount);
    const g = this.images.groundTruth;
    return [g[4 * k]! / n, g[4 * k + 1]! / n, g[4 * k + 2]! / n];
  }

  private measure(env: EnvironmentGpu, s: IblSettings): void {
    const n = this.gtCount;
    const g = this.images.groundTruth;
    let pixels = 0;
    let meanSum = 0;
    let noiseSq = 0;
    const acc = { ss: { sq: 0, max: 0 }, three: { sq: 0, max: 0 } };
    const perPixel = this.pixelErrors;
    for (let k = 0; k < COMPARE_SIZE * COMPARE_SIZE; k++) {
      if (!this.mask(k) || n === 0) continue;
      pixels++;
      // groundTruthAt(k), without an array per pixel (25,600 of them a measure).
      const truth0 = g[4 * k]! / n;
      const truth1 = g[4 * k + 1]! / n;
      const truth2 = g[4 * k + 2]! / n;
      const meanY = luminance(truth0, truth1, truth2);
      meanSum += meanY;
      if (n > 1) {
        const variance = Math.max(0, g[4 * k + 3]! / n - meanY * meanY) * (n / (n - 1));
        noiseSq += variance / n;
      }
      let pixelS = 0;
      let pixelT = 0;
      for (let c = 0; c < 3; c++) {
        const truth = c === 0 ? truth0 : c === 1 ? truth1 : truth2;
        const dS = this.images.splitSum[4 * k + c]! - truth;
        const dT = this.images.three[4 * k + c]! - truth;
        acc.ss.sq += dS * dS;
        acc.three.sq += dT * dT;
        pixelS = Math.max(pixelS, Math.abs(dS));
        pixelT = Math.max(pixelT, Math.abs(dT));
      }
      acc.ss.max = Math.max(acc.ss.max, pixelS);
      acc.three.max = Math.max(acc.three.max, pixelT);
      perPixel.ss[pixels - 1] = pixelS;
      perPixel.three[pixels - 1] = pixelT;
    }
    const rmse = (sq: number) => (pixels ? Math.sqrt(sq / (3 * pixels)) : Number.NaN);
    const threeOk = this.threeReady;
    const irradianceMs = s.irradiance === 'sh' ? env.shMs : (env.irradianceCube(needFor(s).irradiance!)?.ms ?? Number.NaN);
    const prefilterMs = env.prefilteredChain(s.prefilter)?.ms ?? Number.NaN;
    const pmremMs = env.pmremTexture()?.ms ?? Number.NaN;
    this.state = {
      phase: n >= s.groundTruthSamples && threeOk ? 'converged' : 'converging',
      groundTruthSamples: n,
      groundTruthTarget: s.groundTruthSamples,
      groundTruthNoise: pixels ? Math.sqrt(noiseSq / pixels) : Number.NaN,
      groundTruthMean: pixels ? meanSum / pixels : Number.NaN,
      pixels,
      heatMax: Math.max(percentile(perPixel.ss.subarray(0, pixels), 0.995), threeOk ? percentile(perPixel.three.subarray(0, pixels), 0.995) : 0),
      modes: [
        {
          name: 'split-sum',
          rmse: rmse(acc.ss.sq),
          maxAbsError: pixels ? acc.ss.max : Number.NaN,
          precomputeMs: env.environmentMs + prefilterMs + irradianceMs,
        },
        {
          name: 'three-pmrem',
          rmse: threeOk ? rmse(acc.three.sq) : Number.NaN,
          maxAbsError: threeOk && pixels ? acc.three.max : Number.NaN,
          precomputeMs: pmremMs,
        },
      ],
      timings: {
        environment: env.environmentMs,
        prefilter: prefilterMs,
        irradiance: env.irradianceCube(needFor(s).irradiance!)?.ms ?? Number.NaN,
        sh: env.shMs,
        pmrem: pmremMs,
      },
    };
  }

  dispose(): void {
    this.splitSumTarget.dispose();
    this.threeTarget.dispose();
    for (const t of this.gtTargets) t.dispose();
    this.threeScene?.material.dispose();
  }
}

/** The q-quantile of `values` (sorted in place). */
function percentile(values: Float32Array, q: number): number {
  if (!values.length) return 0;
  const sorted = values.sort();
  return sorted[Math.min(sorted.length - 1, Math.floor(q * sorted.length))]!;
}

function emptyState(): ComparisonState {
  return {
    phase: 'precomputing',
    groundTruthSamples: 0,
    groundTruthTarget: 0,
    groundTruthNoise: Number.NaN,
    groundTruthMean: Number.NaN,
    pixels: 0,
    modes: [],
    heatMax: 0,
    timings: { environment: NaN, prefilter: NaN, irradiance: NaN, sh: NaN, pmrem: NaN },
  };
}

/** The material uniforms iblShade.frag and groundTruth.frag share. */
function setMaterialUniforms(u: Uniforms<typeof IBL_MATERIAL_UNIFORMS>, s: IblSettings): void {
  u.uAlbedo.value.set(s.albedo[0], s.albedo[1], s.albedo[2]);
  u.uMetallic.value = s.metallic;
  u.uRoughness.value = s.roughness;
  u.uMultiScatter.value = s.multiScatter;
  u.uIblEnergyTable.value = getEnergyTexture(s.geometry);
  // 1 - E_avg from the same table the texture holds (src/brdf energy.ts): a per-draw constant.
  u.uEnergyLossAvg.value = lookupEnergyLost(energyTable(s.geometry), Math.min(1, Math.max(0, s.roughness)));
}
