/**
 * The one renderer of a page. Chromium keeps 16 live WebGL contexts per page and silently drops
 * the oldest, so every widget on a page shares ONE WebGL2 context, however many there are.
 *
 * Design: a single offscreen three.js WebGLRenderer (a canvas that is never in the document).
 * Each widget owns a plain 2D canvas in its own DOM; to draw a widget, the renderer renders the
 * widget's scene into the bottom-left w x h corner of the shared drawing buffer and copies that
 * rectangle into the widget's 2D canvas with drawImage in the same task (the drawing buffer is
 * valid until the task ends, so preserveDrawingBuffer is not needed). The copy is one drawImage
 * per draw (tests/e2e/renderer.spec.ts logs the time spent in draws and in drawImage per widget
 * for a page of 25; drawImage is also where the CPU waits for the GPU to finish the widget's
 * draws). The alternative, one page-sized canvas behind the page with a scissor rectangle per
 * widget, must redraw every visible widget on every scroll (25 renders per scrolled frame for
 * that page) and fights layout (z-order, overflow, transforms); with per-widget canvases
 * scrolling costs zero draws.
 *
 * Draw on demand: a widget calls `invalidate()` when something it shows changes; the renderer
 * draws dirty widgets that are in view (IntersectionObserver) in the next animation frame and
 * then sleeps: zero draw calls while nothing changes. Widgets out of view, or hidden by their
 * style (visibility, zero opacity), stay dirty and are drawn when they scroll in or show. Each
 * widget's backing store follows its CSS size times devicePixelRatio (ResizeObserver, re-armed
 * when the ratio changes), set in the task that redraws it. A lost context is restored without
 * a reload: three.js re-creates its programs, buffers and textures on restore and every widget
 * is drawn again; the widgets say so while they wait, and offer `retry()` (a new context) if
 * the browser does not restore it.
 *
 * `window.__pbrRenderer` exposes `stats` (frames, drawCalls, perWidget) and `idle()` for tests.
 */
import { onCanvasThemeChange } from './canvasTheme';
import * as THREE from 'three';
import { installShaderErrorReporting } from './programs';

/** Largest backing-store side of one widget, in device pixels (bounds memory on huge screens). */
export const MAX_BACKING_PX = 2048;

/**
 * Time slice of one animation frame: after this much drawing the rest waits for the next frame,
 * so a page of many widgets on a slow GPU (SwiftShader takes tens of milliseconds a widget)
 * stays responsive while it fills in. At least one widget is drawn per frame.
 */
const FRAME_BUDGET_MS = 30;

/** How long a lost context may take to come back before the widgets offer to start a new one. */
export const CONTEXT_RESTORE_WAIT_MS = 3000;

/** The shared context as the widgets tell their reader: working, lost (restoring), or not coming back. */
/**
 * The shared context: working, lost (and waiting to come back), given up on after a loss, or
 * never had: the browser offers no WebGL2 (switched off, blocklisted, or no GPU path at all).
 */
export type ContextState = 'ok' | 'lost' | 'gone' | 'unavailable';

/** The shared context's attributes (what three.js would ask for with antialias on, no alpha). */
const CONTEXT_ATTRIBUTES: WebGLContextAttributes = {
  alpha: false,
  antialias: true,
  depth: true,
  stencil: false,
  premultipliedAlpha: true,
  preserveDrawingBuffer: false,
  powerPreference: 'high-performance',
};

/** How often a dirty widget hidden by its style (visibility, opacity) is looked at again. */
const HIDDEN_RECHECK_MS = 250;

/** How far outside the viewport a widget still counts as visible, so it is ready when scrolled in. */
const VISIBILITY_MARGIN = '100px';

