/**
 * <pbr-furnace>: the white furnace test. Spheres (a row of roughness values times a column of
 * metallic values) in an environment of radiance 1 in every direction, rendered on the GPU twice,
 * side by side: the ground truth, by Monte Carlo integration of the shader's own BRDF
 * (progressive: a batch of samples per frame into an RGBA32F sum, the count shown, then it
 * stops), and the fast path, split-sum LUT plus energy compensation. A sphere that reflects all
 * the light it receives reads 1 and vanishes into the background.
 *
 * Attributes (each also a property; see src/state/furnace.ts):
 *   roughness="0.05 0.25 0.5 0.75 1"  up to 8 values in [0, 1] (the columns)
 *   metallic="1"                      up to 4 values in [0, 1] (the rows)
 *   albedo="#ffffff"  geometry="schlick-ggx|smith-separable|smith-height-correlated"
 *   multi-scatter (boolean)  view="image|heat-map"  samples="512"  resolution="49"  label="..."
 * Bad values are clamped or refused with a visible message and a console warning.
 *
 * `readout` holds the numbers (read back from the float targets): spheres[] with
 * { roughness, metallic, albedo, compensated, truth: { centre, min, max }, fast: { ... } } of
 * the reflected energy (luminance of L_out); `ready` resolves once the ground truth has all its
 * samples; `pixelValues(i)` gives sphere i pixel by pixel with each pixel's n.v.
 *
 * Keyboard on the focused picture: arrows select a sphere (its numbers are announced), H toggles
 * the heat map, M toggles multiple-scattering compensation. A click selects the sphere under the
 * pointer and reports that pixel.
 */
import * as THREE from 'three';
import type { WebGLRenderer } from 'three';
import type { GeometryModel, Vec3 } from '../brdf/index';
import { getPageRenderer, type ClientHandle, type RenderClient } from '../gl/core/renderer';
import { FurnaceView, type FurnaceViewMode } from '../gl/furnace/view';
import {
  canvasLayout, cellRect, cellSize, chooseArrangement, spherePixels, sphereStats, sphereValues,
  type Arrangement, type CanvasLayout, type EnergyStats, type TargetSize, spherePixelNormal, sphereRadius,
  luminanceAt, texelOffset,
} from '../gl/furnace/layout';
import { FURNACE_SCHEMA, type FurnaceScalarName, type FurnaceScalars } from '../state/furnace';
import { check } from '../state/schema';
import { heatGradientCss, heatTicks } from '../gl/furnace/heatmap';
import { BACKGROUND } from '../gl/material/view';
import { hexToLinear } from '../color/srgb';
import { ParamStore, attributeToName, formatValue, type ChangeSource } from '../state/schema';
import { renderMessageBox, schemaControl, unknownAttributes, type Control } from './controls';

/** Wall time one frame's batch of ground-truth samples aims at (the rest of the page stays responsive). */
const BATCH_TARGET_MS = 30;
/** First batch (it also pays for the shader compile, so it is small), and the largest. */
const FIRST_BATCH = 4;
const MAX_BATCH = 1024;

type ListName = 'roughness' | 'metallic';

export interface SphereReadout {
  roughness: number;
  metallic: number;
  /** sRGB hex, as the attribute */
  albedo: string;
  /** multiple-scattering compensation on */
  compensated: boolean;
  /** reflected energy of the ground truth (so far, see `samples`) */
  truth: EnergyStats;
  /** reflected energy of the fast path */
  fast: EnergyStats;
}

export interface FurnaceReadout {
  spheres: SphereReadout[];
  geometry: GeometryModel;
  multiScatter: boolean;
  view: FurnaceViewMode;
  /** Sample pairs per pixel in the ground truth so far, and when it stops. */
  samples: number;
  targetSamples: number;
  converged: boolean;
  /** Target pixels per sphere cell (odd). */
  cell: number;
}

export interface SpherePixelValues {
  NdotV: number[];
  truth: number[];
  fast: number[];
}

const NAME_BY_ATTRIBUTE = attributeToName(FURNACE_SCHEMA);
const LIST_ATTRIBUTES: readonly ListName[] = ['roughness', 'metallic'];
const CONTROLLED: readonly FurnaceScalarName[] = ['multiScatter', 'view', 'geometry', 'albedo'];
let instanceCounter = 0;

export class PbrFurnace extends HTMLElement implements RenderClient {
  static readonly observedAttributes = [...NAME_BY_ATTRIBUTE.keys(), ...LIST_ATTRIBUTES, 'label'];

