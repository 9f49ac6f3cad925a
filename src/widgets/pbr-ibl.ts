/**
 * <pbr-ibl>: image-based lighting by the split-sum approximation (Karis 2013), every
 * intermediate on show, measured against a brute-force ground truth and against three.js's own
 * path (MeshStandardMaterial + PMREMGenerator) on the same environment, material and pixels.
 *
 * Views (each its own canvas, drawn by the page's one renderer on demand):
 *   - the split view (split sum | ground truth, or any pair; drag or arrow keys move the line)
 *     and the heat map of |split sum − ground truth| (or three.js's), one shared scale;
 *   - the three images side by side: split sum, ground truth, three.js;
 *   - the pipeline: the environment, the diffuse irradiance (SH, convolution, their difference),
 *     each prefiltered mip with its roughness, the DFG LUT with a hover read-out and the current
 *     pixel's lookup marked.
 * The error table holds RMSE and max over the surface, and the precomputation time, per method;
 * `readout.modes` has the same numbers. Clicking a comparison view picks a pixel.
 *
 * Every parameter of IBL_SCHEMA (src/state/ibl.ts) is an attribute (kebab-case) and a
 * property (camelCase); bad input is clamped or refused with a visible message. `compact` shows
 * the split view and the numbers only; `label` names the widget.
 *
 * Nothing of the IBL pipeline loads or compiles until the element is on the page: the engine is
 * imported dynamically, the environment decoded, then precomputed once per page and shared.
 */
import type { WebGLRenderer } from 'three';
import { alphaFromRoughness, dominantDirectionMix, splitSum, type Vec3 } from '../brdf/index';
import { getPageRenderer, type ClientHandle, type RenderClient } from '../gl/core/renderer';
import {
  COMPARE_SIZE, ENV_CUBE_SIZE, PREFILTER_LEVELS, PREFILTER_MAX_LOD, heatRampCss, levelRoughness, prefilterSamplesAt, roughnessToLod,
} from '../gl/ibl/constants';
import { shIrradiance } from '../gl/ibl/sh9';
import { environmentInfo } from '../gl/ibl/environmentList';
import { IBL_CONTROL_GROUPS, IBL_GROUP_LABELS, IBL_SCHEMA, SAMPLE_PARAMS, type IblParamName, type IblParams } from '../state/ibl';
import type { ModeError } from '../gl/ibl/comparison';
import type { ChangeScope, EngineStatus, IblEngine } from '../gl/ibl/engine';
import { ParamStore, attributeToName, type ChangeSource } from '../state/schema';
import { BACKGROUND } from '../gl/material/view';
import { renderMessageBox, schemaControl, unknownAttributes, type Control } from './controls';

type EngineModule = typeof import('../gl/ibl/engine');
type DisplayModule = typeof import('../gl/ibl/display');
type ProgramsModule = typeof import('../gl/ibl/programs');
type PipelineModule = typeof import('../gl/ibl/pipeline');
type SceneModule = typeof import('../gl/ibl/scene');

interface Modules {
  engine: EngineModule;
  display: DisplayModule;
  programs: ProgramsModule;
  pipeline: PipelineModule;
  scene: SceneModule;
}

let modules: Promise<Modules> | null = null;
function loadModules(): Promise<Modules> {
  modules ??= Promise.all([
    import('../gl/ibl/engine'), import('../gl/ibl/display'), import('../gl/ibl/programs'),
    import('../gl/ibl/pipeline'), import('../gl/ibl/scene'),
  ]).then(([engine, display, programs, pipeline, scene]) => ({ engine, display, programs, pipeline, scene }));
  return modules;
}

type ViewKind = 'split' | 'heat' | 'split-sum' | 'ground-truth' | 'three' | 'environment' | 'irradiance' | 'lut' | `mip-${number}`;
type IrradianceView = 'sh' | 'convolution' | 'difference';
const COMPARISON_VIEWS: readonly ViewKind[] = ['split', 'heat', 'split-sum', 'ground-truth', 'three'];

/** Arrow keys move the split line by this many percent. */
const SPLIT_KEY_STEP = 2;
/** Arrow keys move the LUT cursor by one node in 1 / LUT_KEY_STEPS of the axis. */
const LUT_KEY_STEPS = 32;

export interface PixelReadout {
  /** pixel of the COMPARE_SIZE^2 images, x right, y up from the bottom row */
  x: number;
  y: number;
  NdotV: number;
  roughness: number;
  splitSum: Vec3;
  groundTruth: Vec3;
  three: Vec3 | null;
  /** the GPU LUT at (n.v, roughness), bilinear between its nodes, and the TS quadrature */
  lut: { scale: number; bias: number };
  exact: { scale: number; bias: number };
  /** t of the read direction normalize(mix(R, n, t)) (dominantDirectionMix; null when bending is off) */
  directionMix: number | null;
}

export interface LutCursorReadout {
  NdotV: number;
  roughness: number;
  lut: { scale: number; bias: number };
  exact: { scale: number; bias: number };
}

export interface IblReadout {
  params: IblParams;
  environment: { id: string; label: string; loaded: boolean; error: string | null };
  status: EngineStatus | 'starting';
  /** errors against the ground truth on the same pixels, and precomputation times */
  modes: ModeError[];
  groundTruth: { samples: number; target: number; stdErrorBound: number; mean: number };
  pixels: number;
  heatMax: number;
  timings: Record<string, number>;
  lut: { size: number; source: string } | null;
  mips: { level: number; roughness: number; size: number; samples: number }[];
  pick: PixelReadout | null;
  lutCursor: LutCursorReadout | null;
  /** Page-wide: how often each shared precomputation ran (src/gl/ibl/pipeline.ts pipelineStats). */
  shared: Record<string, number>;
}

/** The comparison images as numbers (tests): linear RGB, row 0 at the bottom, COMPARE_SIZE^2. */
export interface ComparisonImages {
  size: number;
  splitSum: number[];
  groundTruth: number[];
  three: number[] | null;
  /** pixels all views cover (where the errors are measured) */
  mask: boolean[];
}

const ELEMENT_NAMES = ['frame', 'status', 'messages', 'caption', 'errors', 'errorsCaption', 'legend', 'legendMax', 'controls', 'pick',
  'lutReadout', 'lutMarker', 'lutCursor', 'pickMarker', 'mips', 'heatCaption', 'splitCaption', 'threeCaption', 'irradianceLegend'] as const;
type Elements = Record<(typeof ELEMENT_NAMES)[number], HTMLElement>;

