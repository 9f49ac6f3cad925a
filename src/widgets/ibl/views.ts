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
import { environmentInfo } from '../../gl/ibl/environmentList';
import { BACKGROUND } from '../../gl/material/view';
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

/** One canvas as a client of the page renderer. */
export class ViewClient implements RenderClient {
  constructor(
    readonly renderId: string,
    readonly canvas: HTMLCanvasElement,
    private readonly paint: (r: WebGLRenderer, w: number, h: number) => void,
  ) {}
  draw(renderer: WebGLRenderer, width: number, height: number): void {
    this.paint(renderer, width, height);
  }
}

/**
 * The widget's views by kind, each registered with the page renderer while the element is
 * connected. The first view's handle also runs `onRestored` after a lost context comes back,
 * and `onRelease` once the widget has left the page (./../base/renderer.ts).
 */
export class IblViews {
  private readonly views = new Map<ViewKind, { client: ViewClient; handle: RendererHandle }>();
  private readonly drawers = new Map<ViewKind, Drawer>();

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
    this.views.set(kind, { client, handle });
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
    for (const k of targets) this.views.get(k)?.handle.invalidate();
  }

  private paint(kind: ViewKind, renderer: WebGLRenderer, width: number, height: number): void {
    const { mods, engine, params: p } = this.ctx;
    if (!mods || !engine) {
      renderBlank(renderer);
      return;
    }
    engine.update(renderer);
    const exposure = environmentInfo(p.environment).exposure + p.exposure;
    const options = { width, height, scene: p.scene, exposure, toneMapping: p.toneMapping };
    const frame: DrawFrame = { renderer, display: mods.display, engine, params: p, options };
    const ready = engine.status === 'converging' || engine.status === 'converged';
    // The environment shows as soon as it is decoded; the rest waits for the precomputation.
    if (kind !== 'environment' && (!ready || !engine.env)) mods.display.drawBlank(renderer);
    else this.drawers.get(kind)!(kind, frame);
  }
}

/** Before the engine module has loaded: the page background, through the shared renderer. */
function renderBlank(renderer: WebGLRenderer): void {
  renderer.setClearColor(BACKGROUND, 1);
  renderer.clear(true, false, false);
}