export interface RenderClient {
  /** Stable id (the key of stats.perWidget). */
  readonly renderId: string;
  /** The client's own 2D canvas, in its DOM. */
  readonly canvas: HTMLCanvasElement;
  /**
   * Render the client's scene with the shared renderer. The viewport and scissor are already set
   * to a width x height device-pixel rectangle; the client must clear it (scene.background or
   * renderer.clear) and issue its draws. A draw that has more to do (progressive work) may call
   * its handle's invalidate(): it is drawn again in a later frame. Returning false says the draw
   * put nothing new on the canvas rectangle (progressive work between two pictures): the copy is
   * skipped and the widget's canvas keeps its picture.
   */
  // biome-ignore lint/suspicious/noConfusingVoidType: a draw that returns nothing (most) shows its picture
  draw(renderer: THREE.WebGLRenderer, width: number, height: number): boolean | void;
}

export interface ClientHandle {
  /** Mark the client dirty: it is drawn in the next frame if it is in view. */
  invalidate(): void;
  /** Draw the client once at width x height device pixels into a new canvas (an export); null while the context is lost. */
  snapshot(width: number, height: number): HTMLCanvasElement | null;
  /** Stop observing and forget the client. */
  dispose(): void;
}

export interface WidgetStats {
  /** Times this widget was drawn. */
  frames: number;
  /** Draw calls issued for it, in total. */
  drawCalls: number;
  /** Draws that put a new picture on its canvas (a progressive draw may add work and show nothing new). */
  pictures: number;
}

export interface RendererStats {
  /** Animation frames in which at least one widget was drawn. */
  frames: number;
  /** Draw calls issued in total. */
  drawCalls: number;
  perWidget: Record<string, WidgetStats>;
  /** WebGL contexts this renderer created (1 once anything was drawn, whatever the widget count). */
  contexts: number;
  contextLosses: number;
  contextRestores: number;
  /** Shader programs currently compiled (one per distinct define set in use). */
  programs: number;
  /** Milliseconds spent in the last frame that drew, drawing and blitting. */
  lastFrameMs: number;
  /** Milliseconds spent in the clients' draws in total (issuing them; the GPU may finish later). */
  drawMs: number;
  /** Milliseconds spent in drawImage in total: the copies, plus the wait for the GPU to finish. */
  blitMs: number;
}

/**
 * Give the client's canvas the backing size it is drawn at; true if that changed it (which
 * clears it: the draw that follows must be copied even if it says it has nothing new).
 */
function fitCanvas(state: ClientState): boolean {
  const canvas = state.client.canvas;
  const w = Math.max(1, state.width);
  const h = Math.max(1, state.height);
  if (canvas.width === w && canvas.height === h) return false;
  canvas.width = w;
  canvas.height = h;
  state.ctx = null; // resizing resets the 2D context state; fetch it again
  return true;
}

function newWidgetStats(): WidgetStats {
  return { frames: 0, drawCalls: 0, pictures: 0 };
}

interface ClientState {
  readonly client: RenderClient;
  ctx: CanvasRenderingContext2D | null;
  dirty: boolean;
  /** undefined until the IntersectionObserver has reported once. */
  visible: boolean | undefined;
  width: number;
  height: number;
}

export class PageRenderer {
  readonly stats: RendererStats = {
    // Keyed by element ids, which the page chooses: no prototype, so id="__proto__" is a key.
    frames: 0,
    drawCalls: 0,
    perWidget: Object.create(null) as Record<string, WidgetStats>,
    contexts: 0,
    contextLosses: 0,
    contextRestores: 0,
    programs: 0,
    lastFrameMs: 0,
    drawMs: 0,
    blitMs: 0,
  };
  private gl: THREE.WebGLRenderer | null = null;
  private glCanvas: HTMLCanvasElement | null = null;
  private contextLost = false;
  /** The browser gave no WebGL2 context: nothing is drawn, and every widget says why. */
  private unavailable = false;
  private readonly states = new Map<RenderClient, ClientState>();
  private readonly byCanvas = new Map<Element, ClientState>();
  private frameRequest = 0;
  private hiddenRecheck: ReturnType<typeof setTimeout> | 0 = 0;
  /** Where the next frame starts, after one the budget cut short. */
  private resumeFrom: ClientState | null = null;
  private idleWaiters: (() => void)[] = [];
  private readonly restoreListeners = new Set<(renderer: THREE.WebGLRenderer) => void>();
  private readonly contextListeners = new Set<(state: ContextState) => void>();
  private contextState: ContextState = 'ok';
  private goneTimer: ReturnType<typeof setTimeout> | 0 = 0;
  private readonly intersection: IntersectionObserver;
  private readonly resize: ResizeObserver;