const NAME_BY_ATTRIBUTE = attributeToName(IBL_SCHEMA);
const EXTRA_ATTRIBUTES = ['compact', 'label'] as const;
let instanceCounter = 0;

class ViewClient implements RenderClient {
  constructor(readonly renderId: string, readonly canvas: HTMLCanvasElement, private readonly paint: (r: WebGLRenderer, w: number, h: number) => void) {}
  draw(renderer: WebGLRenderer, width: number, height: number): void {
    this.paint(renderer, width, height);
  }
}

export class PbrIbl extends HTMLElement {
  static readonly observedAttributes = [...NAME_BY_ATTRIBUTE.keys(), ...EXTRA_ATTRIBUTES];

  private readonly store = new ParamStore(IBL_SCHEMA);
  private readonly root: ShadowRoot;
  private readonly uid = `ibl${++instanceCounter}`;
  private readonly views = new Map<ViewKind, { client: ViewClient; handle: ClientHandle | null }>();
  private readonly controls = new Map<IblParamName, Control>();
  private readonly els: Elements;
  private mods: Modules | null = null;
  private engine: IblEngine | null = null;
  private irradianceView: IrradianceView = 'sh';
  private pick: { x: number; y: number } | null = null;
  private lutCursor: { NdotV: number; roughness: number } | null = null;
  private attributeMessage: string | null = null;
  private invalidationQueued: ChangeScope | null = null;
  private unlistenRestore: (() => void) | null = null;
  private readyWaiters: (() => void)[] = [];

  constructor() {
    super();
    this.root = this.attachShadow({ mode: 'open' });
    this.root.innerHTML = `<style>${STYLES}</style>${TEMPLATE}`;
    const q = (sel: string): HTMLElement => {
      const el = this.root.querySelector<HTMLElement>(sel);
      if (!el) throw new Error(`pbr-ibl template has no ${sel}`);
      return el;
    };
    this.els = {
      frame: q('.frame'), status: q('.status'), messages: q('.messages'), caption: q('.caption'),
      errors: q('.errors tbody'), errorsCaption: q('.errors caption'), legend: q('.legend'), legendMax: q('.legend .max'),
      controls: q('.controls'), pick: q('.pick'), lutReadout: q('.lut-readout'), lutMarker: q('.lut-marker'),
      lutCursor: q('.lut-cursor'), pickMarker: q('.pick-marker'), mips: q('.mips'), heatCaption: q('.heat figcaption .what'),
      splitCaption: q('.main figcaption .what'), threeCaption: q('.three-caption'), irradianceLegend: q('.irr-legend'),
    };
    (this.root.querySelector('.legend .bar') as HTMLElement).style.background = heatRampCss();
    this.buildViews();
    this.store.onChange((c) => this.onParamChange(c.name as IblParamName, c.source));
    this.store.onMessages(() => this.renderMessages());
    this.buildControls();
    this.installSplitInteraction();
    this.installPicking();
    this.installLutCursor();
    this.installIrradianceToggle();
    this.renderAll();
  }

  get renderId(): string {
    return this.id || this.uid;
  }

  /** Messages shown for bad input. */
  get messages(): string[] {
    const m = this.store.allMessages();
    if (this.attributeMessage) m.push(this.attributeMessage);
    return m;
  }

  get readout(): IblReadout {
    const e = this.engine;
    const p = { ...this.store.values };
    const info = environmentInfo(p.environment);
    const st = e?.state;
    return {
      params: p,
      environment: { id: info.id, label: info.label, loaded: Boolean(e?.image), error: e?.error ?? null },
      status: e?.status ?? 'starting',
      modes: st ? st.modes.map((m) => ({ ...m })) : [],
      groundTruth: { samples: st?.groundTruthSamples ?? 0, target: p.groundTruthSamples, stdErrorBound: st?.groundTruthNoise ?? NaN, mean: st?.groundTruthMean ?? NaN },
      pixels: st?.pixels ?? 0,
      heatMax: st?.heatMax ?? 0,
      timings: st ? { ...st.timings, lut: e?.lut?.ms ?? NaN } : {},
      lut: e?.lut ? { size: e.lut.size, source: e.lut.source } : null,
      mips: this.mipInfo(),
      pick: this.pickReadout(),
      lutCursor: this.lutCursorReadout(),
      shared: this.mods ? { ...this.mods.pipeline.pipelineStats } : {},
    };
  }

  /** The DFG LUT's node values (scale, bias interleaved, row = roughness), as read back; for tests. */
  lutNodesForTest(): Float32Array | null {
    return this.engine?.lutNodes ?? null;
  }

  /** The current images, for tests (null until the split sum has been drawn). */
  comparisonImages(): ComparisonImages | null {
    const e = this.engine;
    if (!e || e.status === 'loading' || e.status === 'precomputing' || e.status === 'error') return null;
    const n = COMPARE_SIZE * COMPARE_SIZE;
    const rgb = (a: Float32Array) => Array.from({ length: 3 * n }, (_, i) => a[4 * Math.floor(i / 3) + (i % 3)]!);
    const gt: number[] = [];
    for (let k = 0; k < n; k++) gt.push(...e.groundTruthAt(k));
    return {
      size: COMPARE_SIZE,
      splitSum: rgb(e.images.splitSum),
      groundTruth: gt,
      three: e.targets.threeReady ? rgb(e.images.three) : null,
      mask: Array.from({ length: n }, (_, k) => e.mask(k)),
    };
  }

  /** Resolves when the ground truth has converged and every image is current. */
  whenConverged(): Promise<void> {
    if (this.engine?.status === 'converged') return Promise.resolve();
    return new Promise((resolve) => this.readyWaiters.push(resolve));
  }

  connectedCallback(): void {
    this.checkUnknownAttributes();
    for (const v of this.views.values()) v.handle ??= getPageRenderer().register(v.client);
    this.unlistenRestore ??= getPageRenderer().onContextRestored(() => this.engine?.contextRestored());
    void loadModules().then((m) => {
      this.mods = m;
      if (!this.isConnected) return;
      this.engine ??= new m.engine.IblEngine({ ...this.store.values }, (scope) => this.onEngineChange(scope));
      this.invalidate('all');
    }, (e: unknown) => {
      this.els.status.textContent = `The IBL pipeline could not load: ${e instanceof Error ? e.message : String(e)}`;
    });
  }

