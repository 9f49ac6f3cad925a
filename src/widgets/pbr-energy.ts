/**
 * <pbr-energy>: where single-scattering microfacet BRDFs lose energy. Two plots of a white metal
 * (F = 1): the directional albedo E(n·v) at one roughness, and its cosine-weighted average E_avg
 * against roughness, for each geometry model, single scattering (solid) and with Kulla-Conty
 * compensation (dashed). The lost energy 1 - E of the highlighted model is shaded; hovering or
 * focusing a plot reads every curve out at the nearest plotted point. The headline numbers
 * (1 - ln 2 facing the viewer, about 41% on average at roughness 1) are computed, not typed.
 *
 * Attributes: roughness, geometry (the highlighted model), multi-scatter
 * (highlight the compensated curve), view (both|albedo|average). `readout` holds the numbers;
 * `ready` resolves once every curve is computed (E_avg takes ~1e5 BRDF integrals, done in slices).
 */
import type { GeometryModel } from '../brdf';
import { ParamStore, attributeToName, type ChangeSource } from '../state/schema';
import { ENERGY_SCHEMA, type EnergyValues } from '../state/lobe';
import {
  albedoCurve, averageCurveAsync, energyHeadline, energyKeys, nearestNode, ENERGY_GEOMETRIES,
  type EnergyCurveKey, type EnergyHeadline, type EnergyPoint,
} from '../plots/energy';
import { ENERGY_FRAME, bandPath, linePath, xyScales, type XYScales } from '../plots/cartesian';
import { PLOT_STYLES, fieldset, percent, renderMessages, schemaControl, setAttrs, svgEl, svgPoint, svgText, type Control } from './plot-kit';

type EnergyParamName = keyof typeof ENERGY_SCHEMA & string;
type PanelId = 'albedo' | 'average';

const NAME_BY_ATTRIBUTE = attributeToName(ENERGY_SCHEMA);

/** Nodes of the E(n·v) curves (step 1/64) and of the E_avg(roughness) curves (step 0.05). */
export const ALBEDO_NODES = 65;
export const AVERAGE_NODES = 21;

const GEOMETRY_NAMES: Readonly<Record<GeometryModel, string>> = {
  'schlick-ggx': 'Schlick-GGX',
  'smith-separable': 'separable Smith',
  'smith-height-correlated': 'height-correlated Smith',
};

export function curveName(key: EnergyCurveKey): string {
  return `${GEOMETRY_NAMES[key.geometry]}${key.multiScatter ? ', compensated' : ''}`;
}

const keyId = (k: EnergyCurveKey) => `${k.geometry}/${k.multiScatter ? 'ms' : 'ss'}`;

export interface EnergyCurveReadout extends EnergyCurveKey {
  name: string;
  points: EnergyPoint[];
}

export interface CursorReadout {
  /** n·v (albedo panel) or roughness (average panel) of the node under the cursor */
  x: number;
  values: (EnergyCurveKey & { name: string; y: number })[];
}

export interface EnergyReadout {
  roughness: number;
  geometry: GeometryModel;
  multiScatter: boolean;
  view: EnergyValues['view'];
  /** the highlighted geometry at `roughness`: single scattering and compensated */
  single: EnergyHeadline;
  compensated: EnergyHeadline;
  /** 1 - ln 2, the exact single-scatter E(1) at roughness 1 (shown beside the computed value) */
  oneMinusLn2: number;
  albedo: EnergyCurveReadout[];
  average: EnergyCurveReadout[];
  cursor: Record<PanelId, CursorReadout | null>;
  complete: boolean;
  messages: string[];
}

let instanceCounter = 0;

const nextTask = () => new Promise<void>((resolve) => setTimeout(resolve, 0));

export class PbrEnergy extends HTMLElement {
  static readonly observedAttributes = [...NAME_BY_ATTRIBUTE.keys()];