  constructor() {
    this.intersection = new IntersectionObserver((entries) => this.onIntersect(entries), {
      rootMargin: VISIBILITY_MARGIN,
    });
    this.resize = new ResizeObserver((entries) => this.onResize(entries));
    this.watchDevicePixelRatio();
    // A printed lesson shows every widget, not only those the reader scrolled to.
    window.addEventListener('beforeprint', () => this.drawForPrint());
    // Every picture reads the canvas theme as it draws: a new page mode draws them all again.
    onCanvasThemeChange(() => this.invalidateAll());
  }

  /**
   * Draw every widget that has a size and is waiting to be drawn, in view or not: the print
   * (which starts after this event, in the same task) then has every picture. A progressive
   * picture prints as far as it got.
   */
  private drawForPrint(): void {
    if (this.contextLost || !this.ensureRenderer()) return;
    for (const state of this.states.values()) {
      if (state.dirty && state.width > 0 && state.height > 0 && !hiddenByStyle(state.client.canvas)) this.drawClient(state);
    }
  }

  /**
   * Whether there is a working context to use now: makes the renderer on first use; false while
   * the context is lost, or where the browser offers no WebGL2 (the page is then told once).
   * Ask before `renderer` outside a draw.
   */
  hasContext(): boolean {
    return !this.contextLost && this.ensureRenderer();
  }

  /** The shared three.js renderer (created on first use; throws without WebGL2: see hasContext). */
  get renderer(): THREE.WebGLRenderer {
    return this.gl ?? this.createRenderer();
  }

  get isContextLost(): boolean {
    return this.contextLost;
  }

  register(client: RenderClient): ClientHandle {
    const state: ClientState = { client, ctx: null, dirty: true, visible: undefined, width: 0, height: 0 };
    this.states.set(client, state);
    this.byCanvas.set(client.canvas, state);
    this.stats.perWidget[client.renderId] ??= newWidgetStats();
    this.intersection.observe(client.canvas);
    this.resize.observe(client.canvas);
    return {
      invalidate: () => this.invalidate(state),
      snapshot: (width, height) => this.snapshot(state, width, height),
      dispose: () => this.unregister(state),
    };
  }

  /** Called after a lost context came back (programs and textures are re-created lazily by three.js). */
  onContextRestored(listener: (renderer: THREE.WebGLRenderer) => void): () => void {
    this.restoreListeners.add(listener);
    return () => this.restoreListeners.delete(listener);
  }

  /** Told whenever the context is lost, gives up coming back, or works again. */
  onContextState(listener: (state: ContextState) => void): () => void {
    this.contextListeners.add(listener);
    return () => this.contextListeners.delete(listener);
  }

  get context(): ContextState {
    return this.contextState;
  }

  /**
   * Give up on a lost context: a new three.js renderer on a new canvas (a new WebGL context),
   * then what a restore does (every scene's GPU work again, every widget redrawn).
   */
  retry(): void {
    if (!this.contextLost) return;
    const old = this.gl;
    this.gl = null;
    this.glCanvas = null;
    old?.dispose();
    this.contextLost = false;
    this.contextBack(this.createRenderer());
  }

  /** Drop the stats of a widget that left the page for good (the key comes back if it returns). */
  forget(renderId: string): void {
    if ([...this.states.keys()].some((c) => c.renderId === renderId)) return;
    delete this.stats.perWidget[renderId];
  }

  /** Mark every client dirty (after a context restore, say). */
  invalidateAll(): void {
    for (const s of this.states.values()) s.dirty = true;
    this.schedule();
  }