  disconnectedCallback(): void {
    for (const v of this.views.values()) {
      v.handle?.dispose();
      v.handle = null;
    }
    this.unlistenRestore?.();
    this.unlistenRestore = null;
  }

  attributeChangedCallback(attr: string, _old: string | null, value: string | null): void {
    if (attr === 'compact') {
      this.els.frame.classList.toggle('compact', value !== null);
      return;
    }
    if (attr === 'label') {
      this.els.caption.textContent = value ?? '';
      this.els.caption.hidden = !value;
      return;
    }
    const name = NAME_BY_ATTRIBUTE.get(attr) as IblParamName | undefined;
    if (!name) return;
    if (value === null) {
      this.store.clearMessage(name);
      this.store.set(name, IBL_SCHEMA[name].default, 'attribute');
    } else {
      this.store.set(name, value, 'attribute');
    }
  }

  // ---- views --------------------------------------------------------------------------------

  private buildViews(): void {
    const add = (kind: ViewKind, canvas: HTMLCanvasElement) => {
      const client = new ViewClient(`${this.renderId}/${kind}`, canvas, (r, w, h) => this.drawView(kind, r, w, h));
      this.views.set(kind, { client, handle: null });
    };
    for (const c of this.root.querySelectorAll<HTMLCanvasElement>('canvas[data-view]')) add(c.dataset.view as ViewKind, c);
    const mips = this.els.mips;
    for (let m = 0; m < PREFILTER_LEVELS; m++) {
      const fig = document.createElement('figure');
      fig.className = 'mip';
      const canvas = document.createElement('canvas');
      canvas.dataset.view = `mip-${m}`;
      canvas.setAttribute('role', 'img');
      const cap = document.createElement('figcaption');
      fig.append(canvas, cap);
      mips.append(fig);
      add(`mip-${m}`, canvas);
    }
  }

  private invalidate(scope: ChangeScope, kinds?: readonly ViewKind[]): void {
    const targets = kinds ?? (scope === 'all' ? [...this.views.keys()] : COMPARISON_VIEWS);
    for (const k of targets) this.views.get(k)?.handle?.invalidate();
  }

  /**
   * The engine reports changes during a draw, several per frame (each progressive pass, each
   * precomputation stage): they are gathered into one microtask after the frame, which
   * invalidates the views once (widest scope wins) and updates the read-outs once.
   */
  private onEngineChange(scope: ChangeScope): void {
    if (this.invalidationQueued === 'all') return;
    const first = this.invalidationQueued === null;
    this.invalidationQueued = scope;
    if (!first) return;
    queueMicrotask(() => {
      const s = this.invalidationQueued ?? 'comparison';
      this.invalidationQueued = null;
      this.invalidate(s);
      this.renderAll();
      if (this.engine?.status === 'converged') {
        const waiters = this.readyWaiters;
        this.readyWaiters = [];
        for (const w of waiters) w();
      }
    });
  }

  private drawView(kind: ViewKind, renderer: WebGLRenderer, width: number, height: number): void {
    const m = this.mods;
    const e = this.engine;
    if (!m || !e) {
      renderBlank(renderer);
      return;
    }
    e.update(renderer);
    const d = m.display;
    const p = this.store.values;
    const o = { width, height, scene: p.scene, exposure: environmentInfo(p.environment).exposure + p.exposure, toneMapping: p.toneMapping };
    const ready = e.status === 'converging' || e.status === 'converged';
    const env = e.env;
    if (kind === 'environment') {
      if (env) d.drawEquirect(renderer, o, env.equirect);
      else d.drawBlank(renderer);
      return;
    }
    if (!ready || !env) {
      d.drawBlank(renderer);
      return;
    }
    const t = e.targets;
    const gtScale = 1 / Math.max(1, e.state.groundTruthSamples);
    const image = (which: 'split-sum' | 'ground-truth' | 'three') =>
      which === 'split-sum' ? { tex: t.splitSum.texture, scale: 1 }
        : which === 'three' ? { tex: t.three.texture, scale: 1 } : { tex: t.groundTruth.texture, scale: gtScale };
    const pair = (a: 'split-sum' | 'ground-truth' | 'three', b: 'split-sum' | 'ground-truth' | 'three') => {
      const A = image(a);
      const B = image(b);
      return { a: A.tex, scaleA: A.scale, b: B.tex, scaleB: B.scale, mask: t.splitSum.texture };
    };
    const threeNeeded = (k: string) => k.includes('three');
    switch (kind) {
      case 'split': {
        const [a, b] = p.compare.split('/') as ['split-sum' | 'three', 'ground-truth' | 'three'];
        if (threeNeeded(p.compare) && !t.threeReady) d.drawBlank(renderer);
        else d.drawCompare(renderer, o, pair(a, b), p.split / 100);
        return;
      }
      case 'heat':
        if (p.difference === 'three' && !t.threeReady) d.drawBlank(renderer);
        else d.drawHeat(renderer, o, pair(p.difference === 'three' ? 'three' : 'split-sum', 'ground-truth'), e.state.heatMax);
        return;
      case 'split-sum':
      case 'ground-truth':
      case 'three':
        if (kind === 'three' && !t.threeReady) d.drawBlank(renderer);
        else d.drawCompare(renderer, o, pair(kind, kind), 1);
        return;
      case 'irradiance': {
        const cube = env.irradianceCube({ samples: p.irradianceSamples, fis: true });
        if (!cube) d.drawBlank(renderer);
        else d.drawIrradiance(renderer, o, this.irradianceView, env.sh, cube.value, this.irradianceHeatMax(env.sh));
        return;
      }
      case 'lut':
        if (e.lut) d.drawLut(renderer, o, e.lut.texture, e.lut.size);
        else d.drawBlank(renderer);
        return;
      default: {
        const level = Number(kind.slice(4));
        const chain = env.prefilteredChain({ strategy: p.strategy, fis: p.fis, samples: p.prefilterSamples });
        if (chain) d.drawCube(renderer, o, chain.value, level);
        else d.drawBlank(renderer);
      }
    }
  }

  /** Top of the irradiance-difference ramp: 10% of the brightest SH irradiance / pi on a coarse grid. */
  private irradianceHeatMax(sh: readonly Vec3[]): number {
    let max = 0;
    for (let j = 0; j < 16; j++)
      for (let i = 0; i < 32; i++) {
        const phi = ((i + 0.5) / 32 - 0.5) * 2 * Math.PI;
        const lat = ((j + 0.5) / 16 - 0.5) * Math.PI;
        const e = shIrradiance(sh, [Math.cos(lat) * Math.cos(phi), Math.sin(lat), Math.cos(lat) * Math.sin(phi)]);
        max = Math.max(max, Math.max(e[0], e[1], e[2]) / Math.PI);
      }
    return 0.1 * max;
  }

