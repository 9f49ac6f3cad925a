/**
 * Precomputation in frame-sized steps. A pass over a large target (a cube face of the
 * prefiltered chain, the DFG LUT, a level of three.js's PMREM) can take hundreds of
 * milliseconds on a software GPU, and every read-back or canvas copy waits for it: the page
 * cannot scroll or type meanwhile. So a pass is drawn in bands of rows (a scissor rectangle:
 * each of these shaders computes a pixel from gl_FragCoord alone, so a band writes exactly what
 * the whole pass would there), each sized to about STEP_MS from the time the previous bands took.
 *
 * A program's first use is the other long wait: the link, and SwiftShader building its pipeline
 * on the first draw (100 to 1,200 ms for the IBL programs here), both off the page's thread,
 * but the first query or read-back after them waits for them. `warmUp` has the program linked
 * (`prelink`), leaves the link LINK_WAIT_MS, then draws the program on one pixel followed by a
 * fence, and lets the page go on meanwhile; the work resumes when the fence has signalled
 * (`compileWait(renderer).pending`, polled once a frame, never blocks).
 *
 * Everything here runs as generators: a stage `yield`s after each step, and its driver decides
 * whether the frame has time for another.
 */
import { markStage } from './userTiming';
import { HalfFloatType, type WebGLCubeRenderTarget, type WebGLRenderTarget, type WebGLRenderer } from 'three';

/** GPU time one step aims at (ms): a frame's step, its read-back and the page's own work stay well under 100 ms. */
export const STEP_MS = 16;
/**
 * Fewest rows in a band: SwiftShader shares a draw's rows among its threads, so a band of one
 * row leaves a core idle (a 128-pixel row of three.js's GGX pass took 12 ms alone, 7 ms a row in
 * a band of 16).
 */
export const MIN_BAND_ROWS = 4;

/** Between two pictures while progressive work goes on: four a second still reads as progress. */
export const PRESENT_INTERVAL_MS = 250;

/*
 * GPU timing on this machine: there is no EXT_disjoint_timer_query and gl.finish() returns at
 * once, so a step is timed from before its draws to after a read-back of one texel of what it
 * wrote (the read-back cannot return before the draws it depends on have finished).
 */
const scratch = new Float32Array(4);
const scratchHalf = new Uint16Array(4);

/** Block until the GPU has finished writing `target` (face `face` of a cube target). */
export function syncRead(renderer: WebGLRenderer, target: WebGLRenderTarget, face?: number): void {
  const half = target.texture.type === HalfFloatType;
  const cubeFace = (target as WebGLCubeRenderTarget).isWebGLCubeRenderTarget ? (face ?? 0) : undefined;
  renderer.readRenderTargetPixels(target, 0, 0, 1, 1, half ? scratchHalf : scratch, cubeFace);
}

/** What a stage's generator yields: a step was drawn, or a compile is pending on the GPU. */
export type StepResult = 'step' | 'wait';
export type Steps = Generator<StepResult, void, void>;

export interface Rect {
  x: number;
  y: number;
  width: number;
  height: number;
}

/** The one pixel a warm-up draws. */
export const WARM_UP_RECT: Readonly<Rect> = { x: 0, y: 0, width: 1, height: 1 };

/** A fence after the last warm-up draw: whether the GPU has got past it, asked without waiting. */
export class FenceWait {
  private sync: WebGLSync | null = null;

  constructor(private readonly gl: WebGL2RenderingContext) {}

  start(): void {
    if (this.sync) this.gl.deleteSync(this.sync);
    this.sync = this.gl.fenceSync(this.gl.SYNC_GPU_COMMANDS_COMPLETE, 0);
    this.gl.flush();
  }

  /** True while the GPU has not reached the fence. A lost context drops it (nothing to wait for). */
  get pending(): boolean {
    if (!this.sync) return false;
    const status = this.gl.getSyncParameter(this.sync, this.gl.SYNC_STATUS);
    if (status === this.gl.UNSIGNALED) return true;
    this.gl.deleteSync(this.sync);
    this.sync = null;
    return false;
  }
}

const fences = new WeakMap<WebGLRenderer, FenceWait>();

/** The page renderer's compile fence. */
export function compileWait(renderer: WebGLRenderer): FenceWait {
  let f = fences.get(renderer);
  if (!f) {
    f = new FenceWait(renderer.getContext() as WebGL2RenderingContext);
    fences.set(renderer, f);
  }
  return f;
}

/**
 * How long a linked program is left before its first draw (ms). The browser links in the
 * background (ANGLE's worker threads), but the first query of the program waits for the link to
 * end, on the page's thread: 130 to 150 ms for the split-sum program here, 30 ms once the link
 * has had this long. The fence does not cover the link, so the wait is by the clock.
 */
export const LINK_WAIT_MS = 300;

/** How far a program is from its first real draw: linked at a time, or drawn once (warm). */
type WarmState = { linkedAt: number } | 'warm';
const warmth = new WeakMap<WebGLRenderer, WeakMap<object, WarmState>>();

function statesOf(renderer: WebGLRenderer): WeakMap<object, WarmState> {
  let states = warmth.get(renderer);
  if (!states) {
    states = new WeakMap();
    warmth.set(renderer, states);
  }
  return states;
}