  private readonly store = new ParamStore(ENERGY_SCHEMA);
  private readonly root: ShadowRoot;
  private readonly uid = `energy${++instanceCounter}`;
  private readonly panels: Record<PanelId, EnergyPanel>;
  private readonly els: { headline: HTMLElement; messages: HTMLElement; controls: HTMLElement; busy: HTMLElement; legend: HTMLElement };
  private readonly controls = new Map<string, Control>();
  private albedoCurves = new Map<string, EnergyPoint[]>();
  private albedoRoughness = NaN;
  /** curves of the previous roughness, drawn until their replacements are computed */
  private staleAlbedo = new Map<string, EnergyPoint[]>();
  private averageCurves = new Map<string, EnergyPoint[]>();
  private headline: { single: EnergyHeadline; compensated: EnergyHeadline } | null = null;
  private job = 0;
  private readyPromise: Promise<void> = Promise.resolve();
  private scheduled = false;
  private pendingChange = false;

  constructor() {
    super();
    this.root = this.attachShadow({ mode: 'open' });
    this.root.innerHTML = `<style>${PLOT_STYLES}</style>
      <div class="frame">
        <p class="headline"></p>
        <div class="panels"></div>
        <ul class="legend"></ul>
        <p class="busy" aria-live="polite"></p>
        <ul class="messages" role="status" hidden></ul>
        <div class="controls"></div>
      </div>`;
    const q = <T extends Element>(sel: string) => this.root.querySelector(sel) as T;
    this.els = { headline: q('.headline'), messages: q('.messages'), controls: q('.controls'), busy: q('.busy'), legend: q('.legend') };
    const host = q<HTMLElement>('.panels');
    this.panels = {
      albedo: new EnergyPanel(host, `${this.uid}-albedo`, 'albedo'),
      average: new EnergyPanel(host, `${this.uid}-average`, 'average'),
    };
    this.store.onChange((c) => this.onParamChange(c.name as EnergyParamName, c.source));
    this.store.onMessages(() => renderMessages(this.els.messages, this.messages));
    this.buildControls();
    this.renderLegend();
  }

  connectedCallback(): void {
    this.schedule();
  }

  disconnectedCallback(): void {
    this.job++; // cancels a running computation
  }

  attributeChangedCallback(attr: string, _old: string | null, value: string | null): void {
    const name = NAME_BY_ATTRIBUTE.get(attr) as EnergyParamName | undefined;
    if (!name) return;
    if (value === null) {
      this.store.clearMessage(name);
      this.store.set(name, ENERGY_SCHEMA[name].default, 'attribute');
    } else {
      this.store.set(name, value, 'attribute');
    }
  }

  /** Resolves when every curve for the current state is computed and drawn. */
  get ready(): Promise<void> {
    // A change during the wait starts a new computation: wait for the latest one.
    return (async () => {
      let p: Promise<void>;
      do {
        p = this.readyPromise;
        await p;
      } while (p !== this.readyPromise || this.scheduled);
    })();
  }

  get messages(): string[] {
    return this.store.allMessages();
  }

  get readout(): EnergyReadout {
    const p = this.store.values;
    const head = this.currentHeadline();
    const curves = (map: Map<string, EnergyPoint[]>) =>
      energyKeys()
        .filter((k) => map.has(keyId(k)))
        .map((k) => ({ ...k, name: curveName(k), points: map.get(keyId(k))! }));
    return {
      roughness: p.roughness,
      geometry: p.geometry,
      multiScatter: p.multiScatter,
      view: p.view,
      single: head.single,
      compensated: head.compensated,
      oneMinusLn2: 1 - Math.LN2,
      albedo: this.albedoRoughness === p.roughness ? curves(this.albedoCurves) : [],
      average: curves(this.averageCurves),
      cursor: { albedo: this.panels.albedo.cursorReadout(), average: this.panels.average.cursorReadout() },
      complete: this.isComplete(),
      messages: this.messages,
    };
  }

  // ---- state and computation -----------------------------------------------------------------