  readonly canvas: HTMLCanvasElement;
  private readonly store = new ParamStore(FURNACE_SCHEMA);
  private readonly lists: Record<ListName, number[]> = {
    roughness: [...FURNACE_SCHEMA.roughness.default],
    metallic: [...FURNACE_SCHEMA.metallic.default],
  };
  private readonly listMessages = new Map<ListName, string>();
  private attributeMessage: string | null = null;
  private readonly view3d = new FurnaceView();
  private readonly root: ShadowRoot;
  private readonly els: {
    stage: HTMLElement; overlay: HTMLElement; selection: HTMLElement; caption: HTMLElement; progress: HTMLElement;
    progressBar: HTMLProgressElement; live: HTMLElement; legend: HTMLElement; messages: HTMLElement; controls: HTMLElement;
    numbers: HTMLTableSectionElement; pick: HTMLElement;
  };
  private readonly controls = new Map<FurnaceScalarName, Control>();
  private handle: ClientHandle | null = null;
  private unlistenRestore: (() => void) | null = null;
  private readonly autoId: string;
  private arrangement: Arrangement = 'stacked';
  private layout: CanvasLayout;
  // GPU state mirrored here
  private configDirty = true;
  private fastDone = false;
  private batch = FIRST_BATCH;
  private truthData: Float32Array | null = null;
  private fastData: Float32Array | null = null;
  private size: TargetSize | null = null;
  private samplesRead = 0;
  private waiters: (() => void)[] = [];
  private selected = -1;
  /** A person changed a setting: announce when the new ground truth is complete (not on page load). */
  private announceCompletion = false;
  private readonly hostResize: ResizeObserver;

  constructor() {
    super();
    this.autoId = `pbr-furnace-${++instanceCounter}`;
    this.root = this.attachShadow({ mode: 'open' });
    this.root.innerHTML = `<style>${STYLES}</style>
      <figure class="frame">
        <div class="stage">
          <canvas tabindex="0" role="img" aria-describedby="help"></canvas>
          <div class="overlay" aria-hidden="true"></div>
          <div class="selection" hidden></div>
        </div>
        <figcaption class="caption" hidden></figcaption>
        <div class="legend" hidden aria-label="Heat map scale"></div>
        <p class="progress"><span></span> <progress max="1" value="0" aria-label="Ground-truth samples"></progress></p>
        <p class="pick" hidden></p>
        <p class="sr-only live" aria-live="polite"></p>
        <div class="messages" role="status" hidden><ul></ul></div>
        <div class="controls"></div>
        <table class="numbers">
          <caption>Reflected energy (1 = all the light; centre of the sphere, and its range over the sphere)</caption>
          <thead><tr><th scope="col">Roughness</th><th scope="col">Metallic</th>
            <th scope="col">Ground truth, centre</th><th scope="col">Ground truth, range</th>
            <th scope="col">Fast path, centre</th><th scope="col">Fast path, range</th></tr></thead>
          <tbody></tbody>
        </table>
        <p id="help" class="sr-only">Arrow keys select a sphere and read its numbers; H switches the heat map;
          M switches multiple-scattering compensation. Click a sphere to read the pixel under the pointer.</p>
      </figure>`;
    const q = <T extends Element>(sel: string) => this.root.querySelector(sel) as T;
    this.canvas = q<HTMLCanvasElement>('canvas');
    this.els = {
      stage: q('.stage'), overlay: q('.overlay'), selection: q('.selection'), caption: q('.caption'),
      progress: q('.progress span'), progressBar: q('progress'), live: q('.live'), legend: q('.legend'),
      messages: q('.messages'), controls: q('.controls'), numbers: q('tbody'), pick: q('.pick'),
    };
    this.layout = canvasLayout(this.lists.roughness.length, this.lists.metallic.length, this.arrangement);
    this.store.onChange((c) => this.onParamChange(c.name as FurnaceScalarName, c.source));
    this.store.onMessages(() => this.renderMessages());
    this.hostResize = new ResizeObserver(() => this.updateArrangement());
    this.buildControls();
    this.buildLegend();
    this.installKeyboard();
    this.installPointer();
    this.relayout();
  }

  get renderId(): string {
    return this.id || this.autoId;
  }

