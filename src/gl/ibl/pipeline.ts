/**
 * The precomputation of one environment, shared by every <pbr-ibl> on the page that uses it:
 *   equirect (float texture, sampling tables)      -> the ground truth reads these directly
 *   -> environment cube, ENV_CUBE_SIZE, with a solid-angle-weighted mip chain (the FIS source)
 *   -> SH9 irradiance (CPU, float64)  |  cosine-convolved irradiance cube (GPU)
 *   -> specular prefiltered chain, PREFILTER_LEVELS mips, per (strategy, FIS, samples)
 *   -> three.js PMREMGenerator.fromEquirectangular on the same image (the peer)
 * Work is done in stages, each a generator of steps (a band of rows of one face, or a program's
 * warm-up: src/gl/core/gpuSteps.ts), `advance` doing what fits in a time budget and reporting
 * whether what was asked for is ready, so a page stays responsive while SwiftShader filters. Each
 * band is timed to a read-back of what it wrote (syncRead), a stage's time is the sum of its
 * bands'; a result is computed once per page and settings and then only read. The SH9 sums and
 * the sampling tables come made from the environments' worker (./prepared.ts).
 */
import * as THREE from 'three';
import type { Vec3 } from '../../brdf/index';
import { compileFullscreen, drawFullscreen } from '../core/fullscreenPass';
import { floatCubeTarget, floatDataTexture } from '../core/targets';
import { compileWait, drawInBands, syncRead, timeForAnother, warmUp, type Rect, type Steps } from '../core/gpuSteps';
import { CUBE_SUPERSAMPLE, ENV_CUBE_SIZE, IRRADIANCE_CUBE_SIZE, PREFILTER_LEVELS, levelRoughness, prefilterSamplesAt } from './constants';
import type { EquirectImage, SamplingTables } from './equirect';
import type { EnvironmentId } from './environments';
import { iblProgram } from './programs';
import { prepareImage, type PreparedEnvironment } from './prepared';
import { markStage } from '../core/userTiming';
import { pmremInSteps } from './pmremSteps';

/** Levels of the environment cube: ENV_CUBE_SIZE down to 1 x 1. */
export const ENV_CUBE_LEVELS = Math.log2(ENV_CUBE_SIZE) + 1;

export type PrefilterStrategy = 'ndf' | 'vndf';

export interface PrefilterSettings {
  strategy: PrefilterStrategy;
  /** Filtered importance sampling (Krivanek and Colbert 2008) on or off. */
  fis: boolean;
  /** GGX samples per texel of mip 1 (see prefilterSamplesAt; mip 0 is the mirror: one sample). */
  samples: number;
}

export interface IrradianceSettings {
  samples: number;
  fis: boolean;
}

export interface Need {
  prefilter: PrefilterSettings;
  /** Cosine-convolved irradiance (null: SH only, which is always there). */
  irradiance: IrradianceSettings | null;
  pmrem: boolean;
}

export interface Timed<T> {
  value: T;
  ms: number;
}

export function prefilterKey(s: PrefilterSettings): string {
  return `${s.strategy}/${s.fis ? 'fis' : 'nofis'}/${s.samples}`;
}
export function irradianceKey(s: IrradianceSettings): string {
  return `${s.fis ? 'fis' : 'nofis'}/${s.samples}`;
}

/** How often each precomputation ran on this page (shared work runs once per environment and settings). */
export const pipelineStats = { environments: 0, prefilteredChains: 0, irradianceCubes: 0, pmrems: 0 };

interface PrefilterJob {
  target: THREE.WebGLCubeRenderTarget;
  levelsDone: number;
  ms: number;
}

export class EnvironmentGpu {
  readonly tables: SamplingTables;
  /** Irradiance SH coefficients E_lm = A_l L_lm (src/gl/ibl/sh9.ts). */
  readonly sh: Vec3[];
  readonly shMs: number;
  /** RGBA32F, nearest: what the ground truth and the cube conversion read. */
  readonly equirect: THREE.DataTexture;
  /** The same data, bilinear, mapped as an equirect: what three.js's PMREMGenerator reads. */
  readonly equirectForThree: THREE.DataTexture;
  readonly marginal: THREE.DataTexture;
  readonly conditional: THREE.DataTexture;
  private base: THREE.WebGLCubeRenderTarget | null = null;
  private baseMs = 0;
  private readonly prefiltered = new Map<string, PrefilterJob>();
  private readonly irradiance = new Map<string, Timed<THREE.WebGLCubeRenderTarget>>();
  private pmrem: Timed<THREE.WebGLRenderTarget> | null = null;
  /** The stage being drawn, step by step (src/gl/core/gpuSteps.ts). */
  private task: Steps | null = null;
  private disposed = false;

