/**
 * The renderer handle of a widget that draws with the page's one WebGL context: a Lit reactive
 * controller that registers the widget with the page renderer while it is connected and
 * forgets it when it is removed.
 */
import type { ReactiveController, ReactiveControllerHost } from '@lit/reactive-element';
import type * as THREE from 'three';
import { getPageRenderer, type ClientHandle, type ContextState, type RenderClient } from '../../gl/core/renderer';
import { RELEASE_DELAY_MS } from './release';

/** A host that tells its reader about the shared context (PbrElement does). */
interface ContextAware {
  contextStateChanged?(state: ContextState): void;
}

export interface RendererHandleOptions {
  /** Runs after a lost context comes back (float targets lose their contents: progressive work starts again). */
  onRestored?: (renderer: THREE.WebGLRenderer) => void;
  /** Runs RELEASE_DELAY_MS after the widget left the page: dispose what it made on the GPU. */
  onRelease?: () => void;
}

export class RendererHandle implements ReactiveController {
  private handle: ClientHandle | null = null;
  private releaseTimer: ReturnType<typeof setTimeout> | 0 = 0;
  private unlistenRestore: (() => void) | null = null;
  private unlistenContext: (() => void) | null = null;

  /** `client` draws (usually the host element itself). */
  constructor(
    private readonly host: ReactiveControllerHost & ContextAware,
    private readonly client: RenderClient,
    private readonly options: RendererHandleOptions = {},
  ) {
    host.addController(this);
  }

  hostConnected(): void {
    clearTimeout(this.releaseTimer);
    this.releaseTimer = 0;
    const page = getPageRenderer();
    const { onRestored } = this.options;
    this.handle ??= page.register(this.client);
    if (onRestored) this.unlistenRestore ??= page.onContextRestored(onRestored);
    const tell = (state: ContextState) => this.host.contextStateChanged?.(state);
    this.unlistenContext ??= page.onContextState(tell);
    tell(page.context);
    this.handle.invalidate();
  }

  hostDisconnected(): void {
    this.handle?.dispose();
    this.handle = null;
    this.unlistenRestore?.();
    this.unlistenRestore = null;
    this.unlistenContext?.();
    this.unlistenContext = null;
    this.releaseTimer = setTimeout(() => {
      this.releaseTimer = 0;
      this.options.onRelease?.();
      getPageRenderer().forget(this.client.renderId);
    }, RELEASE_DELAY_MS);
  }

  /** Mark the widget dirty: it is drawn in the next frame if it is in view. */
  invalidate(): void {
    this.handle?.invalidate();
  }

  /**
   * The widget's picture drawn once at `scale` device pixels per CSS pixel of its canvas (an
   * export at 2x, whatever the screen); null when not connected or the context is lost.
   */
  snapshot(scale: number): HTMLCanvasElement | null {
    const canvas = this.client.canvas;
    return this.handle?.snapshot(Math.round(canvas.clientWidth * scale), Math.round(canvas.clientHeight * scale)) ?? null;
  }

  get connected(): boolean {
    return this.handle !== null;
  }
}