  private highlighted(): EnergyCurveKey {
    return { geometry: this.store.values.geometry, multiScatter: this.store.values.multiScatter };
  }

  private currentHeadline(): { single: EnergyHeadline; compensated: EnergyHeadline } {
    const { roughness, geometry } = this.store.values;
    const h = this.headline;
    if (h && h.single.roughness === roughness && h.single.geometry === geometry) return h;
    this.headline = {
      single: energyHeadline(roughness, { geometry, multiScatter: false }),
      compensated: energyHeadline(roughness, { geometry, multiScatter: true }),
    };
    return this.headline;
  }

  /** Every curve of the shown panels is computed. */
  private isComplete(): boolean {
    const { roughness, view } = this.store.values;
    const n = energyKeys().length;
    const albedo = view === 'average' || (this.albedoRoughness === roughness && this.albedoCurves.size === n);
    return albedo && (view === 'albedo' || this.averageCurves.size === n);
  }

  private onParamChange(name: EnergyParamName, source: ChangeSource): void {
    this.controls.get(name)?.sync();
    if (source === 'control' || source === 'keyboard' || source === 'pointer') this.pendingChange = true;
    this.schedule();
  }

  private schedule(): void {
    if (this.scheduled) return;
    this.scheduled = true;
    queueMicrotask(() => {
      this.scheduled = false;
      this.start();
    });
  }

  /** (Re)start the computation for the current state; curves already known are drawn at once. */
  private start(): void {
    const job = ++this.job;
    const cancelled = () => job !== this.job;
    this.render();
    this.readyPromise = (async () => {
      const { roughness: r, view } = this.store.values;
      // A hidden panel's curves are not computed (they are when it is shown). While new E(n·v)
      // curves are computed, the previous roughness's stay drawn for the models not done yet.
      if (view !== 'average') {
        if (this.albedoRoughness !== r) {
          this.staleAlbedo = new Map([...this.staleAlbedo, ...this.albedoCurves]);
          this.albedoCurves = new Map();
          this.albedoRoughness = r;
        }
        for (const key of energyKeys()) {
          if (this.albedoCurves.has(keyId(key))) continue;
          await nextTask();
          if (cancelled()) return;
          this.albedoCurves.set(keyId(key), albedoCurve(r, key, ALBEDO_NODES));
          this.render();
        }
        this.staleAlbedo = new Map();
      }
      for (const key of energyKeys()) {
        if (view === 'albedo' || this.averageCurves.has(keyId(key))) continue;
        this.setBusy(`Computing E_avg for ${curveName(key)}…`);
        const curve = await averageCurveAsync(key, AVERAGE_NODES, nextTask);
        if (cancelled()) return;
        this.averageCurves.set(keyId(key), curve);
        this.render();
      }
      this.setBusy('');
      if (this.pendingChange) {
        this.pendingChange = false;
        this.dispatchEvent(new CustomEvent('change', { bubbles: true, detail: this.readout }));
      }
    })();
  }

  private setBusy(text: string): void {
    if (this.els.busy.textContent !== text) this.els.busy.textContent = text;
  }

  // ---- rendering -----------------------------------------------------------------------------

  private render(): void {
    const p = this.store.values;
    const hl = this.highlighted();
    this.panels.albedo.setHidden(p.view === 'average');
    this.panels.average.setHidden(p.view === 'albedo');
    this.panels.albedo.render(new Map([...this.staleAlbedo, ...this.albedoCurves]), hl, { roughness: p.roughness, current: null });
    this.panels.average.render(this.averageCurves, hl, { roughness: p.roughness, current: p.roughness });
    this.renderHeadline();
  }