  /** `prepared`: the image's sums made elsewhere (a worker, ./prepared.ts); without it they are made here. */
  constructor(
    readonly id: EnvironmentId,
    readonly image: EquirectImage,
    prepared?: Pick<PreparedEnvironment, 'sh' | 'shMs' | 'tables'>,
  ) {
    const t0 = performance.now();
    const made = prepared ?? prepareImage(image, 'main');
    this.sh = made.sh;
    this.shMs = made.shMs;
    this.tables = made.tables;
    const { width: W, height: H } = image;
    this.equirect = floatDataTexture(image.data, W, H, THREE.RGBAFormat, { name: `ibl/${id}/equirect` });
    this.equirectForThree = floatDataTexture(image.data, W, H, THREE.RGBAFormat, { name: `ibl/${id}/equirect-three`, filter: 'linear' });
    this.equirectForThree.mapping = THREE.EquirectangularReflectionMapping;
    this.marginal = floatDataTexture(this.tables.marginal, H, 1, THREE.RedFormat, { name: `ibl/${id}/marginal-cdf` });
    this.conditional = floatDataTexture(this.tables.conditional, W, H, THREE.RedFormat, { name: `ibl/${id}/conditional-cdf` });
    markStage(`ibl/${id} textures${prepared ? '' : ', SH9 and sampling tables'}`, t0);
  }

  get environmentCube(): THREE.CubeTexture | null {
    return this.base?.texture ?? null;
  }

  prefilteredChain(s: PrefilterSettings): Timed<THREE.CubeTexture> | null {
    const job = this.prefiltered.get(prefilterKey(s));
    return job && job.levelsDone === PREFILTER_LEVELS ? { value: job.target.texture, ms: job.ms } : null;
  }

  irradianceCube(s: IrradianceSettings): Timed<THREE.CubeTexture> | null {
    const r = this.irradiance.get(irradianceKey(s));
    return r ? { value: r.value.texture, ms: r.ms } : null;
  }

  pmremTexture(): Timed<THREE.Texture> | null {
    return this.pmrem ? { value: this.pmrem.value.texture, ms: this.pmrem.ms } : null;
  }

  /** Time of the environment cube (conversion and box mips). */
  get environmentMs(): number {
    return this.base ? this.baseMs : Number.NaN;
  }

  isReady(need: Need): boolean {
    return (
      this.base !== null &&
      this.prefilteredChain(need.prefilter) !== null &&
      (need.irradiance === null || this.irradianceCube(need.irradiance) !== null) &&
      (!need.pmrem || this.pmrem !== null)
    );
  }

  /**
   * Do the next steps needed for `need`, until they are done or `budgetMs` has passed (at least
   * one step runs, unless a compile is pending on the GPU). Returns true when everything asked
   * for is ready. `budgetMs = Infinity` is the benchmark's blocking mode: whole passes, no
   * warm-up fences, every stage timed from its draws to its read-back.
   */
  advance(renderer: THREE.WebGLRenderer, need: Need, budgetMs: number): boolean {
    if (this.disposed) throw new Error(`environment ${this.id} was disposed`);
    const blocking = budgetMs === Infinity;
    const start = performance.now();
    while (!this.isReady(need)) {
      if (!blocking && compileWait(renderer).pending) break;
      this.task ??= this.nextTask(renderer, need, blocking);
      const r = this.task.next();
      if (r.done) this.task = null;
      // 'wait': a program is linking or compiling; the next frame goes on.
      else if (r.value === 'wait') break;
      if (!timeForAnother(start, budgetMs)) break;
    }
    return this.isReady(need);
  }

