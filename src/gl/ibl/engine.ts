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
import { environmentInfo, type EnvironmentId } from './environments';
import { prepareEnvironment, type PreparedEnvironment } from './prepared';
import type { EquirectImage } from './equirect';
import { getLut, type DfgLut } from './lut';
import type { IblParams } from '../../state/ibl';
import { environmentGpu, resetEnvironments, type EnvironmentGpu } from './pipeline';
import { resetLuts } from './lut';
import { dfgLutSteps, readDfgLut } from '../lut/dfgLut';
import { prelink, runSteps, type Steps } from '../core/gpuSteps';
import { compileFullscreen } from '../core/fullscreenPass';
import { DISPLAY_MODES } from './constants';
import { displayProgram, iblProgram } from './programs';

/**
 * Work per frame before the page gets control back (precomputation steps, ground-truth passes).
 * A frame that does work presents no picture (src/widgets/ibl/views.ts), so with a step's
 * overrun (STEP_MS) and the read-backs the frame's task stays well under 100 ms.
 */
export const FRAME_WORK_MS = 25;

export type EngineStatus = 'loading' | 'error' | 'precomputing' | 'converging' | 'converged';

/** What changed, for the element to redraw: the comparison images, or every view. */
export type ChangeScope = 'comparison' | 'all';

/**
 * Compile and link, one a step, the programs a widget of this geometry model will draw with
 * (src/gl/core/gpuSteps.ts prelink): the links run in the background while the LUT and the
 * environment are made, so no program's first draw waits for its link on the page's thread.
 */
function* prelinkPrograms(renderer: THREE.WebGLRenderer, geometry: IblSettings['geometry']): Steps {
  const stages = (['equirectToCube', 'downsample', 'prefilter', 'irradiance'] as const).map((p) => iblProgram(p, 'schlick-ggx'));
  const images = (['iblShade', 'groundTruth'] as const).map((p) => iblProgram(p, geometry));
  for (const { material } of [...stages, ...images, ...DISPLAY_MODES.map(displayProgram)]) {
    if (prelink(renderer, material, () => compileFullscreen(renderer, material, { target: null }))) yield 'step';
  }
}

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
  private prepared: PreparedEnvironment | null = null;
  env: EnvironmentGpu | null = null;
  lut: DfgLut | null = null;
  /** The LUT's node values (scale, bias), read back once for the hover read-out. */
  lutNodes: Float32Array | null = null;
  private comparison = new IblComparison();
  private settings: IblSettings;
  private loadingId: EnvironmentId | null = null;
  private updatedThisTask = false;
  private lutSteps: { geometry: IblSettings['geometry']; steps: Steps } | null = null;
  private prelinks: Steps | null = null;
  /** Counts the changes reported to onChange: a view whose last picture has an older version is out of date. */
  version = 0;
  private lastState = '';

  constructor(
    params: IblParams,
    private readonly onChange: (scope: ChangeScope) => void,
  ) {
    this.settings = settingsFromParams(params);
    liveEngines.add(this);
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
      this.prepared = null;
      this.load(next.environment);
    }
    this.changed(envChanged ? 'all' : 'comparison');
  }

  private load(id: EnvironmentId): void {
    this.status = 'loading';
    this.error = null;
    this.loadingId = id;
    prepareEnvironment(id).then(
      (prepared) => {
        if (this.loadingId !== id) return;
        this.prepared = prepared;
        this.image = prepared.image;
        this.status = 'precomputing';
        this.changed('all');
      },
      (e: unknown) => {
        if (this.loadingId !== id) return;
        this.status = 'error';
        this.error = `Could not load ${environmentInfo(id).label}: ${e instanceof Error ? e.message : String(e)}`;
        console.error(`[pbr] ${this.error}`);
        this.changed('all');
      },
    );
  }

  /**
   * Do this frame's work (once per task, whichever view calls first). Asks for another frame
   * through onChange while work remains.
   */
  update(renderer: THREE.WebGLRenderer, budgetMs = FRAME_WORK_MS): void {
    if (this.updatedThisTask || !this.image || this.status === 'error') return;
    this.updatedThisTask = true;
    queueMicrotask(() => (this.updatedThisTask = false));
    const s = this.settings;
    // The links of the programs to come start first (they run in the background), then the DFG
    // LUT, a band at a time (src/gl/lut/dfgLut.ts).
    if (this.lutSteps?.geometry !== s.geometry) {
      this.prelinks = prelinkPrograms(renderer, s.geometry);
      this.lutSteps = { geometry: s.geometry, steps: dfgLutSteps(renderer, s.geometry) };
    }
    if (!runSteps(renderer, this.prelinks!, budgetMs) || !runSteps(renderer, this.lutSteps.steps, budgetMs)) {
      this.onChange('comparison');
      return;
    }
    const firstFrame = this.env === null;
    this.env ??= environmentGpu(s.environment, this.prepared!);
    if (!this.lut || this.lut.texture !== getLut(renderer, s.geometry).texture) {
      this.lut = getLut(renderer, s.geometry);
      this.lutNodes = readDfgLut(renderer, s.geometry);
    }
    const wasReady = this.status === 'converging' || this.status === 'converged';
    let more: boolean;
    try {
      more = this.comparison.update(renderer, this.env, this.lut, s, budgetMs);
    } catch (e) {
      this.status = 'error';
      this.error = `The IBL pipeline failed: ${e instanceof Error ? e.message : String(e)}`;
      console.error(`[pbr] ${this.error}`, e);
      this.changed('all');
      return;
    }
    const state = this.comparison.state;
    this.status = state.phase === 'precomputing' ? 'precomputing' : state.phase;
    const fingerprint = JSON.stringify(state);
    const changed = fingerprint !== this.lastState;
    this.lastState = fingerprint;
    const nowReady = this.status !== 'precomputing';
    if (firstFrame || (nowReady && !wasReady)) this.changed('all');
    else if (changed) this.changed('comparison');
    else if (more) this.onChange('comparison');
  }

  private changed(scope: ChangeScope): void {
    this.version++;
    this.onChange(scope);
  }

  /** After a lost context came back: every GPU result is gone; start again. */
  contextRestored(): void {
    resetEnvironments();
    resetLuts();
    this.comparison.dispose();
    this.comparison = new IblComparison();
    this.env = null;
    this.lut = null;
    this.lutSteps = null;
    this.prelinks = null;
    this.lastState = '';
    if (this.image) this.status = 'precomputing';
    this.changed('all');
  }

  /** The widget left the page: its images go, and with the page's last engine the shared precomputation. */
  dispose(): void {
    this.comparison.dispose();
    this.loadingId = null;
    liveEngines.delete(this);
    if (liveEngines.size === 0) resetEnvironments();
  }
}

/** The engines on the page: the shared precomputation (./pipeline.ts) lives while any does. */
const liveEngines = new Set<IblEngine>();
