/**
 * The precomputation of one environment, shared by every <pbr-ibl> on the page that uses it:
 *   equirect (float texture, sampling tables)      -> the ground truth reads these directly
 *   -> environment cube, ENV_CUBE_SIZE, with a solid-angle-weighted mip chain (the FIS source)
 *   -> SH9 irradiance (CPU, float64)  |  cosine-convolved irradiance cube (GPU)
 *   -> specular prefiltered chain, PREFILTER_LEVELS mips, per (strategy, FIS, samples)
 *   -> three.js PMREMGenerator.fromEquirectangular on the same image (the peer)
 * Work is done in stages, `advance` doing what fits in a time budget and reporting whether what
 * was asked for is ready, so a page stays responsive while SwiftShader filters. Each stage is
 * timed to a read-back of what it wrote (src/gl/ibl/timing.ts); a result is computed once per
 * page and settings and then only read.
 */
import * as THREE from 'three';
import type { Vec3 } from '../../brdf/index';
import { drawFullscreen } from '../core/fullscreenPass';
import { floatCubeTarget, floatDataTexture } from '../core/targets';
import { ENV_CUBE_SIZE, IRRADIANCE_CUBE_SIZE, PREFILTER_LEVELS, levelRoughness, prefilterSamplesAt } from './constants';
import { buildSamplingTables, type EquirectImage, type SamplingTables } from './equirect';
import type { EnvironmentId } from './environments';
import { iblProgram } from './programs';
import { irradianceCoefficients, projectSH9 } from './sh9';
import { syncRead } from './timing';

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
  private disposed = false;

  constructor(
    readonly id: EnvironmentId,
    readonly image: EquirectImage,
  ) {
    const t0 = performance.now();
    this.sh = irradianceCoefficients(projectSH9(image));
    this.shMs = performance.now() - t0;
    this.tables = buildSamplingTables(image);
    const { width: W, height: H } = image;
    this.equirect = floatDataTexture(image.data, W, H, THREE.RGBAFormat, { name: `ibl/${id}/equirect` });
    this.equirectForThree = floatDataTexture(image.data, W, H, THREE.RGBAFormat, { name: `ibl/${id}/equirect-three`, filter: 'linear' });
    this.equirectForThree.mapping = THREE.EquirectangularReflectionMapping;
    this.marginal = floatDataTexture(this.tables.marginal, H, 1, THREE.RedFormat, { name: `ibl/${id}/marginal-cdf` });
    this.conditional = floatDataTexture(this.tables.conditional, W, H, THREE.RedFormat, { name: `ibl/${id}/conditional-cdf` });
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
   * Do the next stages needed for `need`, until they are done or `budgetMs` has passed (at least
   * one stage runs). Returns true when everything asked for is ready.
   */
  advance(renderer: THREE.WebGLRenderer, need: Need, budgetMs: number): boolean {
    if (this.disposed) throw new Error(`environment ${this.id} was disposed`);
    const start = performance.now();
    while (!this.isReady(need)) {
      this.nextStage(renderer, need);
      if (performance.now() - start > budgetMs) break;
    }
    return this.isReady(need);
  }

  private nextStage(renderer: THREE.WebGLRenderer, need: Need): void {
    if (!this.base) {
      this.buildBase(renderer);
      return;
    }
    const key = prefilterKey(need.prefilter);
    let job = this.prefiltered.get(key);
    if (!job) {
      job = { target: floatCubeTarget(ENV_CUBE_SIZE, { name: `ibl/${this.id}/prefiltered/${key}`, levels: PREFILTER_LEVELS }), levelsDone: 0, ms: 0 };
      this.prefiltered.set(key, job);
    }
    if (job.levelsDone < PREFILTER_LEVELS) {
      job.ms += this.prefilterLevel(renderer, job.target, job.levelsDone, need.prefilter);
      job.levelsDone++;
      if (job.levelsDone === PREFILTER_LEVELS) pipelineStats.prefilteredChains++;
      return;
    }
    if (need.irradiance && !this.irradiance.has(irradianceKey(need.irradiance))) {
      this.irradiance.set(irradianceKey(need.irradiance), this.buildIrradiance(renderer, need.irradiance));
      return;
    }
    if (need.pmrem && !this.pmrem) this.pmrem = this.buildPmrem(renderer);
  }

  /** Equirect -> cube (level 0 of a scratch cube), then every level of the FIS source from it. */
  private buildBase(renderer: THREE.WebGLRenderer): void {
    const level0 = floatCubeTarget(ENV_CUBE_SIZE, { name: `ibl/${this.id}/environment-level0` });
    const target = floatCubeTarget(ENV_CUBE_SIZE, { name: `ibl/${this.id}/environment`, levels: ENV_CUBE_LEVELS });
    const convert = iblProgram('equirectToCube', 'schlick-ggx');
    const down = iblProgram('downsample', 'schlick-ggx');
    const t0 = performance.now();
    convert.uniforms.uEquirect.value = this.equirect;
    convert.uniforms.uSize.value = ENV_CUBE_SIZE;
    for (let face = 0; face < 6; face++) {
      convert.uniforms.uFace.value = face;
      drawFullscreen(renderer, convert.material, { target: level0, face });
    }
    down.uniforms.uSource.value = level0.texture;
    down.uniforms.uSourceSize.value = ENV_CUBE_SIZE;
    for (let level = 0; level < ENV_CUBE_LEVELS; level++) {
      const size = ENV_CUBE_SIZE >> level;
      down.uniforms.uFactor.value = 1 << level;
      for (let face = 0; face < 6; face++) {
        down.uniforms.uFace.value = face;
        drawFullscreen(renderer, down.material, { target, face, level, size: [size, size] });
      }
    }
    syncRead(renderer, target, 0);
    this.baseMs = performance.now() - t0;
    pipelineStats.environments++;
    level0.dispose();
    this.base = target;
  }

  private prefilterLevel(renderer: THREE.WebGLRenderer, target: THREE.WebGLCubeRenderTarget, level: number, s: PrefilterSettings): number {
    const { material, uniforms: u } = iblProgram('prefilter', 'schlick-ggx');
    const size = Math.max(1, ENV_CUBE_SIZE >> level);
    u.uEnvironment.value = this.base!.texture;
    u.uSize.value = size;
    u.uRoughness.value = levelRoughness(level);
    // Level 0 is the mirror (r = 0): one sample along R reads the environment itself.
    u.uSamples.value = prefilterSamplesAt(level, s.samples);
    u.uVndf.value = s.strategy === 'vndf';
    u.uFis.value = s.fis && level > 0;
    const t0 = performance.now();
    for (let face = 0; face < 6; face++) {
      u.uFace.value = face;
      drawFullscreen(renderer, material, { target, face, level, size: [size, size] });
    }
    // three.js reads level 0 of a custom chain; any read waits for every draw issued before it.
    syncRead(renderer, target, 0);
    return performance.now() - t0;
  }

  private buildIrradiance(renderer: THREE.WebGLRenderer, s: IrradianceSettings): Timed<THREE.WebGLCubeRenderTarget> {
    const target = floatCubeTarget(IRRADIANCE_CUBE_SIZE, { name: `ibl/${this.id}/irradiance/${irradianceKey(s)}` });
    const { material, uniforms: u } = iblProgram('irradiance', 'schlick-ggx');
    u.uEnvironment.value = this.base!.texture;
    u.uSize.value = IRRADIANCE_CUBE_SIZE;
    u.uSamples.value = s.samples;
    u.uFis.value = s.fis;
    const t0 = performance.now();
    for (let face = 0; face < 6; face++) {
      u.uFace.value = face;
      drawFullscreen(renderer, material, { target, face });
    }
    syncRead(renderer, target, 0);
    pipelineStats.irradianceCubes++;
    return { value: target, ms: performance.now() - t0 };
  }

  private buildPmrem(renderer: THREE.WebGLRenderer): Timed<THREE.WebGLRenderTarget> {
    const generator = pmremGenerator(renderer);
    const t0 = performance.now();
    const target = generator.fromEquirectangular(this.equirectForThree);
    syncRead(renderer, target);
    pipelineStats.pmrems++;
    return { value: target, ms: performance.now() - t0 };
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

let generator: { renderer: THREE.WebGLRenderer; pmrem: THREE.PMREMGenerator } | null = null;

/** One PMREMGenerator per renderer (it compiles its blur programs once). */
function pmremGenerator(renderer: THREE.WebGLRenderer): THREE.PMREMGenerator {
  if (!generator || generator.renderer !== renderer) generator = { renderer, pmrem: new THREE.PMREMGenerator(renderer) };
  return generator.pmrem;
}

const environments = new Map<EnvironmentId, EnvironmentGpu>();

/** The page's precomputation of an environment (created on first use). */
export function environmentGpu(id: EnvironmentId, image: EquirectImage): EnvironmentGpu {
  let env = environments.get(id);
  if (!env) {
    env = new EnvironmentGpu(id, image);
    environments.set(id, env);
  }
  return env;
}

/** Drop every precomputed environment (after a context loss their GPU contents are gone). */
export function resetEnvironments(): void {
  for (const e of environments.values()) e.dispose();
  environments.clear();
  generator = null;
}