  /** The stage that comes next for `need` (one at a time: a stage runs to its end). */
  private nextTask(renderer: THREE.WebGLRenderer, need: Need, blocking: boolean): Steps {
    if (!this.base) return this.buildBase(renderer, blocking);
    const key = prefilterKey(need.prefilter);
    let job = this.prefiltered.get(key);
    if (!job) {
      job = { target: floatCubeTarget(ENV_CUBE_SIZE, { name: `ibl/${this.id}/prefiltered/${key}`, levels: PREFILTER_LEVELS }), levelsDone: 0, ms: 0 };
      this.prefiltered.set(key, job);
    }
    if (job.levelsDone < PREFILTER_LEVELS) return this.prefilterLevel(renderer, job, need.prefilter, blocking);
    if (need.irradiance && !this.irradiance.has(irradianceKey(need.irradiance))) return this.buildIrradiance(renderer, need.irradiance, blocking);
    return this.buildPmrem(renderer, blocking);
  }

  /** Equirect -> cube (level 0 of a scratch cube), then every level of the FIS source from it. */
  private *buildBase(renderer: THREE.WebGLRenderer, blocking: boolean): Steps {
    const level0 = floatCubeTarget(ENV_CUBE_SIZE, { name: `ibl/${this.id}/environment-level0` });
    const target = floatCubeTarget(ENV_CUBE_SIZE, { name: `ibl/${this.id}/environment`, levels: ENV_CUBE_LEVELS });
    const convert = iblProgram('equirectToCube', 'schlick-ggx');
    const down = iblProgram('downsample', 'schlick-ggx');
    convert.uniforms.uEquirect.value = this.equirect;
    convert.uniforms.uSize.value = ENV_CUBE_SIZE;
    down.uniforms.uSource.value = level0.texture;
    down.uniforms.uSourceSize.value = ENV_CUBE_SIZE;
    const convertFace = (face: number, scissor?: Rect) => {
      convert.uniforms.uFace.value = face;
      drawFullscreen(renderer, convert.material, { target: level0, face, scissor });
    };
    const downFace = (level: number, face: number, scissor?: Rect) => {
      const size = ENV_CUBE_SIZE >> level;
      down.uniforms.uFactor.value = 1 << level;
      down.uniforms.uFace.value = face;
      drawFullscreen(renderer, down.material, { target, face, level, size: [size, size], scissor });
    };
    yield* warmUp(
      renderer,
      convert.material,
      (r) => convertFace(0, r),
      () => compileFullscreen(renderer, convert.material, { target: level0 }),
      blocking,
    );
    let ms = 0;
    for (let face = 0; face < 6; face++) {
      ms += yield* drawInBands(
        'equirect-to-cube',
        ENV_CUBE_SIZE,
        ENV_CUBE_SIZE,
        CUBE_SUPERSAMPLE ** 2,
        (r) => timedDraw(renderer, level0, face, () => convertFace(face, r)),
        blocking,
      );
    }
    yield* warmUp(
      renderer,
      down.material,
      (r) => downFace(0, 0, r),
      () => compileFullscreen(renderer, down.material, { target }),
      blocking,
    );
    for (let level = 0; level < ENV_CUBE_LEVELS; level++) {
      const size = ENV_CUBE_SIZE >> level;
      for (let face = 0; face < 6; face++) {
        // Each texel of level m averages 4^m texels of level 0: the same work per level.
        ms += yield* drawInBands('downsample', size, size, 4 ** level, (r) => timedDraw(renderer, target, face, () => downFace(level, face, r)), blocking);
      }
    }
    this.baseMs = ms;
    pipelineStats.environments++;
    level0.dispose();
    this.base = target;
  }

  private *prefilterLevel(renderer: THREE.WebGLRenderer, job: PrefilterJob, s: PrefilterSettings, blocking: boolean): Steps {
    const { material, uniforms: u } = iblProgram('prefilter', 'schlick-ggx');
    const level = job.levelsDone;
    const size = Math.max(1, ENV_CUBE_SIZE >> level);
    const samples = prefilterSamplesAt(level, s.samples);
    const setUniforms = (face: number) => {
      u.uEnvironment.value = this.base!.texture;
      u.uSize.value = size;
      u.uRoughness.value = levelRoughness(level);
      // Level 0 is the mirror (r = 0): one sample along R reads the environment itself.
      u.uSamples.value = samples;
      u.uVndf.value = s.strategy === 'vndf';
      u.uFis.value = s.fis && level > 0;
      u.uFace.value = face;
    };
    const drawFace = (face: number, scissor?: Rect) => {
      setUniforms(face);
      drawFullscreen(renderer, material, { target: job.target, face, level, size: [size, size], scissor });
    };
    yield* warmUp(
      renderer,
      material,
      (r) => drawFace(0, r),
      () => compileFullscreen(renderer, material, { target: job.target }),
      blocking,
    );
    const t0 = performance.now();
    for (let face = 0; face < 6; face++) {
      job.ms += yield* drawInBands('prefilter', size, size, samples, (r) => timedDraw(renderer, job.target, face, () => drawFace(face, r)), blocking);
    }
    markStage(`ibl/${this.id} prefilter level ${level}`, t0);
    job.levelsDone++;
    if (job.levelsDone === PREFILTER_LEVELS) pipelineStats.prefilteredChains++;
  }