  /** The numbers shown, from the float targets as last read back. */
  get readout(): FurnaceReadout {
    const p = this.store.values;
    const spheres: SphereReadout[] = [];
    const size = this.size;
    this.forEachSphere((column, row) => {
      const blank: EnergyStats = { centre: Number.NaN, min: Number.NaN, max: Number.NaN };
      const truth = size && this.truthData && this.samplesRead > 0 ? sphereStats(this.truthData, size, column, row, 1 / this.samplesRead) : blank;
      const fast = size && this.fastData && this.fastDone ? sphereStats(this.fastData, size, column, row, 1) : blank;
      spheres.push({
        roughness: this.lists.roughness[column]!, metallic: this.lists.metallic[row]!, albedo: p.albedo,
        compensated: p.multiScatter, truth, fast,
      });
    });
    return {
      spheres, geometry: p.geometry, multiScatter: p.multiScatter, view: p.view,
      samples: this.samplesRead, targetSamples: p.samples, converged: this.converged, cell: cellSize(p.resolution),
    };
  }

  /** Sphere `index` (row-major: roughness fastest) pixel by pixel: n.v, ground truth, fast path. */
  pixelValues(index: number): SpherePixelValues | null {
    const size = this.size;
    const columns = this.lists.roughness.length;
    if (!size || !this.truthData || !this.fastData || index < 0 || index >= columns * this.lists.metallic.length) return null;
    const column = index % columns;
    const row = Math.floor(index / columns);
    return {
      NdotV: spherePixels(size.cell).map((px) => px.NdotV),
      truth: sphereValues(this.truthData, size, column, row, 1 / Math.max(1, this.samplesRead)),
      fast: sphereValues(this.fastData, size, column, row, 1),
    };
  }

  /** Resolves once the ground truth has every sample of the current settings (the widget must be in view). */
  get ready(): Promise<void> {
    if (this.converged) return Promise.resolve();
    return new Promise((resolve) => this.waiters.push(resolve));
  }

  /** Messages currently shown for bad input. */
  get messages(): string[] {
    const out = this.store.allMessages();
    for (const name of LIST_ATTRIBUTES) {
      const m = this.listMessages.get(name);
      if (m) out.push(m);
    }
    if (this.attributeMessage) out.push(this.attributeMessage);
    return out;
  }

  get roughness(): number[] {
    return [...this.lists.roughness];
  }
  set roughness(value: unknown) {
    this.setList('roughness', value, 'property');
  }
  get metallic(): number[] {
    return [...this.lists.metallic];
  }
  set metallic(value: unknown) {
    this.setList('metallic', value, 'property');
  }

  connectedCallback(): void {
    this.checkUnknownAttributes();
    this.hostResize.observe(this);
    const page = getPageRenderer();
    this.handle ??= page.register(this);
    this.unlistenRestore ??= page.onContextRestored(() => {
      // The float targets' contents are gone: start the ground truth and the fast path again.
      this.view3d.restart();
      this.fastDone = false;
      this.samplesRead = 0;
      this.batch = FIRST_BATCH;
    });
    this.handle.invalidate();
  }

  disconnectedCallback(): void {
    this.hostResize.unobserve(this);
    this.handle?.dispose();
    this.handle = null;
    this.unlistenRestore?.();
    this.unlistenRestore = null;
  }

  attributeChangedCallback(attr: string, _old: string | null, value: string | null): void {
    if (attr === 'label') {
      this.els.caption.textContent = value ?? '';
      this.els.caption.hidden = !value;
      this.renderText();
      return;
    }
    if (attr === 'roughness' || attr === 'metallic') {
      if (value === null) {
        this.listMessages.delete(attr);
        this.setList(attr, [...FURNACE_SCHEMA[attr].default], 'attribute');
      } else {
        this.setList(attr, value, 'attribute');
      }
      return;
    }
    const name = NAME_BY_ATTRIBUTE.get(attr) as FurnaceScalarName | undefined;
    if (!name) return;
    if (value === null) {
      this.store.clearMessage(name);
      this.store.set(name, FURNACE_SCHEMA[name].default, 'attribute');
    } else {
      this.store.set(name, value, 'attribute');
    }
  }

  // ---- drawing (RenderClient) ---------------------------------------------------------------

  private get converged(): boolean {
    return !this.configDirty && this.fastDone && this.samplesRead >= this.store.values.samples;
  }

