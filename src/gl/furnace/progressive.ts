/**
 * The progressive schedule of one <pbr-furnace>, DOM-free (as src/gl/ibl/engine.ts is for
 * <pbr-ibl>): the fast path once per configuration, then the Monte Carlo ground truth a batch of
 * sample pairs per frame, each batch sized from the last one's time so a frame stays near
 * BATCH_TARGET_MS, until the sum has the samples asked for. After each batch the float targets
 * are read back (./view.ts): the readout, the pixel values and the pointer's numbers come from
 * those copies. The picture (both panels composited onto the canvas) is refreshed at most every
 * PRESENT_INTERVAL_MS while the sum grows, and always for the first and the last batch, a new
 * canvas size or `requestPicture`: on a software GPU one composite costs as much as several
 * batches, and drawing it every frame kept the batch at one sample (the time is in the frame, not
 * in the batch). The element calls `draw` from its RenderClient draw, asks for another frame
 * while `more`, and tells the renderer whether the frame has a new picture (`shown`); `restart`
 * after a change of the scene, `contextRestored` after a lost context came back.
 */
import type * as THREE from 'three';
import type { Vec3 } from '../../brdf/index';
import { hexToLinear } from '../../color/srgb';
import type { FurnaceScalars } from '../../state/furnace';
import { canvasTheme } from '../core/canvasTheme';
import { compileWait, PRESENT_INTERVAL_MS, runSteps, type Steps } from '../core/gpuSteps';
import { dfgLutSteps } from '../lut/dfgLut';
import { FurnaceView, type FurnaceScene, type FurnaceViewMode } from './view';
import { cellSize, luminanceAt, sphereStats, sphereValues, texelOffset, type CanvasLayout, type EnergyStats, type TargetSize } from './layout';

/** Wall time one frame's batch of ground-truth samples aims at (the rest of the page stays responsive). */
export const BATCH_TARGET_MS = 30;
/** First batch (it also pays for the shader compile, so it is small), and the largest. */
export const FIRST_BATCH = 4;
export const MAX_BATCH = 1024;
export { PRESENT_INTERVAL_MS } from '../core/gpuSteps';

/** What one frame of the schedule did. */
export interface ProgressFrame {
  /** The ground truth wants another frame. */
  more: boolean;
  /** The canvas rectangle has a new picture (false: keep the last one). */
  shown: boolean;
}

/** The next batch: scaled towards BATCH_TARGET_MS, at most doubling, at least 1. */
export function nextBatch(count: number, ms: number): number {
  const scaled = Math.floor((count * BATCH_TARGET_MS) / Math.max(ms, 1));
  return Math.max(1, Math.min(MAX_BATCH, 2 * count, scaled));
}

/** What the GPU renders for a furnace's parameters. */
export function sceneFromParams(p: FurnaceScalars): FurnaceScene {
  return {
    roughness: p.roughness,
    metallic: p.metallic,
    albedo: hexToLinear(p.albedo) as Vec3,
    geometry: p.geometry,
    multiScatter: p.multiScatter,
    cell: cellSize(p.resolution),
  };
}

const BLANK: EnergyStats = { centre: Number.NaN, min: Number.NaN, max: Number.NaN };

export class FurnaceProgress {
  private readonly view = new FurnaceView();
  private configDirty = true;
  private fastDone = false;
  private batch = FIRST_BATCH;
  private truthData: Float32Array | null = null;
  private fastData: Float32Array | null = null;
  private waiters: (() => void)[] = [];
  /** The next frame composites whatever the interval says (a new scene, view or context). */
  private pictureWanted = true;
  private lastPicture = { at: Number.NEGATIVE_INFINITY, width: 0, height: 0 };
  /** Target size of the configuration last drawn (null before the first draw). */
  size: TargetSize | null = null;
  /** Sample pairs per pixel in the ground truth as last read back. */
  samplesRead = 0;

  /**
   * `params` gives the current parameters (read live: a change of `samples` continues or stops
   * the sum without a restart); `onComplete` runs when a draw adds the ground truth's last batch.
   */
  constructor(
    private readonly params: () => FurnaceScalars,
    private readonly onComplete: () => void = () => {},
  ) {}

  /** The ground truth has every sample asked for, and the fast path is drawn. */
  get converged(): boolean {
    return !this.configDirty && this.fastDone && this.samplesRead >= this.params().samples;
  }

  /** Resolves once the ground truth has every sample of the current settings. */
  get ready(): Promise<void> {
    if (this.converged) return Promise.resolve();
    return new Promise((resolve) => this.waiters.push(resolve));
  }

  /** The scene changed: configure and start both images again at the next draw. */
  restart(): void {
    this.configDirty = true;
    this.samplesRead = 0;
  }

  /** The LUT being drawn for the fast path's geometry model. */
  private lut: { geometry: FurnaceScalars['geometry']; steps: Steps } | null = null;

  /** The next frame draws the picture (the view mode changed). */
  requestPicture(): void {
    this.pictureWanted = true;
  }