  private *buildIrradiance(renderer: THREE.WebGLRenderer, s: IrradianceSettings, blocking: boolean): Steps {
    const target = floatCubeTarget(IRRADIANCE_CUBE_SIZE, { name: `ibl/${this.id}/irradiance/${irradianceKey(s)}` });
    const { material, uniforms: u } = iblProgram('irradiance', 'schlick-ggx');
    const drawFace = (face: number, scissor?: Rect) => {
      u.uEnvironment.value = this.base!.texture;
      u.uSize.value = IRRADIANCE_CUBE_SIZE;
      u.uSamples.value = s.samples;
      u.uFis.value = s.fis;
      u.uFace.value = face;
      drawFullscreen(renderer, material, { target, face, scissor });
    };
    yield* warmUp(
      renderer,
      material,
      (r) => drawFace(0, r),
      () => compileFullscreen(renderer, material, { target }),
      blocking,
    );
    let ms = 0;
    for (let face = 0; face < 6; face++) {
      ms += yield* drawInBands(
        'irradiance',
        IRRADIANCE_CUBE_SIZE,
        IRRADIANCE_CUBE_SIZE,
        s.samples,
        (r) => timedDraw(renderer, target, face, () => drawFace(face, r)),
        blocking,
      );
    }
    pipelineStats.irradianceCubes++;
    this.irradiance.set(irradianceKey(s), { value: target, ms });
  }

  /** three.js's PMREM of the same image, drawn in steps (./pmremSteps.ts). */
  private *buildPmrem(renderer: THREE.WebGLRenderer, blocking: boolean): Steps {
    const t0 = performance.now();
    const result = yield* pmremInSteps(renderer, pmremGenerator(renderer), this.equirectForThree, blocking);
    pipelineStats.pmrems++;
    markStage(`ibl/${this.id} three.js PMREM`, t0);
    this.pmrem = { value: result.target, ms: result.ms };
  }

  dispose(): void {
    this.disposed = true;
    this.base?.dispose();
    for (const j of this.prefiltered.values()) j.target.dispose();
    for (const r of this.irradiance.values()) r.value.dispose();
    this.pmrem?.value.dispose();
    this.equirect.dispose();
    this.equirectForThree.dispose();
    this.marginal.dispose();
    this.conditional.dispose();
  }
}

/** Draw one band and wait for it (a read-back of the face it wrote): its GPU time in ms. */
function timedDraw(renderer: THREE.WebGLRenderer, target: THREE.WebGLCubeRenderTarget, face: number, draw: () => void): number {
  const t0 = performance.now();
  draw();
  syncRead(renderer, target, face);
  return performance.now() - t0;
}

let generator: { renderer: THREE.WebGLRenderer; pmrem: THREE.PMREMGenerator } | null = null;

/** One PMREMGenerator per renderer (it compiles its blur programs once). */
function pmremGenerator(renderer: THREE.WebGLRenderer): THREE.PMREMGenerator {
  if (!generator || generator.renderer !== renderer) generator = { renderer, pmrem: new THREE.PMREMGenerator(renderer) };
  return generator.pmrem;
}

const environments = new Map<EnvironmentId, EnvironmentGpu>();

/** The page's precomputation of an environment (created on first use). */
export function environmentGpu(id: EnvironmentId, prepared: PreparedEnvironment): EnvironmentGpu {
  let env = environments.get(id);
  if (!env) {
    env = new EnvironmentGpu(id, prepared.image, prepared);
    environments.set(id, env);
  }
  return env;
}

/** Drop every precomputed environment: after a context loss (their GPU contents are gone), or when no <pbr-ibl> is left. */
export function resetEnvironments(): void {
  for (const e of environments.values()) e.dispose();
  environments.clear();
  generator?.pmrem.dispose();
  generator = null;
}
