/**
 * The renderer handle of a widget that draws with the page's one WebGL context: a Lit reactive
 * controller that registers the widget with the page renderer while it is connected and
 * forgets it when it is removed.
 */
import type { ReactiveController, ReactiveControllerHost } from '@lit/reactive-element';
import type * as THREE from 'three';
import { getPageRenderer, type ClientHandle, type ContextState, type RenderClient } from '../../gl/core/renderer';

/** A host that tells its reader about the shared context (PbrElement does). */
interface ContextAware {
  contextStateChanged?(state: ContextState): void;
}

export class RendererHandle implements ReactiveController {
  private handle: ClientHandle | null = null;
  private unlistenRestore: (() => void) | null = null;
  private unlistenContext: (() => void) | null = null;

  /**
   * `client` draws (usually the host element itself); `onRestored`, if given, runs after a lost
   * context comes back (float targets lose their contents: progressive work starts again).
   */
  constructor(
    private readonly host: ReactiveControllerHost & ContextAware,
    private readonly client: RenderClient,
    private readonly onRestored?: (renderer: THREE.WebGLRenderer) => void,
  ) {
    host.addController(this);
  }

  hostConnected(): void {
    const page = getPageRenderer();
    this.handle ??= page.register(this.client);
    if (this.onRestored) this.unlistenRestore ??= page.onContextRestored(this.onRestored);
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
  }

  /** Mark the widget dirty: it is drawn in the next frame if it is in view. */
  invalidate(): void {
    this.handle?.invalidate();
  }

  get connected(): boolean {
    return this.handle !== null;
  }
}