  private renderHeadline(): void {
    const { single, compensated } = this.currentHeadline();
    const r = single.roughness;
    const exact = r === 1 ? ` (at roughness 1 the exact value is 1 − ln 2 = ${percent(1 - Math.LN2, 2)})` : '';
    this.els.headline.innerHTML =
      `A white metal (F = 1) at roughness <strong>${r.toFixed(2)}</strong>, ${GEOMETRY_NAMES[single.geometry]}, single scattering: ` +
      `it reflects <strong class="facing">${percent(single.facing)}</strong> of the light facing the viewer${exact} ` +
      `and <strong class="average">${percent(single.average)}</strong> on cosine-weighted average; ` +
      `<strong class="lost">${percent(single.lostAverage)}</strong> is lost. ` +
      `With multiple-scattering compensation (Kulla and Conty 2017): <strong class="ms-facing">${percent(compensated.facing)}</strong> and ` +
      `<strong class="ms-average">${percent(compensated.average)}</strong>.`;
  }

  private renderLegend(): void {
    this.els.legend.replaceChildren(
      ...energyKeys().map((k) => {
        const li = document.createElement('li');
        const sw = svgEl('svg', { viewBox: '0 0 30 10', 'aria-hidden': 'true' });
        svgEl('line', { x1: 0, y1: 5, x2: 30, y2: 5, class: curveClass(k, false) }, sw);
        li.append(sw, document.createTextNode(curveName(k)));
        return li;
      }),
      (() => {
        const li = document.createElement('li');
        const sw = svgEl('svg', { viewBox: '0 0 30 10', 'aria-hidden': 'true' });
        svgEl('rect', { x: 0, y: 0, width: 30, height: 10, class: 'lost' }, sw);
        li.append(sw, document.createTextNode('lost energy 1 − E (highlighted model)'));
        return li;
      })(),
    );
  }

  private buildControls(): void {
    const rows = (Object.keys(ENERGY_SCHEMA) as EnergyParamName[]).map((name) => {
      const c = schemaControl(this.store, name, this.uid, (v) => {
        this.store.set(name, v, 'control');
        c.sync();
      });
      this.controls.set(name, c);
      return c.row;
    });
    this.els.controls.replaceChildren(fieldset('Energy plot', rows));
  }
}

function curveClass(k: EnergyCurveKey, highlight: boolean): string {
  const i = ENERGY_GEOMETRIES.indexOf(k.geometry);
  return `curve model-${i}${k.multiScatter ? ' ms' : ''}${highlight ? ' highlight' : ''}`;
}

/**
 * Say which single-scattering curves lie on top of each other (within 1e-6 at every node), since
 * the lower one is then invisible: e.g. Schlick-GGX with k = alpha/2 equals separable Smith at
 * roughness 1 (Karis 2013's k is chosen so).
 */
function coincidentNote(curves: Map<string, EnergyPoint[]>): string {
  const pairs: string[] = [];
  const keys = energyKeys().filter((k) => !k.multiScatter && curves.has(keyId(k)));
  for (let i = 0; i < keys.length; i++) {
    for (let j = i + 1; j < keys.length; j++) {
      const a = curves.get(keyId(keys[i]!))!;
      const b = curves.get(keyId(keys[j]!))!;
      if (a.length === b.length && a.every((p, n) => Math.abs(p.y - b[n]!.y) < 1e-6)) pairs.push(`${curveName(keys[i]!)} and ${curveName(keys[j]!)}`);
    }
  }
  return pairs.length ? `Coinciding curves: ${pairs.join('; ')}.` : '';
}

interface PanelContext {
  roughness: number;
  /** x of the "current roughness" marker, or null */
  current: number | null;
}

/** One x-y plot with its curves, the shaded loss, a snapping cursor and its value table. */
class EnergyPanel {
  private readonly figure: HTMLElement;
  private readonly svg: SVGSVGElement;
  private readonly overlay: SVGSVGElement;
  private readonly title: SVGTitleElement;
  private readonly desc: SVGDescElement;
  private readonly layers: { grid: SVGGElement; lost: SVGGElement; curves: SVGGElement; marks: SVGGElement; cursor: SVGGElement };
  private readonly target: SVGRectElement;
  private readonly table: HTMLTableElement;
  private readonly note: HTMLElement;
  private readonly scales: XYScales;
  private curves = new Map<string, EnergyPoint[]>();
  private cursorIndex: number | null = null;
  private context: PanelContext = { roughness: 1, current: null };