  draw(renderer: WebGLRenderer, width: number, height: number): void {
    const p = this.store.values;
    if (this.configDirty) {
      this.view3d.configure({
        roughness: this.lists.roughness, metallic: this.lists.metallic, albedo: hexToLinear(p.albedo) as Vec3,
        geometry: p.geometry, multiScatter: p.multiScatter, cell: cellSize(p.resolution),
      });
      this.size = this.view3d.size;
      this.configDirty = false;
      this.fastDone = false;
      this.samplesRead = 0;
      this.batch = FIRST_BATCH;
    }
    if (!this.fastDone) {
      this.view3d.renderFast(renderer);
      this.fastData = this.view3d.readFast(renderer, this.fastData ?? undefined);
      this.fastDone = true;
    }
    const remaining = p.samples - this.view3d.samples;
    if (remaining > 0) {
      const count = Math.min(this.batch, remaining);
      const t0 = performance.now();
      this.view3d.accumulate(renderer, count);
      // The read-back waits for the GPU, so the time includes the batch's work.
      this.truthData = this.view3d.readTruth(renderer, this.truthData ?? undefined);
      this.samplesRead = this.view3d.samples;
      this.batch = nextBatch(count, performance.now() - t0);
    }
    this.view3d.composite(renderer, width, height, this.layout, p.view, new THREE.Color(BACKGROUND));
    this.renderText();
    if (this.converged) {
      const waiters = this.waiters;
      this.waiters = [];
      if (this.announceCompletion && remaining > 0) this.announce(`Ground truth complete: ${p.samples} samples per pixel.`);
      this.announceCompletion = false;
      for (const w of waiters) w();
    } else {
      // Ask for another frame for the next batch (the renderer marks a client clean before its
      // draw, so an invalidate() from inside draw() keeps it dirty).
      this.handle?.invalidate();
    }
  }

  // ---- state --------------------------------------------------------------------------------

  private setList(name: ListName, raw: unknown, source: ChangeSource): void {
    const result = check(FURNACE_SCHEMA[name], raw, this.lists[name]);
    const had = this.listMessages.get(name);
    if (result.message) {
      if (result.message !== had) console.warn(`[pbr] ${result.message}`);
      this.listMessages.set(name, result.message);
    } else {
      this.listMessages.delete(name);
    }
    if (had !== result.message) this.renderMessages();
    if (!result.ok) return;
    const before = this.lists[name].join(' ');
    this.lists[name] = result.value;
    if (result.value.join(' ') === before) return;
    this.selected = Math.min(this.selected, this.sphereCount() - 1);
    this.restart();
    this.relayout();
    this.dispatchChange(name, [...result.value], source);
  }

  private onParamChange(name: FurnaceScalarName, source: ChangeSource): void {
    this.syncControl(name);
    if (name === 'view') {
      this.els.legend.hidden = this.store.values.view !== 'heat-map';
      this.handle?.invalidate();
      this.renderText();
    } else if (name === 'samples') {
      // More samples continue the sum; fewer stop it (the sum keeps what it has).
      this.handle?.invalidate();
      this.renderText();
    } else {
      this.restart();
    }
    this.dispatchChange(name, this.store.values[name], source);
  }

  private dispatchChange(name: string, value: unknown, source: ChangeSource): void {
    if (source !== 'attribute' && source !== 'property') this.announceCompletion = true;
    if (!this.isConnected) return;
    this.dispatchEvent(new CustomEvent('change', { bubbles: true, composed: true, detail: { name, value, source } }));
  }

  private restart(): void {
    this.configDirty = true;
    this.samplesRead = 0;
    this.els.pick.hidden = true;
    this.handle?.invalidate();
    this.renderText();
  }

  private sphereCount(): number {
    return this.lists.roughness.length * this.lists.metallic.length;
  }

  private forEachSphere(fn: (column: number, row: number, index: number) => void): void {
    const columns = this.lists.roughness.length;
    for (let row = 0; row < this.lists.metallic.length; row++)
      for (let column = 0; column < columns; column++) fn(column, row, row * columns + column);
  }

  // ---- layout and text ----------------------------------------------------------------------

  private updateArrangement(): void {
    const width = this.els.stage.getBoundingClientRect().width || this.getBoundingClientRect().width;
    const arrangement = chooseArrangement(this.lists.roughness.length, width);
    if (arrangement !== this.arrangement) {
      this.arrangement = arrangement;
      this.relayout();
      this.handle?.invalidate();
    }
    this.els.stage.style.setProperty('--cell-px', `${(width / this.layout.width).toFixed(1)}px`);
  }