  /** The widget left the page: its float targets go; a later draw makes them and integrates again. */
  release(): void {
    this.view.dispose();
    this.configDirty = true;
    this.samplesRead = 0;
    this.truthData = null;
    this.fastData = null;
    this.size = null;
  }

  /** After a lost context came back: the float targets' contents are gone; integrate again. */
  contextRestored(): void {
    this.pictureWanted = true;
    this.view.restart();
    this.fastDone = false;
    this.samplesRead = 0;
    this.batch = FIRST_BATCH;
    this.lut = null;
  }

  /**
   * One frame: (re)configure if needed, the fast path once, one batch of ground truth, and both
   * panels into the canvas rectangle when a picture is due.
   */
  draw(renderer: THREE.WebGLRenderer, width: number, height: number, layout: CanvasLayout, mode: FurnaceViewMode): ProgressFrame {
    const p = this.params();
    if (this.configDirty) this.configure(p);
    const waiting = { more: true, shown: false };
    // A program compiling on the GPU would make anything drawn now wait for it.
    if (compileWait(renderer).pending) return waiting;
    if (!this.fastDone) {
      // The fast path reads the DFG LUT: have it drawn a band at a time first (src/gl/lut/dfgLut.ts).
      if (this.lut?.geometry !== p.geometry) this.lut = { geometry: p.geometry, steps: dfgLutSteps(renderer, p.geometry) };
      if (!runSteps(renderer, this.lut.steps, BATCH_TARGET_MS)) return waiting;
    }
    if (this.view.warmUp(renderer)) return waiting;
    if (!this.fastDone) this.drawFast(renderer);
    const remaining = p.samples - this.view.samples;
    // A frame that shows the picture adds no batch (the two together would make one long task).
    const due = this.pictureDue(width, height);
    if (remaining > 0 && !(due && this.samplesRead > 0)) this.accumulate(renderer, Math.min(this.batch, remaining));
    const converged = this.converged;
    const shown = converged || due;
    if (shown) this.composite(renderer, width, height, layout, mode);
    if (!converged) return { more: true, shown };
    if (remaining > 0) this.onComplete();
    const waiters = this.waiters;
    this.waiters = [];
    for (const w of waiters) w();
    return { more: false, shown };
  }

  /** Ground truth and fast path of the sphere at (column, row): NaN until read back. */
  stats(column: number, row: number): { truth: EnergyStats; fast: EnergyStats } {
    const size = this.size;
    return {
      truth: size && this.truthData && this.samplesRead > 0 ? sphereStats(this.truthData, size, column, row, 1 / this.samplesRead) : BLANK,
      fast: size && this.fastData && this.fastDone ? sphereStats(this.fastData, size, column, row, 1) : BLANK,
    };
  }

  /** The sphere at (column, row) pixel by pixel (spherePixels order), or null before a read-back. */
  values(column: number, row: number): { truth: number[]; fast: number[] } | null {
    const size = this.size;
    if (!size || !this.truthData || !this.fastData) return null;
    return {
      truth: sphereValues(this.truthData, size, column, row, 1 / Math.max(1, this.samplesRead)),
      fast: sphereValues(this.fastData, size, column, row, 1),
    };
  }

  /** Pixel (x, y) of the sphere at (column, row), both images, or null before a read-back. */
  texel(column: number, row: number, x: number, y: number): { truth: number; fast: number } | null {
    const size = this.size;
    if (!size || !this.truthData || !this.fastData) return null;
    const offset = texelOffset(size, column, row, x, y);
    return { truth: luminanceAt(this.truthData, offset, 1 / Math.max(1, this.samplesRead)), fast: luminanceAt(this.fastData, offset, 1) };
  }

  private pictureDue(width: number, height: number): boolean {
    const last = this.lastPicture;
    return this.pictureWanted || width !== last.width || height !== last.height || performance.now() - last.at >= PRESENT_INTERVAL_MS;
  }

  private composite(renderer: THREE.WebGLRenderer, width: number, height: number, layout: CanvasLayout, mode: FurnaceViewMode): void {
    this.view.composite(renderer, width, height, layout, mode, canvasTheme());
    this.lastPicture = { at: performance.now(), width, height };
    this.pictureWanted = false;
  }

  private configure(p: FurnaceScalars): void {
    this.pictureWanted = true;
    this.view.configure(sceneFromParams(p));
    this.size = this.view.size;
    this.configDirty = false;
    this.fastDone = false;
    this.samplesRead = 0;
    this.batch = FIRST_BATCH;
  }

  private drawFast(renderer: THREE.WebGLRenderer): void {
    this.view.renderFast(renderer);
    this.fastData = this.view.readFast(renderer, this.fastData ?? undefined);
    this.fastDone = true;
  }

  private accumulate(renderer: THREE.WebGLRenderer, count: number): void {
    const t0 = performance.now();
    this.view.accumulate(renderer, count);
    // The read-back waits for the GPU, so the time includes the batch's work.
    this.truthData = this.view.readTruth(renderer, this.truthData ?? undefined);
    this.samplesRead = this.view.samples;
    this.batch = nextBatch(count, performance.now() - t0);
  }
}
