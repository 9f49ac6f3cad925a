/**
 * The canvases of <pbr-ibl>: each is its own client of the page's one renderer (a ViewClient
 * with a RendererHandle), drawn on demand. `paintView` picks the view's drawing; the views
 * themselves are ./compare-view.ts, ./environment-view.ts, ./mips-view.ts and ./lut-view.ts.
 */
import type { ReactiveControllerHost } from '@lit/reactive-element';
import type { WebGLRenderer } from 'three';
import type { RenderClient } from '../../gl/core/renderer';
import type { DisplayOptions } from '../../gl/ibl/display';
import type { ChangeScope, IblEngine } from '../../gl/ibl/engine';
import { compileWait, PRESENT_INTERVAL_MS } from '../../gl/core/gpuSteps';
import { environmentInfo } from '../../gl/ibl/environmentList';
import { canvasTheme } from '../../gl/core/canvasTheme';
import type { IblParams } from '../../state/ibl';
import { RendererHandle } from '../base/renderer';
import type { IblModules } from './modules';

export type ViewKind = 'split' | 'heat' | 'split-sum' | 'ground-truth' | 'three' | 'environment' | 'irradiance' | 'lut' | `mip-${number}`;
/** The views that show the comparison images (redrawn on every progressive pass). */
export const COMPARISON_VIEWS: readonly ViewKind[] = ['split', 'heat', 'split-sum', 'ground-truth', 'three'];

/** What the views read: the live parameters, and the engine once its modules have loaded. */
export interface IblContext {
  readonly params: IblParams;
  engine: IblEngine | null;
  mods: IblModules | null;
}

/** One draw of one view: the context, ready, and the display settings of this rectangle. */
export interface DrawFrame {
  readonly renderer: WebGLRenderer;
  readonly display: IblModules['display'];
  readonly engine: IblEngine;
  readonly params: IblParams;
  readonly options: DisplayOptions;
}

/** A drawer of one view (the views' `draw` methods). */
export type Drawer = (kind: ViewKind, frame: DrawFrame) => void;

/** One canvas as a client of the page renderer: `paint` returns whether it drew a new picture. */
export class ViewClient implements RenderClient {
  constructor(
    readonly renderId: string,
    readonly canvas: HTMLCanvasElement,
    private readonly paint: (r: WebGLRenderer, w: number, h: number) => boolean,
  ) {}
  draw(renderer: WebGLRenderer, width: number, height: number): boolean {
    return this.paint(renderer, width, height);
  }
}

/** What a view last showed: the engine's version then (-1: the blank), when, and at what size. */
interface Shown {
  version: number;
  at: number;
  width: number;
  height: number;
  /** A change that is not the engine's progress (parameters, display, a new stage): draw at once. */
  forced: boolean;
  /** A redraw asked for when a withheld picture is due. */
  timer: ReturnType<typeof setTimeout> | 0;
}

/**
 * Whether a view draws now. While the engine's work goes on, a comparison view shows its
 * progress at most every PRESENT_INTERVAL_MS (each picture costs a display pass and a copy);
 * the first picture, the converged one, a new size and any other change are drawn at once.
 * The blank (before the precomputation is ready) is drawn once.
 */
function pictureDue(shown: Shown, version: number, ready: boolean, converged: boolean, width: number, height: number): boolean {
  if (shown.forced || width !== shown.width || height !== shown.height) return true;
  if (!ready) return shown.version !== -1;
  if (version === shown.version) return false;
  return converged || shown.version === -1 || performance.now() - shown.at >= PRESENT_INTERVAL_MS;
}

/**
 * The widget's views by kind, each registered with the page renderer while the element is
 * connected. The first view's handle also runs `onRestored` after a lost context comes back,
 * and `onRelease` once the widget has left the page (./../base/renderer.ts).
 */
export class IblViews {
  private readonly views = new Map<ViewKind, { client: ViewClient; handle: RendererHandle; shown: Shown }>();
  private readonly drawers = new Map<ViewKind, Drawer>();
  /** This frame's decision (see paint), reset after the frame's task. */
  private frame: { presenting: boolean } | null = null;

  constructor(
    private readonly host: ReactiveControllerHost,
    private readonly renderId: string,
    private readonly ctx: IblContext,
    private readonly onRestored: () => void,
    private readonly onRelease: () => void,
  ) {}