  /** Canvas aspect and the positions of the DOM labels for the current grid and arrangement. */
  private relayout(): void {
    const layout = canvasLayout(this.lists.roughness.length, this.lists.metallic.length, this.arrangement);
    this.layout = layout;
    this.canvas.style.aspectRatio = `${layout.width} / ${layout.height}`;
    const pct = (x: number, total: number) => `${((100 * x) / total).toFixed(3)}%`;
    const place = (el: HTMLElement, r: { x: number; y: number; w: number; h: number }) => {
      el.style.left = pct(r.x, layout.width);
      el.style.top = pct(r.y, layout.height);
      el.style.width = pct(r.w, layout.width);
      el.style.height = pct(r.h, layout.height);
    };
    const nodes: HTMLElement[] = [];
    layout.panels.forEach((panel, k) => {
      const title = document.createElement('div');
      title.className = `title panel-${k}`;
      place(title, panel.title);
      nodes.push(title);
      this.forEachSphere((column, row, index) => {
        const cell = cellRect(layout, k, column, row);
        const label = document.createElement('div');
        label.className = `value panel-${k}`;
        label.dataset.index = String(index);
        place(label, { x: cell.x, y: cell.y + 1, w: 1, h: layout.pitch.y - 1 });
        nodes.push(label);
      });
    });
    this.els.overlay.replaceChildren(...nodes);
    this.placeSelection();
    this.updateArrangementCss();
    this.renderText();
  }

  private updateArrangementCss(): void {
    const width = this.els.stage.getBoundingClientRect().width;
    if (width > 0) this.els.stage.style.setProperty('--cell-px', `${(width / this.layout.width).toFixed(1)}px`);
  }

  private placeSelection(): void {
    const box = this.els.selection;
    if (this.selected < 0 || this.selected >= this.sphereCount()) {
      box.hidden = true;
      return;
    }
    const columns = this.lists.roughness.length;
    const column = this.selected % columns;
    const row = Math.floor(this.selected / columns);
    const a = cellRect(this.layout, 0, column, row);
    const pct = (x: number, total: number) => `${((100 * x) / total).toFixed(3)}%`;
    // One outline per panel would need two boxes; the first panel's cell carries it, the text names both.
    box.style.left = pct(a.x, this.layout.width);
    box.style.top = pct(a.y, this.layout.height);
    box.style.width = pct(1, this.layout.width);
    box.style.height = pct(1, this.layout.height);
    box.hidden = false;
  }

  private renderText(): void {
    const p = this.store.values;
    const r = this.readout;
    const titles = this.els.overlay.querySelectorAll<HTMLElement>('.title');
    const sampleText = `${r.samples} of ${r.targetSamples} samples`;
    titles[0] && (titles[0].textContent = `Ground truth: Monte Carlo, ${sampleText}`);
    titles[1] && (titles[1].textContent = `Fast path: split-sum LUT${p.multiScatter ? ' + Kulla-Conty' : ', single scattering'}`);
    const rows = this.lists.metallic.length;
    for (const el of this.els.overlay.querySelectorAll<HTMLElement>('.value')) {
      const index = Number(el.dataset.index);
      const s = r.spheres[index];
      if (!s) continue;
      const stats = el.classList.contains('panel-0') ? s.truth : s.fast;
      el.textContent = `r ${fmtList(s.roughness)}${rows > 1 ? ` m ${fmtList(s.metallic)}` : ''}: ${energy(stats.centre)}`;
    }
    this.els.progress.textContent = r.converged
      ? `Ground truth: ${r.samples} samples per pixel (complete).`
      : `Ground truth: ${r.samples} of ${r.targetSamples} samples per pixel…`;
    this.els.progressBar.value = r.targetSamples > 0 ? Math.min(1, r.samples / r.targetSamples) : 0;
    this.renderNumbers(r);
    const label = this.getAttribute('label');
    const description = describe(p, r, this.lists, this.arrangement);
    this.canvas.setAttribute('aria-label', label ? `${label}. ${description}` : description);
  }

  private renderNumbers(r: FurnaceReadout): void {
    const body = this.els.numbers;
    const rows = r.spheres.map((s, index) => {
      const tr = document.createElement('tr');
      if (index === this.selected) tr.className = 'selected';
      const cells = [fmtList(s.roughness), fmtList(s.metallic), energy(s.truth.centre), range(s.truth), energy(s.fast.centre), range(s.fast)];
      cells.forEach((text, k) => {
        const cell = document.createElement(k === 0 ? 'th' : 'td');
        if (k === 0) (cell as HTMLTableCellElement).scope = 'row';
        cell.textContent = text;
        tr.append(cell);
      });
      return tr;
    });
    body.replaceChildren(...rows);
  }

