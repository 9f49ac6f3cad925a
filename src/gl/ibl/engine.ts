/**
 * The DOM-free core of one <pbr-ibl>: from its parameters to the shared precomputation
 * (pipeline.ts, once per page and environment), its own three images and their errors
 * (comparison.ts), and what the element should redraw. The element calls `update` at the start
 * of each of its views' draws (the work runs once per frame, whichever view comes first) and
 * redraws what `onChange` names.
 */
import type * as THREE from 'three';
import type { Vec3 } from '../../brdf/index';
import { hexToLinear } from '../../color/srgb';
import { IblComparison, type ComparisonState, type IblSettings } from './comparison';
import { environmentInfo, loadEnvironment, type EnvironmentId } from './environments';
import type { EquirectImage } from './equirect';
import { getLut, type DfgLut } from './lut';
import type { IblParams } from '../../state/ibl';
import { environmentGpu, resetEnvironments, type EnvironmentGpu } from './pipeline';
import { resetLuts } from './lut';
import { readDfgLut } from '../lut/dfgLut';

/** Work per frame before the page gets control back (precomputation stages, ground-truth passes). */
export const FRAME_WORK_MS = 60;

export type EngineStatus = 'loading' | 'error' | 'precomputing' | 'converging' | 'converged';

/** What changed, for the element to redraw: the comparison images, or every view. */
export type ChangeScope = 'comparison' | 'all';

export function settingsFromParams(p: IblParams): IblSettings {
  return {
    environment: p.environment,
    scene: p.scene,
    albedo: hexToLinear(p.albedo),
    metallic: p.metallic,
    roughness: p.roughness,
    geometry: p.geometry,
    multiScatter: p.multiScatter,
    irradiance: p.irradiance,
    dominantDirection: p.dominantDirection,
    prefilter: { strategy: p.strategy, fis: p.fis, samples: p.prefilterSamples },
    irradianceSamples: p.irradianceSamples,
    groundTruthSamples: p.groundTruthSamples,
  };
}

export class IblEngine {
  status: EngineStatus = 'loading';
  error: string | null = null;
  image: EquirectImage | null = null;
  env: EnvironmentGpu | null = null;
  lut: DfgLut | null = null;
  /** The LUT's node values (scale, bias), read back once for the hover read-out. */
  lutNodes: Float32Array | null = null;
  private comparison = new IblComparison();
  private settings: IblSettings;
  private loadingId: EnvironmentId | null = null;
  private updatedThisTask = false;
  private lastState = '';

  constructor(
    params: IblParams,
    private readonly onChange: (scope: ChangeScope) => void,
  ) {
    this.settings = settingsFromParams(params);
    this.load(this.settings.environment);
  }

  get state(): ComparisonState {
    return this.comparison.state;
  }

  get images(): IblComparison['images'] {
    return this.comparison.images;
  }

  get targets(): { splitSum: THREE.WebGLRenderTarget; three: THREE.WebGLRenderTarget; groundTruth: THREE.WebGLRenderTarget; threeReady: boolean } {
    const c = this.comparison;
    return { splitSum: c.splitSumTarget, three: c.threeTarget, groundTruth: c.groundTruthTarget, threeReady: c.threeReady };
  }

  groundTruthAt(k: number): Vec3 {
    return this.comparison.groundTruthAt(k);
  }

  mask(k: number): boolean {
    return this.comparison.mask(k);
  }

  get current(): IblSettings {
    return this.settings;
  }

  setParams(p: IblParams): void {
    const next = settingsFromParams(p);
    const envChanged = next.environment !== this.settings.environment;
    this.settings = next;
    if (envChanged) {
      this.env = null;
      this.image = null;
      this.load(next.environment);
    }
    this.onChange(envChanged ? 'all' : 'comparison');
  }

  private load(id: EnvironmentId): void {
    this.status = 'loading';
    this.error = null;
    this.loadingId = id;
    loadEnvironment(id).then(
      (image) => {
        if (this.loadingId !== id) return;
        this.image = image;
        this.status = 'precomputing';
        this.onChange('all');
      },
      (e: unknown) => {
        if (this.loadingId !== id) return;
        this.status = 'error';
        this.error = `Could not load ${environmentInfo(id).label}: ${e instanceof Error ? e.message : String(e)}`;
        console.error(`[pbr] ${this.error}`);
        this.onChange('all');
      },
    );
  }

  /**
   * Do this frame's work (once per task, whichever view calls first). Asks for another frame
   * through onChange while work remains.
   */
  update(renderer: THREE.WebGLRenderer): void {
    if (this.updatedThisTask || !this.image || this.status === 'error') return;
    this.updatedThisTask = true;
    queueMicrotask(() => (this.updatedThisTask = false));
    const s = this.settings;
    const firstFrame = this.env === null;
    this.env ??= environmentGpu(s.environment, this.image);
    if (!this.lut || this.lut.texture !== getLut(renderer, s.geometry).texture) {
      this.lut = getLut(renderer, s.geometry);
      this.lutNodes = readDfgLut(renderer, s.geometry);
    }
    const wasReady = this.status === 'converging' || this.status === 'converged';
    let more: boolean;
    try {
      more = this.comparison.update(renderer, this.env, this.lut, s, FRAME_WORK_MS);
    } catch (e) {
      this.status = 'error';
      this.error = `The IBL pipeline failed: ${e instanceof Error ? e.message : String(e)}`;
      console.error(`[pbr] ${this.error}`, e);
      this.onChange('all');
      return;
    }
    const state = this.comparison.state;
    this.status = state.phase === 'precomputing' ? 'precomputing' : state.phase;
    const fingerprint = JSON.stringify(state);
    const changed = fingerprint !== this.lastState;
    this.lastState = fingerprint;
    const nowReady = this.status !== 'precomputing';
    if (firstFrame || (nowReady && !wasReady)) this.onChange('all');
    else if (changed || more) this.onChange('comparison');
  }

  /** After a lost context came back: every GPU result is gone; start again. */
  contextRestored(): void {
    resetEnvironments();
    resetLuts();
    this.comparison.dispose();
    this.comparison = new IblComparison();
    this.env = null;
    this.lut = null;
    this.lastState = '';
    if (this.image) this.status = 'precomputing';
    this.onChange('all');
  }

  dispose(): void {
    this.comparison.dispose();
    this.loadingId = null;
  }
}