  // ---- state -> DOM ---------------------------------------------------------------------------

  private onParamChange(name: IblParamName, source: ChangeSource): void {
    this.controls.get(name)?.sync();
    this.syncSampleControl(name);
    const displayOnly = ['exposure', 'toneMapping', 'compare', 'split', 'difference'].includes(name);
    if (displayOnly) {
      this.invalidate('all', name === 'split' || name === 'compare' ? ['split'] : name === 'difference' ? ['heat'] : undefined);
    } else {
      if (name === 'environment' || name === 'scene') this.clearPick();
      this.engine?.setParams({ ...this.store.values });
    }
    this.renderAll();
    if (this.isConnected) {
      this.dispatchEvent(new CustomEvent('change', { bubbles: true, composed: true, detail: { name, value: this.store.values[name], source } }));
    }
  }

  private renderAll(): void {
    this.renderStatus();
    this.renderErrors();
    this.renderDescriptions();
    this.renderPick();
    this.renderLutReadout();
    this.renderMips();
  }

  private renderStatus(): void {
    const e = this.engine;
    const p = this.store.values;
    const info = environmentInfo(p.environment);
    let text: string;
    const st = e?.state;
    switch (e?.status ?? 'starting') {
      case 'starting': text = 'Starting the IBL pipeline…'; break;
      case 'loading': text = info.kind === 'exr' ? `Decoding ${info.label}…` : `Generating ${info.label}…`; break;
      case 'error': text = e?.error ?? 'Something went wrong.'; break;
      case 'precomputing': text = `Precomputing ${info.label}: cube map, irradiance, prefiltered mips…`; break;
      case 'converging': text = `Ground truth: ${st?.groundTruthSamples ?? 0} of ${p.groundTruthSamples} samples per pixel${e?.targets.threeReady ? '' : '; three.js’s PMREM next'}…`; break;
      default: text = `Ground truth converged: ${st?.groundTruthSamples ?? 0} samples per pixel.`;
    }
    if (this.els.status.textContent !== text) this.els.status.textContent = text;
    const busy = !e || e.status === 'loading' || e.status === 'precomputing';
    this.els.frame.setAttribute('aria-busy', String(busy));
    this.els.frame.classList.toggle('error', e?.status === 'error');
  }

  private renderErrors(): void {
    const st = this.engine?.state;
    const rows = st?.modes ?? [];
    const names: Record<string, string> = { 'split-sum': 'Split sum (ours)', 'three-pmrem': 'three.js PMREM' };
    const tbody = this.els.errors;
    tbody.replaceChildren(...(rows.length ? rows : [{ name: 'split-sum', rmse: NaN, maxAbsError: NaN, precomputeMs: NaN }, { name: 'three-pmrem', rmse: NaN, maxAbsError: NaN, precomputeMs: NaN }] as ModeError[]).map((m) => {
      const tr = document.createElement('tr');
      tr.dataset.mode = m.name;
      const th = document.createElement('th');
      th.scope = 'row';
      th.textContent = names[m.name] ?? m.name;
      tr.append(th, ...[sig(m.rmse), sig(m.maxAbsError), Number.isFinite(m.precomputeMs) ? `${m.precomputeMs.toFixed(0)} ms` : '…'].map((v) => {
        const td = document.createElement('td');
        td.textContent = v;
        return td;
      }));
      return tr;
    }));
    const n = st?.pixels ?? 0;
    const mean = st?.groundTruthMean;
    this.els.errorsCaption.textContent = n
      ? `Error against the ground truth, linear radiance, over the same ${n} pixels (mean ${sig(mean ?? NaN)}; ${st?.groundTruthSamples} samples per pixel)`
      : 'Error against the ground truth (waiting for the images)';
    this.els.legendMax.textContent = sig(st?.heatMax ?? NaN);
  }

  private renderDescriptions(): void {
    const p = this.store.values;
    const st = this.engine?.state;
    const info = environmentInfo(p.environment);
    const material = `albedo ${p.albedo}, metallic ${p.metallic.toFixed(2)}, roughness ${p.roughness.toFixed(2)}`;
    const scene = `${p.scene === 'floor' ? 'A floor seen at a grazing angle' : 'A sphere'} in ${info.label}, ${material}`;
    const [a, b] = p.compare.split('/');
    const word = (x: string | undefined) => (x === 'split-sum' ? 'split sum' : x === 'three' ? 'three.js' : 'ground truth');
    this.els.splitCaption.textContent = `${word(a)} | ${word(b)}`;
    this.els.heatCaption.textContent = p.difference === 'three' ? '|three.js − ground truth|' : '|split sum − ground truth|';
    const label = (kind: ViewKind, text: string) => this.views.get(kind)?.client.canvas.setAttribute('aria-label', text);
    const samples = `${st?.groundTruthSamples ?? 0} of ${p.groundTruthSamples} ground-truth samples`;
    const own = this.getAttribute('label');
    label('split', `${own ? `${own}. ` : ''}${scene}. Left of the line at ${p.split}%: ${word(a)}; right: ${word(b)} (${samples}). Arrow keys move the line.`);
    label('heat', `Heat map of ${this.els.heatCaption.textContent} over the surface; the brightest colour is ${sig(st?.heatMax ?? NaN)} or more.`);
    label('split-sum', `${scene}, shaded by the split sum.`);
    label('ground-truth', `${scene}, the Monte Carlo ground truth (${samples}).`);
    label('three', `${scene}, shaded by three.js MeshStandardMaterial with PMREMGenerator.`);
    label('environment', `The environment ${info.label} as a latitude-longitude map: ${info.description}`);
    const irr = { sh: 'from 9 spherical-harmonic coefficients', convolution: 'by cosine convolution', difference: 'difference between the SH and convolution irradiance' }[this.irradianceView];
    label('irradiance', this.irradianceView === 'difference' ? `Heat map of the ${irr}.` : `Diffuse irradiance divided by pi, ${irr}, as a latitude-longitude map.`);
    label('lut', 'The DFG lookup table: scale in red, bias in green; n·v increases to the right, roughness upwards. Arrow keys move the cursor.');
    this.els.threeCaption.textContent = this.engine?.targets.threeReady ? 'three.js MeshStandardMaterial + PMREM' : 'three.js (waiting for its PMREM)';
    this.els.irradianceLegend.hidden = this.irradianceView !== 'difference';
  }