  constructor(host: HTMLElement, id: string, private readonly kind: PanelId) {
    const F = ENERGY_FRAME;
    this.scales = xyScales(F, [0, 1], [0, 1.05]);
    this.figure = document.createElement('figure');
    this.figure.className = `panel ${kind}`;
    const wrap = document.createElement('div');
    wrap.className = 'plot-wrap';
    this.figure.append(wrap);
    host.append(this.figure);
    const viewBox = `0 0 ${F.width} ${F.height}`;
    this.svg = svgEl('svg', { class: 'plot', viewBox, role: 'img', 'aria-labelledby': `${id}-title`, 'aria-describedby': `${id}-desc` }, wrap);
    this.title = svgEl('title', { id: `${id}-title` }, this.svg);
    this.desc = svgEl('desc', { id: `${id}-desc` }, this.svg);
    this.layers = {
      grid: svgEl('g', { class: 'grid' }, this.svg),
      lost: svgEl('g', {}, this.svg),
      curves: svgEl('g', { class: 'curves' }, this.svg),
      marks: svgEl('g', {}, this.svg),
      cursor: svgEl('g', { class: 'cursor' }, this.svg),
    };
    this.drawAxes();
    this.overlay = svgEl('svg', { class: 'overlay', viewBox }, wrap);
    const { margin } = F;
    this.target = svgEl('rect', {
      class: 'cursor-target', x: margin.left, y: margin.top,
      width: F.width - margin.left - margin.right, height: F.height - margin.top - margin.bottom,
      tabindex: 0, role: 'slider', 'aria-label': kind === 'albedo' ? 'Read-out position n·v' : 'Read-out position roughness',
      'aria-valuemin': 0, 'aria-valuemax': 1, 'aria-orientation': 'horizontal',
      'aria-valuenow': kind === 'albedo' ? 1 : 0, 'aria-valuetext': 'computing…',
    }, this.overlay);
    this.table = document.createElement('table');
    this.table.className = 'values';
    const caption = document.createElement('figcaption');
    this.note = document.createElement('p');
    this.note.className = 'note';
    caption.append(this.note, this.table);
    this.figure.append(caption);
    this.installCursor();
  }

  setHidden(hidden: boolean): void {
    this.figure.hidden = hidden;
  }

  private drawAxes(): void {
    const s = this.scales;
    const F = ENERGY_FRAME;
    const g = this.layers.grid;
    const bottom = F.height - F.margin.bottom;
    for (const t of s.yTicks) {
      svgEl('line', { x1: F.margin.left, x2: F.width - F.margin.right, y1: t.pos, y2: t.pos }, g);
      svgText(t.label, { x: F.margin.left - 6, y: t.pos, 'text-anchor': 'end', 'dominant-baseline': 'middle' }, g);
    }
    for (const t of s.xTicks) {
      svgEl('line', { x1: t.pos, x2: t.pos, y1: F.margin.top, y2: bottom }, g);
      svgText(t.label, { x: t.pos, y: bottom + 14, 'text-anchor': 'middle' }, g);
    }
    const axis = svgEl('g', { class: 'axis' }, g);
    svgEl('line', { x1: F.margin.left, x2: F.width - F.margin.right, y1: bottom, y2: bottom }, axis);
    svgEl('line', { x1: F.margin.left, x2: F.margin.left, y1: F.margin.top, y2: bottom }, axis);
    svgEl('line', { class: 'full-line', x1: F.margin.left, x2: F.width - F.margin.right, y1: s.y(1), y2: s.y(1) }, axis);
    const xTitle = this.kind === 'albedo' ? 'n·v = cos θv' : 'roughness';
    const yTitle = this.kind === 'albedo' ? 'E(n·v)' : 'E_avg';
    svgText(xTitle, { x: (F.margin.left + F.width - F.margin.right) / 2, y: F.height - 8, 'text-anchor': 'middle', class: 'axis-title' }, g);
    svgText(yTitle, { x: 12, y: (F.margin.top + bottom) / 2, 'text-anchor': 'middle', class: 'axis-title', transform: `rotate(-90 12 ${(F.margin.top + bottom) / 2})` }, g);
  }