  private announce(text: string): void {
    this.els.live.textContent = text;
  }

  private sphereSentence(index: number): string {
    const s = this.readout.spheres[index];
    if (!s) return '';
    return `Roughness ${fmtList(s.roughness)}, metallic ${fmtList(s.metallic)}: ground truth ${energy(s.truth.centre)} at the centre `
      + `(${range(s.truth)} over the sphere), fast path ${energy(s.fast.centre)} (${range(s.fast)}).`;
  }

  private select(index: number, announce: boolean): void {
    const count = this.sphereCount();
    if (count === 0) return;
    this.selected = ((index % count) + count) % count;
    this.placeSelection();
    this.renderNumbers(this.readout);
    if (announce) this.announce(this.sphereSentence(this.selected));
  }

  private renderMessages(): void {
    renderMessageBox(this.els.messages, this.messages);
  }

  private checkUnknownAttributes(): void {
    const known = new Set<string>(PbrFurnace.observedAttributes);
    const unknown = unknownAttributes(this, PbrFurnace.observedAttributes);
    const message = unknown.length
      ? `${unknown.join(', ')} ${unknown.length > 1 ? 'are not attributes' : 'is not an attribute'} of <pbr-furnace> (it takes ${[...known].join(', ')}); ignored.`
      : null;
    if (message !== this.attributeMessage) {
      this.attributeMessage = message;
      if (message) console.warn(`[pbr] ${message}`);
      this.renderMessages();
    }
  }

  // ---- controls -------------------------------------------------------------------------------

  private buildControls(): void {
    const host = this.els.controls;
    for (const name of CONTROLLED) host.append(this.controlFor(name));
  }

  private controlFor(name: FurnaceScalarName): HTMLElement {
    const control = schemaControl(this.store, name, 'c', (value) => this.fromControl(name, value));
    this.controls.set(name, control);
    return control.row;
  }

  private fromControl(name: FurnaceScalarName, value: unknown): void {
    this.store.set(name, value, 'control');
    this.syncControl(name);
  }

  private syncControl(name: FurnaceScalarName): void {
    this.controls.get(name)?.sync();
  }

  private buildLegend(): void {
    const legend = this.els.legend;
    const bar = document.createElement('div');
    bar.className = 'bar';
    bar.style.background = heatGradientCss();
    const ticks = document.createElement('div');
    ticks.className = 'ticks';
    for (const t of heatTicks()) {
      const span = document.createElement('span');
      span.textContent = t.label;
      span.style.left = `${(100 * t.position).toFixed(1)}%`;
      ticks.append(span);
    }
    const title = document.createElement('p');
    title.textContent = '|1 − L| per pixel (log scale): dark = all the light reflected, bright = energy lost or created';
    legend.append(title, bar, ticks);
  }

  // ---- keyboard and pointer ---------------------------------------------------------------------

  private installKeyboard(): void {
    this.canvas.addEventListener('keydown', (e) => {
      const columns = this.lists.roughness.length;
      const start = this.selected < 0 ? 0 : this.selected;
      let handled = true;
      switch (e.key) {
        case 'ArrowRight': this.select(this.selected < 0 ? 0 : start + 1, true); break;
        case 'ArrowLeft': this.select(this.selected < 0 ? 0 : start - 1, true); break;
        case 'ArrowDown': this.select(this.selected < 0 ? 0 : start + columns, true); break;
        case 'ArrowUp': this.select(this.selected < 0 ? 0 : start - columns, true); break;
        case 'h': case 'H':
          this.store.set('view', this.store.values.view === 'heat-map' ? 'image' : 'heat-map', 'keyboard');
          this.announce(this.store.values.view === 'heat-map' ? 'Heat map of |1 − L| shown.' : 'Image shown.');
          break;
        case 'm': case 'M':
          this.store.set('multiScatter', !this.store.values.multiScatter, 'keyboard');
          this.announce(`Multiple-scattering compensation ${this.store.values.multiScatter ? 'on' : 'off'}.`);
          break;
        case 'Escape': this.selected = -1; this.placeSelection(); this.renderNumbers(this.readout); break;
        default: handled = false;
      }
      if (handled) e.preventDefault();
    });
  }