  private mipInfo(): { level: number; roughness: number; size: number; samples: number }[] {
    return Array.from({ length: PREFILTER_LEVELS }, (_, m) => ({ level: m, roughness: levelRoughness(m), size: Math.max(1, ENV_CUBE_SIZE >> m), samples: prefilterSamplesAt(m, this.store.values.prefilterSamples) }));
  }

  private renderMips(): void {
    const p = this.store.values;
    const current = roughnessToLod(p.roughness);
    for (const info of this.mipInfo()) {
      const fig = this.els.mips.children[info.level] as HTMLElement | undefined;
      if (!fig) continue;
      const text = `mip ${info.level}: roughness ${info.roughness.toFixed(3)}, ${info.size}², ${info.samples} sample${info.samples === 1 ? '' : 's'}`;
      const cap = fig.querySelector('figcaption')!;
      if (cap.textContent !== text) cap.textContent = text;
      fig.classList.toggle('current', Math.abs(current - info.level) < 1);
      fig.querySelector('canvas')!.setAttribute('aria-label', `Prefiltered environment, mip ${info.level}, filtered for roughness ${info.roughness.toFixed(3)}${info.level === 0 ? ' (the mirror)' : ''}, ${info.size} texels a side.`);
    }
    const lod = this.root.querySelector('.mips-note') as HTMLElement;
    lod.textContent = `This material (roughness ${p.roughness.toFixed(2)}) reads lod = ${PREFILTER_MAX_LOD} r (2 − r) = ${current.toFixed(2)}, between the highlighted mips.`;
  }

  // ---- picking and the LUT --------------------------------------------------------------------

  private pixelAt(canvas: HTMLCanvasElement, clientX: number, clientY: number): { x: number; y: number } {
    const r = canvas.getBoundingClientRect();
    const u = Math.min(0.999999, Math.max(0, (clientX - r.left) / (r.width || 1)));
    const v = Math.min(0.999999, Math.max(0, (clientY - r.top) / (r.height || 1)));
    return { x: Math.floor(u * COMPARE_SIZE), y: Math.floor((1 - v) * COMPARE_SIZE) };
  }

  private installPicking(): void {
    for (const kind of ['heat', 'split-sum', 'ground-truth', 'three'] as const) {
      const canvas = this.views.get(kind)!.client.canvas;
      canvas.addEventListener('click', (e) => this.pickPixel(this.pixelAt(canvas, e.clientX, e.clientY)));
    }
  }

  /** Pick a pixel of the comparison images (x right, y up from the bottom, COMPARE_SIZE^2). */
  pickPixel(px: { x: number; y: number } | null): void {
    this.pick = px;
    this.renderPick();
    this.renderLutReadout();
  }

  clearPick(): void {
    this.pickPixel(null);
  }

  private pickReadout(): PixelReadout | null {
    const e = this.engine;
    const m = this.mods;
    const p = this.store.values;
    if (!e || !m || e.status === 'loading' || e.status === 'error' || e.status === 'precomputing') return null;
    const at = this.pick ?? { x: COMPARE_SIZE >> 1, y: COMPARE_SIZE >> 1 };
    const hit = m.scene.tracePixel(p.scene, at.x, at.y, COMPARE_SIZE, COMPARE_SIZE);
    const k = at.y * COMPARE_SIZE + at.x;
    if (!hit || !e.mask(k)) return null;
    const NdotV = Math.max(0, hit.n[0] * hit.v[0] + hit.n[1] * hit.v[1] + hit.n[2] * hit.v[2]);
    const img = e.images;
    const rgb = (a: Float32Array): Vec3 => [a[4 * k]!, a[4 * k + 1]!, a[4 * k + 2]!];
    const exact = splitSum(NdotV, p.roughness, { geometry: p.geometry });
    return {
      x: at.x, y: at.y, NdotV, roughness: p.roughness,
      splitSum: rgb(img.splitSum), groundTruth: e.groundTruthAt(k), three: e.targets.threeReady ? rgb(img.three) : null,
      lut: this.lutAt(NdotV, p.roughness), exact: { scale: exact.scale, bias: exact.bias },
      directionMix: p.dominantDirection ? dominantDirectionMix(NdotV, p.roughness, { geometry: p.geometry }) : null,
    };
  }

  /** The GPU LUT at (n.v, roughness): bilinear between its nodes i / (N - 1), as the shader reads it. */
  private lutAt(NdotV: number, roughness: number): { scale: number; bias: number } {
    const e = this.engine;
    const nodes = e?.lutNodes;
    const n = e?.lut?.size ?? 0;
    if (!nodes || n < 2) return { scale: NaN, bias: NaN };
    const axis = (t: number): [number, number, number] => {
      const x = Math.min(1, Math.max(0, t)) * (n - 1);
      const i0 = Math.min(n - 2, Math.floor(x));
      return [i0, i0 + 1, x - i0];
    };
    const [i0, i1, fx] = axis(NdotV);
    const [j0, j1, fy] = axis(roughness);
    const at = (i: number, j: number, c: number) => nodes[2 * (j * n + i) + c]!;
    const lerp2 = (c: number) => (at(i0, j0, c) * (1 - fx) + at(i1, j0, c) * fx) * (1 - fy) + (at(i0, j1, c) * (1 - fx) + at(i1, j1, c) * fx) * fy;
    return { scale: lerp2(0), bias: lerp2(1) };
  }

  private lutCursorReadout(): LutCursorReadout | null {
    const c = this.lutCursor;
    if (!c) return null;
    const exact = splitSum(c.NdotV, c.roughness, { geometry: this.store.values.geometry });
    return { ...c, lut: this.lutAt(c.NdotV, c.roughness), exact: { scale: exact.scale, bias: exact.bias } };
  }