  render(curves: Map<string, EnergyPoint[]>, highlight: EnergyCurveKey, context: PanelContext): void {
    this.curves = curves;
    this.context = context;
    const s = this.scales;
    this.layers.curves.replaceChildren();
    this.layers.lost.replaceChildren();
    this.layers.marks.replaceChildren();
    for (const k of energyKeys()) {
      const pts = curves.get(keyId(k));
      if (!pts) continue;
      const isHl = k.geometry === highlight.geometry && k.multiScatter === highlight.multiScatter;
      svgEl('path', { d: linePath(pts, s), class: curveClass(k, isHl), 'data-curve': keyId(k) }, this.layers.curves);
      if (isHl) {
        svgEl('path', { d: bandPath(pts, 1, s), class: 'lost', 'data-curve': keyId(k) }, this.layers.lost);
        // Label the band where it is widest, away from the plot's left and right edges.
        const inner = pts.filter((q) => q.x >= 0.25 && q.x <= 0.75);
        const widest = inner.reduce((a, b) => (1 - b.y > 1 - a.y ? b : a), inner[0] ?? pts[0]!);
        if (1 - widest.y > 0.12) svgText('lost: 1 − E', { x: s.x(widest.x), y: s.y((1 + widest.y) / 2), 'text-anchor': 'middle', 'dominant-baseline': 'middle', class: 'lost-label' }, this.layers.marks);
      }
    }
    if (context.current !== null) {
      const x = s.x(context.current);
      svgEl('line', { class: 'current-line', x1: x, x2: x, y1: s.y(1.05), y2: s.y(0) }, this.layers.marks);
    }
    this.note.textContent = coincidentNote(curves);
    this.title.textContent =
      this.kind === 'albedo'
        ? `Directional albedo E(n·v) of a white metal at roughness ${context.roughness.toFixed(2)}, per geometry model`
        : 'Average albedo E_avg against roughness of a white metal, per geometry model';
    this.renderCursor();
  }

  private anyCurve(): EnergyPoint[] | null {
    for (const c of this.curves.values()) return c;
    return null;
  }

  private defaultIndex(curve: EnergyPoint[]): number {
    return this.kind === 'albedo' ? curve.length - 1 : nearestNode(curve, this.context.roughness);
  }

  cursorReadout(): CursorReadout | null {
    const curve = this.anyCurve();
    if (!curve) return null;
    const i = Math.min(curve.length - 1, this.cursorIndex ?? this.defaultIndex(curve));
    return {
      x: curve[i]!.x,
      values: energyKeys()
        .filter((k) => this.curves.has(keyId(k)))
        .map((k) => ({ ...k, name: curveName(k), y: this.curves.get(keyId(k))![i]!.y })),
    };
  }