function nameOf(program: object): string {
  return (program as { name?: string }).name || 'program';
}

/**
 * Have `program` compiled and linked now (`compile`), without drawing, if it is not already:
 * its link then runs in the background while other work goes on (a page starts the links of
 * the programs it will need, one a step). Returns whether it compiled.
 */
export function prelink(renderer: WebGLRenderer, program: object, compile: () => void): boolean {
  const states = statesOf(renderer);
  if (states.has(program)) return false;
  const t0 = performance.now();
  compile();
  states.set(program, { linkedAt: performance.now() });
  markStage(`compile ${nameOf(program)}`, t0);
  return true;
}

/**
 * Before the first real draw with `program` (a material, or any object naming a set of
 * programs), in two phases: `compile` has three.js compile and link it (prelink), and
 * LINK_WAIT_MS later `draw` draws it once on WARM_UP_RECT (SwiftShader builds its pipeline
 * then), followed by the fence. Returns true while the program is not ready (the caller waits:
 * for the clock, or for `compileWait(renderer).pending` to clear, and calls again); false once
 * it is warm. Without `compile` the first phase is the draw itself.
 */
export function startWarmUp(renderer: WebGLRenderer, program: object, draw: (rect: Rect) => void, compile?: () => void): boolean {
  const state = statesOf(renderer).get(program);
  if (state === 'warm') return false;
  if (state === undefined && compile) {
    prelink(renderer, program, compile);
    return true;
  }
  if (state !== undefined && performance.now() - state.linkedAt < LINK_WAIT_MS) return true;
  const t0 = performance.now();
  draw(WARM_UP_RECT);
  statesOf(renderer).set(program, 'warm');
  markStage(`first draw ${nameOf(program)}`, t0);
  compileWait(renderer).start();
  return true;
}

/**
 * startWarmUp as a step of a stage: yields 'wait' after a warm-up draw. Nothing in `blocking`
 * mode (the benchmark times whole stages, and a fence cannot be polled inside one task).
 */
export function* warmUp(renderer: WebGLRenderer, program: object, draw: (rect: Rect) => void, compile: (() => void) | undefined, blocking: boolean): Steps {
  if (blocking) return;
  while (startWarmUp(renderer, program, draw, compile)) yield 'wait';
}

/**
 * Sizes bands of rows to STEP_MS: it learns the time per unit of work (a row's pixels times the
 * samples per pixel) from each band drawn, per kind of pass.
 */
export class BandSizer {
  private readonly msPerUnit = new Map<string, number>();
  /** The last band's time (ms): what the next step is likely to take. */
  lastMs = 0;

  /** Rows for the next band of a pass of `kind` whose rows cost `unitsPerRow` each (at least 1). */
  rows(kind: string, unitsPerRow: number, height: number): number {
    const rate = this.msPerUnit.get(kind);
    // Unknown: the smallest band, measured, then sized.
    if (rate === undefined) return Math.min(height, MIN_BAND_ROWS);
    return Math.min(height, Math.max(MIN_BAND_ROWS, Math.floor(STEP_MS / (rate * unitsPerRow))));
  }

  /** Record that `rows` rows of `unitsPerRow` took `ms`. */
  record(kind: string, rows: number, unitsPerRow: number, ms: number): void {
    this.msPerUnit.set(kind, Math.max(ms, 0.1) / (rows * unitsPerRow));
    this.lastMs = ms;
  }
}

/** The page's one band sizer (the passes it has seen are its calibration). */
export const bandSizer = new BandSizer();

/**
 * Draw a width x height pass in bands (`draw(rect)` draws and waits for one band, returning its
 * ms), yielding after each; `units` is the work per pixel. Returns the total ms.
 */
export function* drawInBands(
  kind: string,
  width: number,
  height: number,
  units: number,
  draw: (rect: Rect) => number,
  blocking: boolean,
): Generator<StepResult, number, void> {
  let total = 0;
  for (let y = 0; y < height; ) {
    const rows = blocking ? height - y : Math.min(height - y, bandSizer.rows(kind, width * units, height));
    const ms = draw({ x: 0, y, width, height: rows });
    bandSizer.record(kind, rows, width * units, ms);
    total += ms;
    y += rows;
    yield 'step';
  }
  return total;
}

/** Whether a frame that started at `start` has time for another step (one like the last) within `budgetMs`. */
export function timeForAnother(start: number, budgetMs: number): boolean {
  return performance.now() - start + bandSizer.lastMs <= budgetMs;
}

/**
 * Run `steps` until they end or the budget is spent (at least one step, unless a compile is
 * pending on the GPU). Returns true when they have ended.
 */
export function runSteps(renderer: WebGLRenderer, steps: Steps, budgetMs: number): boolean {
  const start = performance.now();
  for (;;) {
    if (compileWait(renderer).pending) return false;
    const r = steps.next();
    if (r.done) return true;
    // 'wait': a program is linking or compiling; the next frame goes on.
    if (r.value === 'wait' || !timeForAnother(start, budgetMs)) return false;
  }
}