  private renderPick(): void {
    const box = this.els.pick;
    const r = this.pickReadout();
    const marker = this.els.pickMarker;
    const lutMarker = this.els.lutMarker;
    if (!r) {
      box.hidden = true;
      marker.hidden = true;
      lutMarker.hidden = true;
      return;
    }
    box.hidden = false;
    marker.hidden = this.pick === null;
    marker.style.left = `${((r.x + 0.5) / COMPARE_SIZE) * 100}%`;
    marker.style.top = `${(1 - (r.y + 0.5) / COMPARE_SIZE) * 100}%`;
    lutMarker.hidden = false;
    lutMarker.style.left = `${r.NdotV * 100}%`;
    lutMarker.style.top = `${(1 - r.roughness) * 100}%`;
    const rows: [string, string][] = [
      ['pixel', `${r.x}, ${r.y}${this.pick ? '' : ' (centre; click a view to pick)'}`],
      ['n·v, roughness', `${r.NdotV.toFixed(3)}, ${r.roughness.toFixed(2)}`],
      ['LUT (scale, bias)', `${r.lut.scale.toFixed(4)}, ${r.lut.bias.toFixed(4)} (exact ${r.exact.scale.toFixed(4)}, ${r.exact.bias.toFixed(4)})`],
      ['prefiltered map read along', r.directionMix === null ? 'R (bending off)'
        : `mix(R, n, t), t = ${r.directionMix.toFixed(3)} (fitted; Filament's α² = ${(alphaFromRoughness(r.roughness) ** 2).toFixed(3)})`],
      ['split sum (r, g, b)', rgbText(r.splitSum)],
      ['ground truth (r, g, b)', rgbText(r.groundTruth)],
      ['three.js (r, g, b)', r.three ? rgbText(r.three) : '…'],
    ];
    const table = document.createElement('table');
    const caption = document.createElement('caption');
    caption.textContent = 'The current pixel (linear radiance); its LUT lookup is marked on the LUT';
    table.append(caption);
    for (const [k, v] of rows) {
      const tr = document.createElement('tr');
      const th = document.createElement('th');
      th.scope = 'row';
      th.textContent = k;
      const td = document.createElement('td');
      td.textContent = v;
      tr.append(th, td);
      table.append(tr);
    }
    box.replaceChildren(table);
  }

  private installLutCursor(): void {
    const canvas = this.views.get('lut')!.client.canvas;
    const set = (NdotV: number, roughness: number) => {
      this.lutCursor = { NdotV: clamp01(NdotV), roughness: clamp01(roughness) };
      this.renderLutReadout();
    };
    canvas.addEventListener('pointermove', (e) => {
      const r = canvas.getBoundingClientRect();
      set((e.clientX - r.left) / (r.width || 1), 1 - (e.clientY - r.top) / (r.height || 1));
    });
    canvas.addEventListener('pointerleave', () => {
      this.lutCursor = null;
      this.renderLutReadout();
    });
    canvas.addEventListener('keydown', (e) => {
      const c = this.lutCursor ?? { NdotV: 0.5, roughness: 0.5 };
      const d = 1 / LUT_KEY_STEPS;
      const moves: Record<string, [number, number]> = { ArrowLeft: [-d, 0], ArrowRight: [d, 0], ArrowUp: [0, d], ArrowDown: [0, -d] };
      const mv = moves[e.key];
      if (!mv) return;
      e.preventDefault();
      set(c.NdotV + mv[0], c.roughness + mv[1]);
    });
    canvas.addEventListener('focus', () => set(this.lutCursor?.NdotV ?? 0.5, this.lutCursor?.roughness ?? 0.5));
  }

  private renderLutReadout(): void {
    const r = this.lutCursorReadout();
    const out = this.els.lutReadout;
    const cursor = this.els.lutCursor;
    if (!r) {
      out.textContent = 'Point at the LUT (or focus it and use the arrow keys) to read it.';
      cursor.hidden = true;
      return;
    }
    cursor.hidden = false;
    cursor.style.left = `${r.NdotV * 100}%`;
    cursor.style.top = `${(1 - r.roughness) * 100}%`;
    out.textContent = `n·v ${r.NdotV.toFixed(3)}, roughness ${r.roughness.toFixed(3)}: scale ${r.lut.scale.toFixed(4)}, bias ${r.lut.bias.toFixed(4)} (exact ${r.exact.scale.toFixed(4)}, ${r.exact.bias.toFixed(4)}).`;
  }

  // ---- controls -----------------------------------------------------------------------------------

  private buildControls(): void {
    const host = this.els.controls;
    host.replaceChildren();
    this.controls.clear();
    for (const [group, names] of Object.entries(IBL_CONTROL_GROUPS)) {
      const fs = document.createElement('fieldset');
      const legend = document.createElement('legend');
      legend.textContent = IBL_GROUP_LABELS[group] ?? group;
      fs.append(legend);
      for (const name of names) {
        const control = (SAMPLE_PARAMS as readonly string[]).includes(name)
          ? this.sampleControl(name as (typeof SAMPLE_PARAMS)[number])
          : schemaControl(this.store, name, this.uid, (v) => this.fromControl(name, v));
        this.controls.set(name, control);
        fs.append(control.row);
      }
      host.append(fs);
    }
  }

  /** A slider over log2 of a sample count (1, 2, 4, ... max), its value text "128 samples". */
  private sampleControl(name: (typeof SAMPLE_PARAMS)[number]): Control {
    const spec = IBL_SCHEMA[name];
    const id = `${this.uid}-${name}`;
    const row = document.createElement('div');
    row.className = 'row number';
    const label = document.createElement('label');
    label.htmlFor = id;
    label.textContent = spec.label;
    if (spec.help) label.title = spec.help;
    const input = document.createElement('input');
    input.type = 'range';
    input.id = id;
    input.min = String(Math.ceil(Math.log2(spec.min)));
    input.max = String(Math.floor(Math.log2(spec.max)));
    input.step = '1';
    input.dataset.param = name;
    const out = document.createElement('output');
    out.htmlFor.add(id);
    input.addEventListener('input', () => this.fromControl(name, 2 ** input.valueAsNumber));
    row.append(label, input, out);
    const sync = () => {
      const v = this.store.values[name];
      input.value = String(Math.round(Math.log2(Math.max(1, v))));
      const text = `${v} sample${v === 1 ? '' : 's'}`;
      input.setAttribute('aria-valuetext', text);
      out.textContent = String(v);
    };
    sync();
    return { row, sync };
  }

  private syncSampleControl(name: IblParamName): void {
    if ((SAMPLE_PARAMS as readonly string[]).includes(name)) this.controls.get(name)?.sync();
  }

  private fromControl(name: IblParamName, value: unknown): void {
    this.store.set(name, value, 'control');
    this.controls.get(name)?.sync();
  }