  /**
   * Resolves once every registered widget has been seen by the visibility observer and nothing
   * in view is waiting to be drawn: the page is idle. For tests.
   */
  idle(): Promise<void> {
    return new Promise((resolve) => {
      this.idleWaiters.push(resolve);
      this.checkIdle();
    });
  }

  private unregister(state: ClientState): void {
    this.intersection.unobserve(state.client.canvas);
    this.resize.unobserve(state.client.canvas);
    this.states.delete(state.client);
    this.byCanvas.delete(state.client.canvas);
    this.shrinkSharedCanvas();
    this.checkIdle();
  }

  /** The shared drawing buffer back to the largest widget still on the page (1 x 1 for none). */
  private shrinkSharedCanvas(): void {
    const canvas = this.glCanvas;
    if (!canvas || !this.gl || this.contextLost) return;
    let w = 1;
    let h = 1;
    for (const s of this.states.values()) {
      w = Math.max(w, s.width);
      h = Math.max(h, s.height);
    }
    if (canvas.width > w || canvas.height > h) this.gl.setSize(Math.min(canvas.width, w), Math.min(canvas.height, h), false);
  }

  private invalidate(state: ClientState): void {
    state.dirty = true;
    if (state.visible) this.schedule();
  }

  private schedule(): void {
    if (this.frameRequest || this.contextLost) return;
    const waiting = [...this.states.values()].filter(isWaiting);
    if (waiting.some(isDrawable)) this.frameRequest = requestAnimationFrame(() => this.frame());
    else if (waiting.length) this.recheckHidden();
  }

  /** Style changes fire no event: look again, now and then, while a dirty widget is hidden. */
  private recheckHidden(): void {
    if (this.hiddenRecheck) return;
    this.hiddenRecheck = setTimeout(() => {
      this.hiddenRecheck = 0;
      this.schedule();
    }, HIDDEN_RECHECK_MS);
  }

  private frame(): void {
    this.frameRequest = 0;
    if (this.contextLost || !this.ensureRenderer()) return;
    const start = performance.now();
    let drew = false;
    // Take turns: a frame cut short by the budget goes on, next frame, from the widget it reached.
    const states = [...this.states.values()];
    const first = Math.max(0, states.indexOf(this.resumeFrom!));
    this.resumeFrom = null;
    for (let i = 0; i < states.length; i++) {
      const state = states[(first + i) % states.length]!;
      if (!isDrawable(state)) continue;
      if (drew && performance.now() - start > FRAME_BUDGET_MS) {
        this.resumeFrom = state;
        break;
      }
      this.drawClient(state);
      drew = true;
    }
    if (drew) {
      this.stats.frames++;
      this.stats.lastFrameMs = performance.now() - start;
      this.stats.programs = this.gl?.info.programs?.length ?? 0;
    }
    this.schedule(); // what the budget left for later
    this.checkIdle();
  }

  /**
   * One draw of the client at another size, copied out (a PNG export at twice the resolution):
   * the same draw call a frame makes, so the picture is the widget's own. The client is then
   * drawn again at its own size, since its draw may have sized its targets to this one.
   */
  private snapshot(state: ClientState, width: number, height: number): HTMLCanvasElement | null {
    if (this.contextLost || !this.ensureRenderer()) return null;
    const s = Math.min(1, MAX_BACKING_PX / Math.max(width, height, 1));
    const w = Math.max(1, Math.round(width * s));
    const h = Math.max(1, Math.round(height * s));
    const renderer = this.renderer;
    const canvas = this.glCanvas!;
    if (canvas.width < w || canvas.height < h) renderer.setSize(Math.max(canvas.width, w), Math.max(canvas.height, h), false);
    renderer.setViewport(0, 0, w, h);
    renderer.setScissor(0, 0, w, h);
    renderer.setScissorTest(true);
    state.client.draw(renderer, w, h);
    const out = document.createElement('canvas');
    out.width = w;
    out.height = h;
    out.getContext('2d')?.drawImage(canvas, 0, canvas.height - h, w, h, 0, 0, w, h);
    this.invalidate(state);
    return out;
  }