  private installPointer(): void {
    this.canvas.addEventListener('click', (e) => {
      const rect = this.canvas.getBoundingClientRect();
      if (!rect.width || !rect.height) return;
      const hit = this.hitTest(((e.clientX - rect.left) / rect.width) * this.layout.width, ((e.clientY - rect.top) / rect.height) * this.layout.height);
      if (!hit) return;
      this.select(hit.index, false);
      this.els.pick.textContent = hit.text;
      this.els.pick.hidden = false;
      this.announce(hit.text);
    });
  }

  /** The sphere pixel under a canvas point (in layout units), with its values. */
  private hitTest(ux: number, uy: number): { index: number; text: string } | null {
    const layout = this.layout;
    const size = this.size;
    for (let k = 0; k < layout.panels.length; k++) {
      const cells = layout.panels[k]!.cells;
      const column = Math.floor((ux - cells.x) / layout.pitch.x);
      const row = Math.floor((uy - cells.y) / layout.pitch.y);
      if (column < 0 || row < 0 || column >= layout.columns || row >= layout.rows) continue;
      const fx = ux - cells.x - column * layout.pitch.x;
      const fy = uy - cells.y - row * layout.pitch.y;
      if (fx > 1 || fy > 1) continue;
      const index = row * layout.columns + column;
      const s = this.readout.spheres[index]!;
      if (!size) return { index, text: this.sphereSentence(index) };
      const x = Math.min(size.cell - 1, Math.floor(fx * size.cell));
      const y = Math.min(size.cell - 1, Math.floor((1 - fy) * size.cell));
      const px = spherePixelNormal(x, y, size.cell);
      if (!px || !this.truthData || !this.fastData) {
        return { index, text: `Roughness ${fmtList(s.roughness)}, metallic ${fmtList(s.metallic)}: that point is the environment (radiance 1), not the sphere (radius ${sphereRadius(size.cell).toFixed(1)} px).` };
      }
      const offset = texelOffset(size, column, row, x, y);
      const truth = luminanceAt(this.truthData, offset, 1 / Math.max(1, this.samplesRead));
      const fast = luminanceAt(this.fastData, offset, 1);
      return {
        index,
        text: `Roughness ${fmtList(s.roughness)}, metallic ${fmtList(s.metallic)}, pixel at n·v ${px.NdotV.toFixed(3)}: `
          + `ground truth ${energy(truth)}, fast path ${energy(fast)} (difference ${(fast - truth).toFixed(4)}).`,
      };
    }
    return null;
  }
}

// Properties: one getter/setter per scalar parameter, all through the validating store.
export interface PbrFurnace extends Omit<FurnaceScalars, never> {}
for (const name of Object.keys(FURNACE_SCHEMA) as FurnaceScalarName[]) {
  Object.defineProperty(PbrFurnace.prototype, name, {
    configurable: true,
    enumerable: true,
    get(this: PbrFurnace) {
      return (this as unknown as { store: ParamStore<typeof FURNACE_SCHEMA> }).store.values[name];
    },
    set(this: PbrFurnace, value: unknown) {
      (this as unknown as { store: ParamStore<typeof FURNACE_SCHEMA> }).store.set(name, value, 'property');
    },
  });
}

/** The next batch: scaled towards BATCH_TARGET_MS, at most doubling, at least 1. */
export function nextBatch(count: number, ms: number): number {
  const scaled = Math.floor((count * BATCH_TARGET_MS) / Math.max(ms, 1));
  return Math.max(1, Math.min(MAX_BATCH, 2 * count, scaled));
}

const fmtList = (x: number) => String(Math.round(x * 1000) / 1000);
const energy = (x: number) => (Number.isFinite(x) ? x.toFixed(3) : '…');
const range = (s: EnergyStats) => (Number.isFinite(s.min) ? `${s.min.toFixed(3)} to ${s.max.toFixed(3)}` : '…');