  private installSplitInteraction(): void {
    const canvas = this.views.get('split')!.client.canvas;
    let dragging: number | null = null;
    const moveTo = (clientX: number) => {
      const r = canvas.getBoundingClientRect();
      this.store.set('split', Math.round(clamp01((clientX - r.left) / (r.width || 1)) * 100), 'pointer');
    };
    canvas.addEventListener('pointerdown', (e) => {
      dragging = e.pointerId;
      canvas.setPointerCapture?.(e.pointerId);
      moveTo(e.clientX);
    });
    canvas.addEventListener('pointermove', (e) => {
      if (dragging === e.pointerId) moveTo(e.clientX);
    });
    const end = (e: PointerEvent) => {
      if (dragging === e.pointerId) dragging = null;
    };
    canvas.addEventListener('pointerup', end);
    canvas.addEventListener('pointercancel', end);
    canvas.addEventListener('keydown', (e) => {
      const step = e.key === 'ArrowLeft' ? -SPLIT_KEY_STEP : e.key === 'ArrowRight' ? SPLIT_KEY_STEP : 0;
      if (!step) return;
      e.preventDefault();
      this.store.set('split', Math.min(100, Math.max(0, this.store.values.split + step)), 'keyboard');
    });
  }

  private installIrradianceToggle(): void {
    for (const input of this.root.querySelectorAll<HTMLInputElement>('.irr-toggle input')) {
      input.name = `${this.uid}-irr`;
      input.id = `${this.uid}-irr-${input.value}`;
      (input.nextElementSibling as HTMLLabelElement).htmlFor = input.id;
      input.checked = input.value === this.irradianceView;
      input.addEventListener('change', () => {
        if (!input.checked) return;
        this.irradianceView = input.value as IrradianceView;
        this.invalidate('all', ['irradiance']);
        this.renderDescriptions();
      });
    }
  }

  private renderMessages(): void {
    renderMessageBox(this.els.messages, this.messages);
  }

  private checkUnknownAttributes(): void {
    const unknown = unknownAttributes(this, PbrIbl.observedAttributes);
    const message = unknown.length ? `${unknown.join(', ')}: not an attribute of <pbr-ibl>; ignored.` : null;
    if (message !== this.attributeMessage) {
      this.attributeMessage = message;
      if (message) console.warn(`[pbr] ${message}`);
      this.renderMessages();
    }
  }
}

// Properties: one getter/setter per schema parameter, all through the validating store.
export interface PbrIbl extends IblParams {}
for (const name of Object.keys(IBL_SCHEMA) as IblParamName[]) {
  Object.defineProperty(PbrIbl.prototype, name, {
    configurable: true,
    enumerable: true,
    get(this: PbrIbl) {
      return (this as unknown as { store: ParamStore<typeof IBL_SCHEMA> }).store.values[name];
    },
    set(this: PbrIbl, value: unknown) {
      (this as unknown as { store: ParamStore<typeof IBL_SCHEMA> }).store.set(name, value, 'property');
    },
  });
}

/** Before the engine module has loaded: the page background, through the shared renderer. */
function renderBlank(renderer: WebGLRenderer): void {
  renderer.setClearColor(BACKGROUND, 1);
  renderer.clear(true, false, false);
}

function clamp01(x: number): number {
  return Math.min(1, Math.max(0, Number.isFinite(x) ? x : 0));
}

function sig(x: number): string {
  if (!Number.isFinite(x)) return '…';
  if (x === 0) return '0';
  const a = Math.abs(x);
  return a >= 1e4 || a < 1e-3 ? x.toExponential(2) : x.toPrecision(3);
}

function rgbText(v: Vec3): string {
  return v.map((c) => sig(c)).join(', ');
}


const TEMPLATE = /* html */ `
<div class="frame" aria-busy="true">
  <p class="caption" hidden></p>
  <p class="status" role="status" aria-live="polite"></p>
  <div class="messages" role="status" hidden><ul></ul></div>
  <section class="compare" aria-label="Split sum against the ground truth">
    <figure class="main">
      <div class="stage">
        <canvas data-view="split" tabindex="0" role="img"></canvas>
        <div class="pick-marker" hidden></div>
      </div>
      <figcaption><span class="what"></span> <span class="hint">(drag or use the arrow keys to move the line)</span></figcaption>
    </figure>
    <figure class="heat">
      <canvas data-view="heat" role="img"></canvas>
      <figcaption><span class="what"></span>
        <span class="legend" aria-hidden="true"><span class="bar"></span><span class="lo">0</span><span class="max"></span></span>
      </figcaption>
    </figure>
  </section>
  <table class="errors"><caption></caption>
    <thead><tr><th scope="col">Method</th><th scope="col">RMSE</th><th scope="col">Max error</th><th scope="col">Precompute</th></tr></thead>
    <tbody></tbody>
  </table>
  <section class="side" aria-label="The three images side by side">
    <figure><canvas data-view="split-sum" role="img"></canvas><figcaption>Split sum (ours)</figcaption></figure>
    <figure><canvas data-view="ground-truth" role="img"></canvas><figcaption>Ground truth (Monte Carlo)</figcaption></figure>
    <figure><canvas data-view="three" role="img"></canvas><figcaption class="three-caption"></figcaption></figure>
  </section>
  <section class="pick" aria-label="Current pixel" hidden></section>
  <details class="pipeline" open>
    <summary>The pipeline, step by step</summary>
    <div class="steps">
      <figure class="wide"><canvas data-view="environment" role="img"></canvas>
        <figcaption>1. The environment (latitude-longitude), as loaded</figcaption></figure>
      <figure class="wide"><canvas data-view="irradiance" role="img"></canvas>
        <figcaption>2. Diffuse irradiance E(n) / π
          <span class="irr-toggle" role="radiogroup" aria-label="Irradiance shown">
            <span><input type="radio" value="sh"><label>SH</label></span>
            <span><input type="radio" value="convolution"><label>convolution</label></span>
            <span><input type="radio" value="difference"><label>difference</label></span>
          </span>
          <span class="irr-legend" hidden>(ramp top: 10% of the brightest irradiance)</span>
        </figcaption></figure>
    </div>
    <h3 class="steps-title">3. The specular prefiltered chain (n = v = R), one mip per roughness</h3>
    <div class="mips"></div>
    <p class="mips-note"></p>
    <div class="lut-box">
      <figure class="lutfig">
        <div class="stage lut-stage">
          <canvas data-view="lut" tabindex="0" role="img"></canvas>
          <div class="lut-marker" hidden title="The current pixel's lookup"></div>
          <div class="lut-cursor" hidden></div>
        </div>
        <figcaption>4. The DFG LUT: n·v → (right), roughness ↑ (up); red = scale A, green = bias B.
          The ring marks the current pixel's lookup.</figcaption>
      </figure>
      <p class="lut-readout" aria-live="polite"></p>
    </div>
  </details>
  <div class="controls"></div>
</div>`;

