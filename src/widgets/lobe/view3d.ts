/**
 * The 3D view of <pbr-lobe>: the lobe over the hemisphere (src/plots/lobe3d.ts) as a three.js
 * surface (src/gl/lobe3d/scene.ts) drawn by the page's one renderer. It rebuilds its mesh only
 * when the lobe's parameters or scale change (not for a comparison model or a picked light,
 * which it does not show), and asks the renderer for a draw only then or when the camera moves:
 * zero draws while idle. It registers with the page renderer only while it is shown (a 2D-only
 * lobe makes no WebGL context), so it keeps its own registration rather than the base's
 * RendererHandle, which follows the element's connection; like RendererHandle, it tells its
 * element about the shared context while registered (the lost-context message and its retry).
 * Its GL part (the page renderer, three.js, the scene) is imported when it is first shown, so a
 * page of 2D lobes loads no three.js.
 */
import type { ChangeSource } from '../../state/schema';
import type { WebGLRenderer } from 'three';
import type { ClientHandle, ContextState, PageRenderer, RenderClient } from '../../gl/core/renderer';
import type { Lobe3dScene } from '../../gl/lobe3d/scene';
import { RELEASE_DELAY_MS } from '../base/release';
import type { ReactiveControllerHost } from '@lit/reactive-element';
import { DEFAULT_CAMERA } from '../../gl/lobe3d/constants';
import type { CanvasTheme } from '../../gl/core/canvasTheme';
import { colorMapCss } from '../../color/colorMaps';
import { followCanvasTheme } from '../base/canvas-theme';
import { buildLobeMesh, signedIncidenceAngle, type LobeMesh } from '../../plots/lobe3d';
import { RAD_TO_DEG, type LobePlot } from '../../plots/lobe-plot';
import { installOrbitKeys, installOrbitPointer, type OrbitTarget } from './interaction';
import { view3dLabel, type LobeView, type LobeViewState } from './readout';

/** Camera elevation range: from just above the surface to straight down the normal. */
const ORBIT_ELEVATION_RANGE: [number, number] = [-10, 89];

export interface Lobe3dState {
  /** direction of the mesh vertex of largest total value (lobe frame, n = +z) and its value */
  peak: { direction: [number, number, number]; value: number; polarDeg: number; azimuthDeg: number };
  /** signed angle of the peak vertex in the plane of incidence (deg), NaN if it is out of that plane */
  peakIncidenceDeg: number;
  rows: number;
  cols: number;
  camera: { azimuth: number; elevation: number };
  label: string;
  /** times the scene's mesh was rebuilt */
  rebuilds: number;
}

/** What the view needs of its element: the stats key it extends, where the context's state goes, and its lifecycle (the key follows the page's mode while connected). */
export interface Lobe3dOwner extends ReactiveControllerHost {
  readonly renderId: string;
  contextStateChanged(state: ContextState): void;
  /** The reader (or a state link) turned the camera. */
  cameraChanged(camera: readonly [number, number], source: ChangeSource): void;
}

/** The view's GL part, loaded the first time a 3D view is shown (one import per page). */
interface LobeGl {
  readonly page: PageRenderer;
  readonly scene: Lobe3dScene;
}

let glModules: Promise<[typeof import('../../gl/core/renderer'), typeof import('../../gl/lobe3d/scene')]> | null = null;

function loadGl(): Promise<LobeGl> {
  glModules ??= Promise.all([import('../../gl/core/renderer'), import('../../gl/lobe3d/scene')]);
  return glModules.then(([renderer, scene]) => ({ page: renderer.getPageRenderer(), scene: new scene.Lobe3dScene() }));
}

/** Wrap an angle in degrees into [-180, 180). */
function wrapAzimuth(deg: number): number {
  return ((((deg + 180) % 360) + 360) % 360) - 180;
}

export class Lobe3dView implements LobeView, RenderClient, OrbitTarget {
  readonly canvas: HTMLCanvasElement;
  /** Key in the page renderer's stats: the element's renderId and "-3d" (set when shown). */
  renderId = '';
  private gl: LobeGl | null = null;
  private glLoading = false;
  private enabled = false;
  private handle: ClientHandle | null = null;
  private mesh: LobeMesh | null = null;
  private key = '';
  private last: { plot: LobePlot; state: LobeViewState } | null = null;
  private azimuth = DEFAULT_CAMERA[0];
  private elevation = DEFAULT_CAMERA[1];
  private rebuilds = 0;
  private releaseTimer: ReturnType<typeof setTimeout> | undefined;
  private unlistenContext: (() => void) | null = null;

  /** `host` holds the canvas; `owner` is the element (its renderId, and where context messages go). */
  constructor(
    private readonly host: HTMLElement,
    private readonly owner: Lobe3dOwner,
  ) {
    this.canvas = host.querySelector('canvas')!;
    followCanvasTheme(owner, (theme) => paintKey3d(host, theme));
    installOrbitPointer(this.canvas, this);
    installOrbitKeys(this.canvas, this);
  }