  private drawClient(state: ClientState): void {
    const { width: w, height: h, client } = state;
    const renderer = this.renderer;
    const canvas = this.glCanvas!;
    if (canvas.width < w || canvas.height < h) {
      // Grow only: reallocating the drawing buffer for every widget size would thrash.
      renderer.setSize(Math.max(canvas.width, w), Math.max(canvas.height, h), false);
    }
    renderer.setViewport(0, 0, w, h);
    renderer.setScissor(0, 0, w, h);
    renderer.setScissorTest(true);
    renderer.info.reset();
    // Clean before the draw, so that a draw which asks for another frame (progressive work)
    // stays dirty and is drawn again: its invalidate() lands after this line.
    state.dirty = false;
    const start = performance.now();
    const resized = fitCanvas(state);
    const shown = client.draw(renderer, w, h) !== false || resized;
    const calls = renderer.info.render.calls;
    state.ctx ??= client.canvas.getContext('2d', { alpha: false });
    const t0 = performance.now();
    this.stats.drawMs += t0 - start;
    // GL's viewport origin is bottom-left; in image rows the rectangle is the bottom h rows.
    if (shown) state.ctx?.drawImage(canvas, 0, canvas.height - h, w, h, 0, 0, w, h);
    this.stats.blitMs += performance.now() - t0;
    this.stats.drawCalls += calls;
    this.stats.perWidget[client.renderId] ??= newWidgetStats();
    const per = this.stats.perWidget[client.renderId]!;
    per.frames++;
    per.drawCalls += calls;
    if (shown) per.pictures++;
  }

  private onIntersect(entries: IntersectionObserverEntry[]): void {
    for (const entry of entries) {
      const state = this.byCanvas.get(entry.target);
      if (state) state.visible = entry.isIntersecting;
    }
    this.schedule();
    this.checkIdle();
  }

  private onResize(entries: ResizeObserverEntry[]): void {
    for (const entry of entries) {
      const state = this.byCanvas.get(entry.target);
      if (!state) continue;
      const [w, h] = backingSize(entry);
      if (w === state.width && h === state.height) continue;
      // The backing store follows at the next draw (fitCanvas), in the task that fills it:
      // resizing a canvas clears it, and a clear left for a later frame shows as a blank frame.
      state.width = w;
      state.height = h;
      state.dirty = true;
    }
    this.schedule();
    this.checkIdle();
  }

  /**
   * A devicePixelRatio change (zoom, moving to another screen) does not resize the CSS box, so
   * re-observe every canvas: the observer then reports each once more and backingSize re-reads
   * the ratio.
   */
  private watchDevicePixelRatio(): void {
    const watch = () => {
      const mq = matchMedia(`(resolution: ${window.devicePixelRatio}dppx)`);
      mq.addEventListener(
        'change',
        () => {
          for (const s of this.states.values()) {
            this.resize.unobserve(s.client.canvas);
            this.resize.observe(s.client.canvas);
          }
          watch();
        },
        { once: true },
      );
    };
    watch();
  }

  private checkIdle(): void {
    if (!this.idleWaiters.length) return;
    const states = [...this.states.values()];
    const settled = states.every((s) => s.visible !== undefined && !isDrawable(s));
    const busy = this.frameRequest !== 0 || (!settled && !this.contextLost && !this.unavailable);
    if (busy) return;
    const waiters = this.idleWaiters;
    this.idleWaiters = [];
    for (const w of waiters) w();
  }

  private contextBack(renderer: THREE.WebGLRenderer): void {
    clearTimeout(this.goneTimer);
    for (const l of this.restoreListeners) l(renderer);
    this.setContextState('ok');
    this.invalidateAll();
  }

  private setContextState(state: ContextState): void {
    if (state === this.contextState) return;
    this.contextState = state;
    if (state === 'lost') console.warn('[pbr] The WebGL context was lost; waiting for the browser to restore it.');
    if (state === 'gone') console.warn(`[pbr] The WebGL context has not come back after ${CONTEXT_RESTORE_WAIT_MS / 1000} s; the widgets offer a retry.`);
    for (const l of this.contextListeners) l(state);
  }