  /** Add a canvas as the view `kind`, drawn by `drawer` once the engine is there. */
  add(kind: ViewKind, canvas: HTMLCanvasElement, drawer: Drawer): void {
    const client = new ViewClient(`${this.renderId}/${kind}`, canvas, (r, w, h) => this.paint(kind, r, w, h));
    // The first view's handle speaks for the widget: restore and release.
    const handle = new RendererHandle(this.host, client, this.views.size === 0 ? { onRestored: this.onRestored, onRelease: this.onRelease } : {});
    this.views.set(kind, { client, handle, shown: { version: -2, at: 0, width: 0, height: 0, forced: true, timer: 0 } });
    this.drawers.set(kind, drawer);
  }

  canvas(kind: ViewKind): HTMLCanvasElement {
    return this.views.get(kind)!.client.canvas;
  }

  label(kind: ViewKind, text: string): void {
    this.views.get(kind)?.client.canvas.setAttribute('aria-label', text);
  }

  /** Mark views dirty: `kinds`, or (without) every view for 'all' and the comparison ones otherwise. */
  invalidate(scope: ChangeScope, kinds?: readonly ViewKind[]): void {
    const targets = kinds ?? (scope === 'all' ? [...this.views.keys()] : COMPARISON_VIEWS);
    for (const k of targets) {
      const view = this.views.get(k);
      if (!view) continue;
      // 'comparison' is the engine's progress; everything else is drawn at once.
      if (scope === 'all') view.shown.forced = true;
      view.handle.invalidate();
    }
  }

  private paint(kind: ViewKind, renderer: WebGLRenderer, width: number, height: number): boolean {
    const { mods, engine, params: p } = this.ctx;
    const view = this.views.get(kind)!;
    if (!mods || !engine) {
      renderBlank(renderer);
      return true;
    }
    // The environment shows as soon as it is decoded; the rest waits for the precomputation.
    const ready = () => (engine.status === 'converging' || engine.status === 'converged') && engine.env !== null;
    // A program is compiling on the GPU: anything drawn now would wait for it.
    if (compileWait(renderer).pending) {
      queueMicrotask(() => view.handle.invalidate());
      return false;
    }
    const isDue = pictureDue(view.shown, engine.version, kind === 'environment' || ready(), engine.status === 'converged', width, height);
    if (!this.frame) {
      // Decided by the frame's first view (the renderer takes turns, src/gl/core/renderer.ts):
      // present what is due and do no work, or do the engine's work and present nothing (a
      // picture and a frame of work together would make one task too long).
      this.frame = { presenting: isDue };
      queueMicrotask(() => (this.frame = null));
      if (!isDue) engine.update(renderer, mods.engine.FRAME_WORK_MS);
      // A frame of pictures leaves the work for the next: ask for it.
      else if (engine.status === 'precomputing' || engine.status === 'converging') queueMicrotask(() => view.handle.invalidate());
    }
    if (!this.frame.presenting || !isDue) {
      this.redrawLater(view);
      return false;
    }
    const blank = kind !== 'environment' && !ready();
    if (blank) mods.display.drawBlank(renderer);
    else {
      const exposure = environmentInfo(p.environment).exposure + p.exposure;
      const options = { width, height, scene: p.scene, exposure, toneMapping: p.toneMapping };
      this.drawers.get(kind)!(kind, { renderer, display: mods.display, engine, params: p, options });
      if (mods.display.takeWarming()) {
        queueMicrotask(() => view.handle.invalidate());
        return false;
      }
    }
    clearTimeout(view.shown.timer);
    view.shown = { version: blank ? -1 : engine.version, at: performance.now(), width, height, forced: false, timer: 0 };
    return true;
  }

  /** A withheld picture is drawn when it is due, even if the engine has nothing more to report by then. */
  private redrawLater(view: { handle: RendererHandle; shown: Shown }): void {
    if (view.shown.timer) return;
    const wait = Math.max(0, PRESENT_INTERVAL_MS - (performance.now() - view.shown.at));
    view.shown.timer = setTimeout(() => {
      view.shown.timer = 0;
      view.handle.invalidate();
    }, wait);
  }
}

/** Before the engine module has loaded: the page background, through the shared renderer. */
function renderBlank(renderer: WebGLRenderer): void {
  renderer.setClearColor(canvasTheme().background, 1);
  renderer.clear(true, false, false);
}