  /**
   * Show (and register with the page renderer) or hide (and unregister; RELEASE_DELAY_MS later,
   * if still hidden, the scene gives its GPU buffers back).
   */
  setEnabled(on: boolean): void {
    this.enabled = on;
    this.host.hidden = !on;
    clearTimeout(this.releaseTimer);
    if (on && !this.gl) {
      if (this.last) this.render(this.last.plot, this.last.state);
      this.loadGl();
      return;
    }
    const gl = this.gl;
    if (!gl) return;
    if (!on) {
      this.releaseTimer = setTimeout(() => {
        gl.scene.dispose();
        gl.page.forget(this.renderId);
      }, RELEASE_DELAY_MS);
    }
    if (on && !this.handle) {
      this.renderId = `${this.owner.renderId}-3d`;
      this.handle = gl.page.register(this);
      this.followContext(true);
      if (this.last) this.render(this.last.plot, this.last.state);
      this.handle.invalidate();
    } else if (!on && this.handle) {
      this.handle.dispose();
      this.handle = null;
      this.followContext(false);
    }
  }

  /** Import the GL part (once), then show the view if it is still to be shown. */
  private loadGl(): void {
    if (this.glLoading) return;
    this.glLoading = true;
    void loadGl().then((gl) => {
      gl.scene.setCamera(this.azimuth, this.elevation);
      if (this.mesh) gl.scene.setMesh(this.mesh);
      this.gl = gl;
      if (this.enabled) this.setEnabled(true);
    });
  }

  /**
   * While shown, tell the owner the shared context's state, now and at each change; hidden, the
   * view uses no GL, so 'ok' (a 2D-only lobe has nothing to say about the context).
   */
  private followContext(on: boolean): void {
    this.unlistenContext?.();
    this.unlistenContext = null;
    const page = this.gl!.page;
    const tell = (state: ContextState) => this.owner.contextStateChanged(state);
    if (on) this.unlistenContext = page.onContextState(tell);
    tell(on ? page.context : 'ok');
  }

  render(plot: LobePlot, state: LobeViewState): void {
    this.last = { plot, state };
    if (!this.enabled) return; // off: build when shown
    const p = plot.main.params;
    const key = JSON.stringify([p.material, p.lobe, p.thetaV, p.quantity, p.channel, state.scale]);
    if (key === this.key) return;
    this.key = key;
    // The mesh is plain TypeScript: built (and described) while the GL part may still be loading.
    this.mesh = buildLobeMesh(p, state.scale);
    this.gl?.scene.setMesh(this.mesh);
    this.rebuilds++;
    this.describe();
    this.handle?.invalidate();
  }

  /** RenderClient: draw with the shared renderer (called by src/gl/core/renderer.ts). */
  draw(renderer: WebGLRenderer, width: number, height: number): void {
    this.gl!.scene.draw(renderer, width, height);
  }

  state(): Lobe3dState | null {
    const m = this.mesh;
    if (!m) return null;
    const d = m.peak.direction;
    return {
      peak: {
        direction: [d[0], d[1], d[2]],
        value: m.peak.value,
        polarDeg: Math.acos(Math.min(1, d[2])) * RAD_TO_DEG,
        azimuthDeg: Math.atan2(d[1], d[0]) * RAD_TO_DEG,
      },
      peakIncidenceDeg: signedIncidenceAngle(d) * RAD_TO_DEG,
      rows: m.rows,
      cols: m.cols,
      camera: { azimuth: this.azimuth, elevation: this.elevation },
      label: this.canvas.getAttribute('aria-label') ?? '',
      rebuilds: this.rebuilds,
    };
  }

  /** The camera: azimuth and elevation, degrees. */
  get camera(): [number, number] {
    return [this.azimuth, this.elevation];
  }

  /** Put the camera at an azimuth and elevation (wrapped and clamped as an orbit is). */
  setCamera(azimuth: number, elevation: number, source: ChangeSource): void {
    this.orbit(azimuth - this.azimuth, elevation - this.elevation, source);
  }

  /** OrbitTarget: turn the camera (azimuth wraps, elevation stays in its range). */
  orbit(dAzimuth: number, dElevation: number, source: ChangeSource): void {
    const [lo, hi] = ORBIT_ELEVATION_RANGE;
    const az = wrapAzimuth(this.azimuth + dAzimuth);
    const el = Math.min(hi, Math.max(lo, this.elevation + dElevation));
    if (az === this.azimuth && el === this.elevation) return;
    this.azimuth = az;
    this.elevation = el;
    this.gl?.scene.setCamera(az, el);
    this.describe();
    this.handle?.invalidate();
    this.owner.cameraChanged([az, el], source);
  }

  private describe(): void {
    if (!this.mesh || !this.last) return;
    const camera = { azimuth: this.azimuth, elevation: this.elevation };
    this.canvas.setAttribute('aria-label', view3dLabel(this.last.plot, this.last.state, this.mesh, camera));
  }
}

/** The 3D key's swatches, in the colours the scene draws in `theme` (CSSOM, no inline style in the markup). */
function paintKey3d(host: HTMLElement, theme: CanvasTheme): void {
  const hex = (c: number) => `#${c.toString(16).padStart(6, '0')}`;
  const paint = (cls: string, background: string) => {
    const swatch = host.querySelector<HTMLElement>(`.${cls}`);
    if (swatch) swatch.style.background = background;
  };
  for (const k of ['normal', 'view', 'mirror'] as const) paint(`key-${k}`, hex(theme.arrows[k]));
  paint('key-surface', colorMapCss(theme.surface));
}