  /**
   * Whether there is a renderer to draw with: the first call makes it; without WebGL2 the page
   * is told once ('unavailable') and every later call says no at once.
   */
  private ensureRenderer(): boolean {
    if (this.unavailable) return false;
    if (this.gl) return true;
    try {
      this.createRenderer();
      return true;
    } catch (e) {
      this.unavailable = true;
      console.warn(`[pbr] No WebGL2 here (${e instanceof Error ? e.message : String(e)}); the widgets' pictures are off, their numbers and plots still work.`);
      this.setContextState('unavailable');
      this.checkIdle();
      return false;
    }
  }

  private createRenderer(): THREE.WebGLRenderer {
    const canvas = document.createElement('canvas');
    canvas.width = 1;
    canvas.height = 1;
    // Asked for here, not by three.js: without WebGL2 three.js logs an error and throws, and a
    // page without WebGL is a case to handle (a message on each widget), not an error.
    const context = canvas.getContext('webgl2', CONTEXT_ATTRIBUTES);
    if (!context) throw new Error('the browser gave no WebGL2 context');
    const renderer = new THREE.WebGLRenderer({ canvas, context });
    renderer.setPixelRatio(1); // sizes below are device pixels already
    renderer.info.autoReset = false;
    renderer.autoClear = true;
    // GLSL compile errors name shaders/<file>:<line>, not lines of the concatenated source.
    installShaderErrorReporting(renderer);
    canvas.addEventListener('webglcontextlost', () => {
      if (canvas !== this.glCanvas) return; // a renderer given up by retry()
      this.contextLost = true;
      this.stats.contextLosses++;
      if (this.frameRequest) cancelAnimationFrame(this.frameRequest);
      this.frameRequest = 0;
      this.setContextState('lost');
      this.goneTimer = setTimeout(() => this.setContextState('gone'), CONTEXT_RESTORE_WAIT_MS);
      this.checkIdle();
    });
    canvas.addEventListener('webglcontextrestored', () => {
      if (canvas !== this.glCanvas) return;
      // three.js has already re-initialised its state in its own listener (added first).
      this.contextLost = false;
      this.stats.contextRestores++;
      this.contextBack(renderer);
    });
    this.gl = renderer;
    this.glCanvas = canvas;
    this.stats.contexts++;
    return renderer;
  }
}

/** Dirty, in view and of some size: drawn in the next frame unless its style hides it. */
function isWaiting(s: ClientState): boolean {
  return s.dirty && s.visible === true && s.width > 0 && s.height > 0;
}

function isDrawable(s: ClientState): boolean {
  return isWaiting(s) && !hiddenByStyle(s.client.canvas);
}

/**
 * `visibility: hidden` or zero opacity on the canvas or an ancestor: in view for the
 * IntersectionObserver, but nothing a person can see.
 */
function hiddenByStyle(canvas: HTMLCanvasElement): boolean {
  return canvas.checkVisibility?.({ opacityProperty: true, visibilityProperty: true }) === false;
}

/**
 * CSS content size x devicePixelRatio. (Not the 'device-pixel-content-box': Chromium's device
 * emulation reports it in unscaled pixels, 200 where devicePixelRatio 2 makes the box 400.)
 */
function backingSize(entry: ResizeObserverEntry): [number, number] {
  const dpr = window.devicePixelRatio || 1;
  const w = Math.round(entry.contentRect.width * dpr);
  const h = Math.round(entry.contentRect.height * dpr);
  const s = Math.min(1, MAX_BACKING_PX / Math.max(w, h, 1));
  return [Math.round(w * s), Math.round(h * s)];
}

declare global {
  interface Window {
    __pbrRenderer?: PageRenderer;
  }
}

let pageRenderer: PageRenderer | null = null;

/** The page's one renderer. */
export function getPageRenderer(): PageRenderer {
  if (!pageRenderer) {
    pageRenderer = new PageRenderer();
    window.__pbrRenderer = pageRenderer;
  }
  return pageRenderer;
}