  private renderCursor(): void {
    const s = this.scales;
    const g = this.layers.cursor;
    g.replaceChildren();
    const r = this.cursorReadout();
    const xName = this.kind === 'albedo' ? 'n·v' : 'roughness';
    const yName = this.kind === 'albedo' ? 'E' : 'E_avg';
    if (!r) {
      this.table.replaceChildren();
      this.desc.textContent = 'Computing…';
      return;
    }
    const x = s.x(r.x);
    svgEl('line', { class: 'cursor-line', x1: x, x2: x, y1: s.y(1.05), y2: s.y(0) }, g);
    for (const v of r.values) {
      svgEl('circle', { class: `cursor-dot model-${ENERGY_GEOMETRIES.indexOf(v.geometry)}`, cx: x, cy: s.y(v.y), r: 3.5, 'data-curve': keyId(v) }, g);
    }
    const text = r.values.map((v) => `${v.name} ${v.y.toFixed(3)}`).join('; ');
    setAttrs(this.target, { 'aria-valuenow': r.x.toFixed(4), 'aria-valuetext': `${xName} ${r.x.toFixed(3)}: ${text}` });
    // The value table: one row per geometry, single scattering and compensated side by side.
    const head = `<caption>At ${xName} = <span class="cursor-x">${r.x.toFixed(3)}</span></caption>
      <thead><tr><th scope="col">Model</th><th scope="col">${yName}</th><th scope="col">lost</th><th scope="col">${yName}, compensated</th></tr></thead>`;
    const rows = ENERGY_GEOMETRIES.map((geometry) => {
      const ss = r.values.find((v) => v.geometry === geometry && !v.multiScatter);
      const ms = r.values.find((v) => v.geometry === geometry && v.multiScatter);
      const cell = (v: typeof ss, cls: string) => `<td class="${cls}" data-curve="${v ? keyId(v) : ''}">${v ? v.y.toFixed(3) : '…'}</td>`;
      return `<tr><th scope="row">${GEOMETRY_NAMES[geometry]}</th>${cell(ss, 'e')}<td class="lost-cell">${ss ? (1 - ss.y).toFixed(3) : '…'}</td>${cell(ms, 'e-ms')}</tr>`;
    });
    this.table.innerHTML = `${head}<tbody>${rows.join('')}</tbody>`;
    this.desc.textContent = `Curves for ${r.values.map((v) => v.name).join(', ')}; the lost energy 1 − E of the highlighted model is shaded. At ${xName} ${r.x.toFixed(3)}: ${text}.`;
  }

  private moveCursor(to: (i: number, n: number) => number): void {
    const curve = this.anyCurve();
    if (!curve) return;
    const i = this.cursorIndex ?? this.defaultIndex(curve);
    this.cursorIndex = Math.min(curve.length - 1, Math.max(0, to(i, curve.length)));
    this.renderCursor();
  }

  private installCursor(): void {
    const fromPointer = (e: PointerEvent) => {
      const curve = this.anyCurve();
      const p = svgPoint(this.overlay, e.clientX, e.clientY);
      if (!curve || !p) return;
      const idx = nearestNode(curve, this.scales.x.invert(p.x));
      this.moveCursor(() => idx);
    };
    this.target.addEventListener('pointermove', fromPointer);
    this.target.addEventListener('pointerdown', fromPointer);
    this.target.addEventListener('keydown', (e) => {
      const moves: Record<string, (i: number, n: number) => number> = {
        ArrowRight: (i) => i + 1,
        ArrowUp: (i) => i + 1,
        ArrowLeft: (i) => i - 1,
        ArrowDown: (i) => i - 1,
        PageUp: (i) => i + 5,
        PageDown: (i) => i - 5,
        Home: () => 0,
        End: (_i, n) => n - 1,
      };
      const move = moves[e.key];
      if (!move) return;
      e.preventDefault();
      this.moveCursor(move);
    });
  }
}

type EnergyProps = { -readonly [K in keyof EnergyValues]: EnergyValues[K] };

for (const name of Object.keys(ENERGY_SCHEMA) as EnergyParamName[]) {
  Object.defineProperty(PbrEnergy.prototype, name, {
    configurable: true,
    enumerable: true,
    get(this: PbrEnergy) {
      return (this as unknown as { store: ParamStore<typeof ENERGY_SCHEMA> }).store.values[name];
    },
    set(this: PbrEnergy, value: unknown) {
      (this as unknown as { store: ParamStore<typeof ENERGY_SCHEMA> }).store.set(name, value, 'property');
    },
  });
}

// eslint-disable-next-line @typescript-eslint/no-empty-object-type
export interface PbrEnergy extends EnergyProps {}

if (!customElements.get('pbr-energy')) customElements.define('pbr-energy', PbrEnergy);

declare global {
  interface HTMLElementTagNameMap {
    'pbr-energy': PbrEnergy;
  }
}