const STYLES = /* css */ `
:host { display: block; container-type: inline-size; margin: 1.25rem 0; color: #1d1f23; font: 14px/1.4 system-ui, sans-serif; --pbr-accent: #1f5fbf; }
:host([hidden]) { display: none; }
[hidden] { display: none !important; }
.frame { display: grid; gap: 0.75rem; }
.caption { margin: 0; font-weight: 600; }
.status { margin: 0; min-height: 1.4em; font-size: 13px; color: #33363c; }
.frame.error .status { color: #8a1c1c; font-weight: 600; }
.messages { padding: 0.35rem 0.6rem; border-left: 4px solid #a35200; background: #fff4e5; color: #5c2e00; font-size: 13px; }
.messages ul { margin: 0; padding-left: 1rem; }
figure { margin: 0; min-width: 0; }
figcaption { font-size: 13px; color: #33363c; margin-top: 0.25rem; }
canvas { display: block; width: 100%; border-radius: 6px; background: #1c1e22; }
canvas:focus-visible { outline: 3px solid var(--pbr-accent); outline-offset: 2px; }
.compare { display: grid; grid-template-columns: repeat(auto-fit, minmax(min(100%, 220px), 1fr)); gap: 0.75rem; max-width: 660px; }
.compare canvas, .side canvas { aspect-ratio: 1 / 1; }
.main canvas { cursor: ew-resize; touch-action: pan-y; }
.stage { position: relative; }
.pick-marker, .lut-marker, .lut-cursor { position: absolute; width: 12px; height: 12px; margin: -7px 0 0 -7px; border: 2px solid #fff;
  border-radius: 50%; box-shadow: 0 0 0 1.5px #000; pointer-events: none; }
.lut-cursor { border-radius: 0; width: 8px; height: 8px; margin: -5px 0 0 -5px; border-color: #ffd400; }
.hint { color: #555a63; }
.legend { display: inline-grid; grid-template-columns: 7rem auto; grid-template-rows: auto auto; column-gap: 0.4rem; vertical-align: middle; margin-left: 0.4rem; }
.legend .bar { grid-column: 1; height: 0.7rem; border-radius: 2px; }
.legend .lo { grid-column: 1; grid-row: 2; font-size: 12px; }
.legend .max { grid-column: 1; grid-row: 2; justify-self: end; font-size: 12px; }
.errors { border-collapse: collapse; font-variant-numeric: tabular-nums; font-size: 13px; max-width: 760px; }
.errors caption { text-align: left; font-weight: 600; padding-bottom: 0.25rem; }
.errors th, .errors td { padding: 2px 0.8rem 2px 0; text-align: left; }
.errors thead th { border-bottom: 1px solid #c9ccd2; }
.side { display: grid; grid-template-columns: repeat(3, minmax(0, 1fr)); gap: 0.5rem; max-width: 560px; }
.side canvas { cursor: crosshair; }
.pick table { border-collapse: collapse; font-size: 13px; font-variant-numeric: tabular-nums; }
.pick caption { text-align: left; font-weight: 600; padding-bottom: 0.25rem; }
.pick th { text-align: left; font-weight: 500; padding: 1px 0.6rem 1px 0; white-space: nowrap; }
.pipeline summary { font-weight: 600; cursor: pointer; }
.steps { display: grid; grid-template-columns: repeat(auto-fit, minmax(min(100%, 260px), 1fr)); gap: 0.75rem; margin-top: 0.5rem; max-width: 760px; }
.wide canvas { aspect-ratio: 2 / 1; }
.steps-title { font-size: 14px; margin: 0.75rem 0 0.25rem; }
.mips { display: grid; grid-template-columns: repeat(auto-fill, minmax(120px, 1fr)); gap: 0.5rem; max-width: 760px; }
.mips canvas { aspect-ratio: 2 / 1; }
.mip.current canvas { outline: 2px solid #ffd400; outline-offset: 1px; }
.mips-note { font-size: 13px; margin: 0.25rem 0 0; }
.lut-box { display: flex; flex-wrap: wrap; gap: 0.75rem; align-items: flex-start; margin-top: 0.75rem; }
.lutfig { width: min(100%, 240px); }
.lut-stage canvas { aspect-ratio: 1 / 1; cursor: crosshair; }
.lut-readout { font-size: 13px; max-width: 420px; margin: 0; font-variant-numeric: tabular-nums; }
.irr-toggle { display: inline-flex; gap: 0.6rem; margin-left: 0.4rem; }
.irr-toggle span { display: inline-flex; gap: 0.2rem; align-items: center; }
.controls { display: grid; grid-template-columns: repeat(auto-fill, minmax(min(100%, 260px), 1fr)); gap: 0.5rem 1rem; }
fieldset { margin: 0; padding: 0.4rem 0.6rem 0.5rem; border: 1px solid #c9ccd2; border-radius: 6px; min-width: 0; }
legend { padding: 0 0.25rem; font-weight: 600; }
.row { display: grid; grid-template-columns: minmax(6.5rem, 9rem) minmax(4rem, 1fr) minmax(3rem, auto); align-items: center; gap: 0.4rem; min-height: 1.9rem; }
.row.boolean { grid-template-columns: auto 1fr; }
.row.enum { grid-template-columns: minmax(6.5rem, 9rem) minmax(0, 1fr); }
.row.color { grid-template-columns: minmax(6.5rem, 9rem) 3rem minmax(0, 1fr); }
.row output { font-variant-numeric: tabular-nums; font-size: 13px; text-align: right; white-space: nowrap; }
input[type=range] { width: 100%; margin: 0; accent-color: var(--pbr-accent); }
input[type=checkbox], input[type=radio] { accent-color: var(--pbr-accent); }
select { font: inherit; min-width: 0; max-width: 100%; }
.frame.compact .side, .frame.compact .pipeline, .frame.compact .controls, .frame.compact .pick { display: none; }
.compare figure { max-width: 320px; }
@media (prefers-reduced-motion: reduce) { * { transition: none !important; animation: none !important; } }
`;

if (!customElements.get('pbr-ibl')) customElements.define('pbr-ibl', PbrIbl);

declare global {
  interface HTMLElementTagNameMap {
    'pbr-ibl': PbrIbl;
  }
}