/** The canvas's text alternative: follows every setting and the numbers. */
function describe(p: FurnaceScalars, r: FurnaceReadout, lists: Record<ListName, number[]>, arrangement: Arrangement): string {
  const geometry = FURNACE_SCHEMA.geometry.options.find((o) => o.value === p.geometry)?.label ?? p.geometry;
  const count = lists.roughness.length * lists.metallic.length;
  const centres = r.spheres.map((s) => `r ${fmtList(s.roughness)}${lists.metallic.length > 1 ? ` m ${fmtList(s.metallic)}` : ''} ${energy(s.truth.centre)}/${energy(s.fast.centre)}`);
  return [
    `White furnace: ${count} sphere${count === 1 ? '' : 's'}, albedo ${p.albedo}, metallic ${lists.metallic.map(fmtList).join(', ')}, `
      + `roughness ${lists.roughness.map(fmtList).join(', ')}, in an environment of radiance 1`,
    `${geometry}, multiple-scattering compensation ${p.multiScatter ? 'on' : 'off'}`,
    `${arrangement === 'side-by-side' ? 'left' : 'top'}: ground truth (Monte Carlo, ${r.samples} of ${r.targetSamples} samples per pixel); `
      + `${arrangement === 'side-by-side' ? 'right' : 'bottom'}: fast path (split-sum LUT${p.multiScatter ? ' and Kulla-Conty compensation' : ''})`,
    `${formatValue(FURNACE_SCHEMA.view, p.view)} view`,
    `reflected energy at the sphere centres, ground truth/fast path: ${centres.join(', ')}`,
  ].join('; ') + '.';
}

const STYLES = /* css */ `
:host { display: block; margin: 1.25rem 0; color: #1d1f23; font: 14px/1.4 system-ui, sans-serif; --pbr-accent: #1f5fbf; }
:host([hidden]) { display: none; }
[hidden] { display: none !important; }
.frame { margin: 0; display: grid; gap: 0.5rem; }
.stage { position: relative; width: 100%; }
canvas { display: block; width: 100%; border-radius: 6px; background: ${BACKGROUND}; cursor: crosshair; }
canvas:focus-visible { outline: 3px solid var(--pbr-accent); outline-offset: 2px; }
.overlay { position: absolute; inset: 0; pointer-events: none; color: #f3f4f6;
  font-size: clamp(9px, calc(var(--cell-px, 100px) * 0.14), 14px); font-variant-numeric: tabular-nums; }
.overlay > div { position: absolute; display: flex; align-items: center; justify-content: center; white-space: nowrap; overflow: hidden; }
.overlay .title { justify-content: flex-start; font-weight: 600; }
.selection { position: absolute; box-sizing: border-box; border: 3px solid var(--pbr-accent); border-radius: 4px; pointer-events: none;
  box-shadow: 0 0 0 1px #fff; }
.caption { margin: 0; font-size: 13px; color: #33363c; text-align: center; }
.legend { font-size: 12px; color: #33363c; }
.legend p { margin: 0 0 0.2rem; }
.legend .bar { height: 12px; border-radius: 3px; max-width: 420px; }
.legend .ticks { position: relative; height: 1.2em; max-width: 420px; }
.legend .ticks span { position: absolute; transform: translateX(-50%); }
.legend .ticks span:first-child { transform: none; }
.legend .ticks span:last-child { transform: translateX(-100%); }
.progress { margin: 0; font-size: 13px; color: #33363c; display: flex; align-items: center; gap: 0.5rem; }
.progress progress { width: 8rem; accent-color: var(--pbr-accent); }
.pick { margin: 0; font-size: 13px; }
.messages { padding: 0.35rem 0.6rem; border-left: 4px solid #a35200; background: #fff4e5; color: #5c2e00; font-size: 13px; }
.messages ul { margin: 0; padding-left: 1rem; }
.controls { display: flex; flex-wrap: wrap; gap: 0.4rem 1.25rem; align-items: center; }
.row { display: inline-flex; align-items: center; gap: 0.4rem; }
input[type=checkbox] { accent-color: var(--pbr-accent); width: 1rem; height: 1rem; }
input[type=color] { width: 3rem; height: 1.7rem; padding: 1px; }
select { font: inherit; }
input:focus-visible, select:focus-visible { outline: 2px solid var(--pbr-accent); outline-offset: 2px; }
.numbers { border-collapse: collapse; font-size: 13px; font-variant-numeric: tabular-nums; width: 100%; }
.numbers caption { text-align: left; font-weight: 600; padding-bottom: 0.25rem; }
.numbers th, .numbers td { padding: 2px 0.6rem 2px 0; text-align: left; white-space: nowrap; }
.numbers thead th { font-weight: 600; border-bottom: 1px solid #c9ccd2; }
.numbers tbody th { font-weight: 500; }
.numbers tr.selected { background: #e6efff; }
.sr-only { position: absolute; width: 1px; height: 1px; overflow: hidden; clip-path: inset(50%); white-space: nowrap; }
`;

if (!customElements.get('pbr-furnace')) customElements.define('pbr-furnace', PbrFurnace);

declare global {
  interface HTMLElementTagNameMap {
    'pbr-furnace': PbrFurnace;
  }
}
