/**
 * <pbr-lobe>: the BRDF lobe as a 2D polar plot in a plane through the normal (the plane of
 * incidence, or an out-of-plane slice at azimuth phi): f_r cos(theta_l) or f_r, linear or log,
 * with the diffuse, specular and total curves, an optional comparison model, the mirror and
 * peak directions, and the view direction as a draggable, focusable handle.
 *
 * Every number comes from src/plots (which evaluates src/brdf); this file only draws it. The
 * view is one object behind the `LobeView` interface, so a 3D view of the same `LobePlot`
 * (src/plots/lobe.ts `sampleHemisphere`) can be added beside it.
 *
 * Attributes: roughness, metallic, albedo (#rrggbb sRGB), theta (view angle, deg),
 * phi (slice, deg), shading, geometry, fresnel, diffuse, multi-scatter, quantity (fr-cos|fr),
 * scale (linear|log), channel, compare ("geometry:..." "fresnel:exact" "shading:blinn-phong"),
 * follow-pick (boolean, or the id of the <pbr-material> to follow), compact,
 * view (2d|3d|both; default 2d): the 3D view (Lobe3dView below) is the same lobe over the whole
 * hemisphere as a three.js surface in the page's one WebGL context. The view switch is shown
 * when the element has a `view` attribute (so a plain 2D lobe looks as it always did).
 * A user change fires `change` (detail: the readout). `readout` holds the plotted numbers.
 */
import { resolveModel, type Material } from '../brdf';
import { hexToLinear } from '../color/srgb';
import { ParamStore, attributeToName, type ChangeSource } from '../state/schema';
import { LOBE_SCHEMA, MAX_VIEW_ANGLE_DEG, formatCompare, parseCompare, type CompareSpec, type LobeValues } from '../state/lobe';
import { frameOfPick, lobeModel, type LobeModel } from '../plots/lobe';
import { buildLobePlot, describeModel, lobeCsv, lobeReadout, DEG_TO_RAD, RAD_TO_DEG, type LobeInput, type LobePlot, type LobeReadout } from '../plots/lobe-plot';
import { LOBE_FRAME, angleTicks, gridArcPath, polarPoint, radialAxis, radialPath, type RadialAxis } from '../plots/polar';
import { toHexColor } from '../color/luminance';
import { toCsv } from '../plots/csv';
import type { PickDetail } from './material/element';
import type { WebGLRenderer } from 'three';
import { getPageRenderer, type ClientHandle, type RenderClient } from '../gl/core/renderer';
import { Lobe3dScene } from '../gl/lobe3d/scene';
import { buildLobeMesh, signedIncidenceAngle, type LobeMesh } from '../plots/lobe3d';
import {
  PLOT_STYLES, downloadText, fieldset, renderMessages, schemaControl, setAttrs, sig, signed, svgEl, svgPoint, svgText,
  type Control,
} from './plot-kit';

type LobeParamName = keyof typeof LOBE_SCHEMA & string;

const NAME_BY_ATTRIBUTE = attributeToName(LOBE_SCHEMA);
const EXTRA_ATTRIBUTES = ['compare', 'follow-pick', 'compact', 'view'] as const;

export type LobeViewMode = '2d' | '3d' | 'both';
const VIEW_MODES: readonly { value: LobeViewMode; label: string }[] = [
  { value: '2d', label: '2D plot' },
  { value: '3d', label: '3D surface' },
  { value: 'both', label: 'Both' },
];

/** Styles of the 3D view (the shared plots.css covers the rest). */
const VIEW3D_STYLES = `
.view3d { position: relative; width: 100%; max-width: 680px; }
.view3d canvas { display: block; width: 100%; aspect-ratio: 4 / 3; border-radius: 4px; touch-action: none; }
.view3d canvas:focus-visible { outline: 2px solid #1a73e8; outline-offset: 2px; }
.view3d .key3d { margin: 0.25rem 0 0; font-size: 0.85em; }
.view3d .key3d span { display: inline-block; width: 0.8em; height: 0.8em; margin: 0 0.25em 0 0.75em; vertical-align: -0.05em; border: 1px solid #777; }
[hidden] { display: none !important; }
.view-switch { display: flex; gap: 0.4rem; align-items: center; }`;

/** Comparison presets offered in the picker (any other compare attribute is shown as "custom"). */
const COMPARE_PRESETS: readonly { value: string; label: string }[] = [
  { value: '', label: 'None' },
  { value: 'geometry:schlick-ggx', label: 'G: Schlick-GGX' },
  { value: 'geometry:smith-separable', label: 'G: separable Smith' },
  { value: 'geometry:smith-height-correlated', label: 'G: height-correlated Smith' },
  { value: 'fresnel:exact', label: 'F: exact Fresnel' },
  { value: 'fresnel:schlick', label: 'F: Schlick' },
  { value: 'diffuse:burley', label: 'Diffuse: Burley' },
  { value: 'multi-scatter:true', label: 'With multi-scatter' },
  { value: 'shading:blinn-phong', label: 'Blinn-Phong (legacy)' },
];

const CONTROL_GROUPS: readonly [string, readonly LobeParamName[]][] = [
  ['Material', ['albedo', 'metallic', 'roughness']],
  ['Plot', ['phi', 'quantity', 'scale', 'channel']],
  ['Model', ['shading', 'geometry', 'fresnel', 'diffuse', 'multiScatter']],
];

/** A view of the lobe (this file's polar plot; a 3D surface later) that renders one LobePlot. */
export interface LobeView {
  render(plot: LobePlot, state: LobeViewState): void;
}

export interface LobeViewState {
  scale: 'linear' | 'log';
  /** signed slice angle of a followed pick's light direction, radians, or null */
  pickedLight: number | null;
}

let instanceCounter = 0;

export interface LobeElementReadout extends LobeReadout {
  scale: 'linear' | 'log';
  /** [inner, outer] value of the radial axis */
  axis: [number, number];
  compareAttribute: string;
  /** signed slice angle of the followed pick's light direction, degrees */
  pickedLight: number | null;
  messages: string[];
}

export class PbrLobe extends HTMLElement {
  static readonly observedAttributes = [...NAME_BY_ATTRIBUTE.keys(), ...EXTRA_ATTRIBUTES];

  private readonly store = new ParamStore(LOBE_SCHEMA);
  private readonly root: ShadowRoot;
  private readonly polarView: PolarLobeView;
  private readonly view3d: Lobe3dView;
  private viewSelect: HTMLSelectElement | null = null;
  private viewMode: LobeViewMode = '2d';
  private readonly els: { messages: HTMLElement; readout: HTMLElement; controls: HTMLElement; legend: HTMLElement };
  private readonly controls = new Map<string, Control>();
  private compareSelect: HTMLSelectElement | null = null;
  private compareSpec: CompareSpec | null = null;
  private compareText = '';
  private compareMessage: string | null = null;
  private pickedLight: number | null = null;
  private plot: LobePlot | null = null;
  private dirty = true;
  private scheduled = false;
  private pendingChange = false;
  private readonly uid = `lobe${++instanceCounter}`;

  constructor() {
    super();
    this.root = this.attachShadow({ mode: 'open' });
    this.root.innerHTML = `<style>${PLOT_STYLES}${VIEW3D_STYLES}</style>
      <div class="frame">
        <div class="plot-wrap"></div>
        <div class="view3d" hidden>
          <canvas tabindex="0" role="img" aria-describedby="${this.uid}-help3d"></canvas>
          <p class="key3d" aria-hidden="true"><span style="background:#fff"></span>n<span style="background:#56b4e9"></span>v<span style="background:#e69f00"></span>mirror<span style="background:linear-gradient(90deg,#440154,#21908d,#fde725)"></span>low to high value</p>
          <p id="${this.uid}-help3d" class="sr-only">Arrow keys or dragging orbit the camera.</p>
          <div class="theta3d" hidden></div>
        </div>
        <ul class="legend"></ul>
        <p class="readout"></p>
        <ul class="messages" role="status" hidden></ul>
        <div class="actions"><button type="button" class="csv">Download CSV</button>
          <span class="view-switch"><label for="${this.uid}-view">View</label><select id="${this.uid}-view"></select></span></div>
        <div class="controls"></div>
      </div>`;
    const q = <T extends Element>(sel: string) => this.root.querySelector(sel) as T;
    this.els = { messages: q('.messages'), readout: q('.readout'), controls: q('.controls'), legend: q('.legend') };
    this.polarView = new PolarLobeView(q<HTMLElement>('.plot-wrap'), this.uid, {
      setTheta: (deg, source) => this.userSet('theta', deg, source),
      stepTheta: (delta, source) => this.userSet('theta', this.store.values.theta + delta, source),
      thetaTo: (deg, source) => this.userSet('theta', deg, source),
    });
    this.view3d = new Lobe3dView(q<HTMLElement>('.view3d'), this.uid);
    this.installViewSwitch(q<HTMLElement>('.view-switch'));
    q<HTMLButtonElement>('.csv').addEventListener('click', () => this.downloadCsv());
    this.store.onChange((c) => this.onParamChange(c.name as LobeParamName, c.source));
    this.store.onMessages(() => this.renderMessages());
    this.buildControls();
    this.buildThetaControl(q<HTMLElement>('.theta3d'));
  }

  connectedCallback(): void {
    document.addEventListener('pbr-pick', this.onPick);
    this.view3d.setEnabled(this.viewMode !== '2d');
    this.invalidate();
  }

  disconnectedCallback(): void {
    document.removeEventListener('pbr-pick', this.onPick);
    this.view3d.setEnabled(false);
  }

  attributeChangedCallback(attr: string, _old: string | null, value: string | null): void {
    if (attr === 'compare') {
      this.setCompare(value);
      return;
    }
    if (attr === 'view') {
      this.applyViewMode(value);
      return;
    }
    if (attr === 'follow-pick' || attr === 'compact') return;
    const name = NAME_BY_ATTRIBUTE.get(attr) as LobeParamName | undefined;
    if (!name) return;
    if (value === null) {
      this.store.clearMessage(name);
      this.store.set(name, LOBE_SCHEMA[name].default, 'attribute');
    } else {
      this.store.set(name, value, 'attribute');
    }
  }

  /** The plotted numbers (degrees; values per steradian), computed now if a change is pending. */
  get readout(): LobeElementReadout {
    const plot = this.flush();
    const axis = radialAxis(this.store.values.scale, plot.max, LOBE_FRAME.radius);
    return {
      ...lobeReadout(plot),
      scale: this.store.values.scale,
      axis: axis.domain,
      compareAttribute: this.compareText,
      pickedLight: this.pickedLight === null ? null : this.pickedLight * RAD_TO_DEG,
      messages: this.messages,
    };
  }

  /** Messages currently shown for bad input. */
  get messages(): string[] {
    const m = this.store.allMessages();
    return this.compareMessage ? [...m, this.compareMessage] : m;
  }

  /** The CSV of the plotted data (what "Download CSV" saves). */
  get csv(): string {
    return toCsv(lobeCsv(this.flush()));
  }

  /** The comparison, as compare-attribute text ('' for none). */
  get compare(): string {
    return this.compareText;
  }

  set compare(text: string) {
    this.setAttribute('compare', text);
  }

  /** Which views are shown: the 2D polar plot, the 3D surface, or both. */
  get view(): LobeViewMode {
    return this.viewMode;
  }

  set view(mode: LobeViewMode) {
    this.setAttribute('view', mode);
  }

  /** What the 3D view shows (null while it is off): its mesh peak and camera. For tests. */
  get view3dState(): Lobe3dState | null {
    if (this.viewMode === '2d') return null;
    this.flush();
    return this.view3d.state();
  }

  get followPick(): boolean {
    return this.hasAttribute('follow-pick');
  }

  set followPick(on: boolean) {
    this.toggleAttribute('follow-pick', Boolean(on));
  }

  // ---- state ---------------------------------------------------------------------------------

  private material(): Material {
    const p = this.store.values;
    return { albedo: hexToLinear(p.albedo), metallic: p.metallic, roughness: p.roughness };
  }

  private mainModel(): LobeModel {
    const p = this.store.values;
    return lobeModel({ geometry: p.geometry, fresnel: p.fresnel, diffuse: p.diffuse, multiScatter: p.multiScatter }, p.shading);
  }

  private compareModel(main: LobeModel): LobeModel | null {
    const c = this.compareSpec;
    if (!c) return null;
    return { shading: c.shading ?? main.shading, model: resolveModel({ ...main.model, ...c.model }) };
  }

  private input(): LobeInput {
    const p = this.store.values;
    const lobe = this.mainModel();
    return {
      material: this.material(),
      lobe,
      compare: this.compareModel(lobe),
      thetaDeg: p.theta,
      phiDeg: p.phi,
      quantity: p.quantity,
      channel: p.channel,
    };
  }

  private setCompare(raw: string | null): void {
    const parsed = parseCompare(raw);
    this.compareSpec = parsed.value;
    this.compareText = formatCompare(parsed.value);
    if (parsed.message !== this.compareMessage) {
      this.compareMessage = parsed.message;
      if (parsed.message) console.warn(`[pbr] ${parsed.message}`);
      this.renderMessages();
    }
    this.syncCompareSelect();
    this.invalidate();
  }

  private userSet(name: LobeParamName, value: unknown, source: ChangeSource): void {
    if (name === 'theta' && typeof value === 'number') value = Math.round(Math.min(MAX_VIEW_ANGLE_DEG, Math.max(0, value)) * 10) / 10;
    this.store.set(name, value, source);
    this.controls.get(name)?.sync();
  }

  private onParamChange(name: LobeParamName, source: ChangeSource): void {
    if ((name === 'theta' || name === 'phi') && !this.applyingPick) this.pickedLight = null;
    this.controls.get(name)?.sync();
    if (source === 'control' || source === 'pointer' || source === 'keyboard') this.pendingChange = true;
    this.invalidate();
  }

  private applyingPick = false;

  private readonly onPick = (e: Event): void => {
    const follow = this.getAttribute('follow-pick');
    if (follow === null) return;
    const target = e.target instanceof Element ? e.target : null;
    if (follow !== '' && follow !== 'true' && target?.id !== follow) return;
    const d = (e as CustomEvent<PickDetail>).detail;
    if (!d?.n || !d.v || !d.l || !d.material) return;
    const frame = frameOfPick(d.n, d.v, d.l);
    this.applyingPick = true;
    try {
      const set = (name: LobeParamName, value: unknown) => this.store.set(name, value, 'property');
      set('albedo', toHexColor(d.material.albedo));
      set('metallic', d.material.metallic);
      set('roughness', d.material.roughness);
      if (d.model) {
        set('geometry', d.model.geometry);
        set('fresnel', d.model.fresnel);
        set('diffuse', d.model.diffuse);
        set('multiScatter', d.model.multiScatter);
      }
      if (frame) {
        set('theta', Math.min(MAX_VIEW_ANGLE_DEG, frame.thetaV * RAD_TO_DEG));
        set('phi', frame.phi * RAD_TO_DEG);
        this.pickedLight = frame.tL;
      }
    } finally {
      this.applyingPick = false;
    }
    for (const c of this.controls.values()) c.sync();
    this.pendingChange = true;
    this.invalidate();
  };

  // ---- rendering -----------------------------------------------------------------------------

  private invalidate(): void {
    this.dirty = true;
    if (this.scheduled) return;
    this.scheduled = true;
    queueMicrotask(() => {
      this.scheduled = false;
      if (this.dirty) this.flush();
    });
  }

  /** Recompute and redraw if anything changed; returns the current plot. */
  private flush(): LobePlot {
    if (!this.dirty && this.plot) return this.plot;
    this.dirty = false;
    const plot = buildLobePlot(this.input());
    this.plot = plot;
    const state: LobeViewState = { scale: this.store.values.scale, pickedLight: this.pickedLight };
    this.polarView.render(plot, state);
    this.view3d.render(plot, state);
    this.renderLegend(plot);
    this.renderReadoutText(plot);
    if (this.pendingChange) {
      this.pendingChange = false;
      this.dispatchEvent(new CustomEvent('change', { bubbles: true, detail: this.readout }));
    }
    return plot;
  }

  private renderMessages(): void {
    renderMessages(this.els.messages, this.messages);
  }

  private renderLegend(plot: LobePlot): void {
    const items: [string, string][] = [
      ['curve-total', 'total'],
      ['curve-specular', 'specular'],
      ['curve-diffuse', 'diffuse'],
    ];
    if (plot.compare) {
      items.push(['curve-compare-total', `total, ${describeModel(plot.compare.lobe)}`]);
      items.push(['curve-compare-specular', 'its specular']);
    }
    items.push(['ray-mirror', plot.input.phiDeg === 0 ? 'mirror direction' : 'mirror, projected']);
    items.push(['ray-peak', 'peak of the total']);
    this.els.legend.replaceChildren(
      ...items.map(([cls, text]) => {
        const li = document.createElement('li');
        const sw = svgEl('svg', { viewBox: '0 0 30 10', 'aria-hidden': 'true' });
        svgEl('line', { x1: 0, y1: 5, x2: 30, y2: 5, class: `curve ${cls}` }, sw);
        li.append(sw, document.createTextNode(text));
        return li;
      }),
    );
  }

  private renderReadoutText(plot: LobePlot): void {
    const r = lobeReadout(plot);
    const unit = 'sr⁻¹';
    const parts = [
      `θv <strong>${r.theta.toFixed(1)}°</strong>`,
      `mirror <strong>${r.mirror.toFixed(1)}°</strong>`,
      `peak <strong>${r.main.peak.angle.toFixed(1)}°</strong> (${sig(r.main.peak.value)} ${unit})`,
      `specular peak ${signed(r.main.offSpecular)}° from the mirror`,
    ];
    if (r.main.directionalAlbedo !== null) parts.push(`E(n·v) <strong>${r.main.directionalAlbedo.toFixed(3)}</strong>`);
    let html = parts.join(' · ');
    if (r.compare) {
      html += `<br>${escapeHtml(r.compare.model)}: peak <strong>${r.compare.peak.angle.toFixed(1)}°</strong> (${sig(r.compare.peak.value)} ${unit})`;
      if (r.compare.directionalAlbedo !== null) html += ` · E(n·v) <strong>${r.compare.directionalAlbedo.toFixed(3)}</strong>`;
    }
    this.els.readout.innerHTML = html;
  }

  // ---- controls ------------------------------------------------------------------------------

  private buildControls(): void {
    const host = this.els.controls;
    this.controls.clear();
    const groups = CONTROL_GROUPS.map(([legend, names]) => {
      const rows = names.map((name) => {
        const c = schemaControl(this.store, name, this.uid, (v) => this.userSet(name, v, 'control'));
        this.controls.set(name, c);
        return c.row;
      });
      if (legend === 'Model') rows.push(this.compareControl());
      return fieldset(legend, rows);
    });
    host.replaceChildren(...groups);
  }

  private compareControl(): HTMLElement {
    const row = document.createElement('div');
    row.className = 'row enum';
    const id = `${this.uid}-compare`;
    const label = document.createElement('label');
    label.htmlFor = id;
    label.textContent = 'Compare with';
    const sel = document.createElement('select');
    sel.id = id;
    for (const p of COMPARE_PRESETS) sel.add(new Option(p.label, p.value));
    sel.addEventListener('change', () => {
      this.setAttribute('compare', sel.value);
      this.pendingChange = true;
    });
    this.compareSelect = sel;
    row.append(label, sel);
    this.syncCompareSelect();
    return row;
  }

  private syncCompareSelect(): void {
    const sel = this.compareSelect;
    if (!sel) return;
    const custom = sel.querySelector('option[data-custom]');
    custom?.remove();
    if (!COMPARE_PRESETS.some((p) => p.value === this.compareText)) {
      const o = new Option(`Custom: ${this.compareText}`, this.compareText);
      o.dataset.custom = '';
      sel.add(o);
    }
    sel.value = this.compareText;
  }

  /** In 3D-only mode the 2D plot's handle of v is hidden: a slider sets the view angle instead. */
  private buildThetaControl(host: HTMLElement): void {
    const c = schemaControl(this.store, 'theta', this.uid, (v) => this.userSet('theta', v, 'control'));
    this.controls.set('theta', c);
    host.append(c.row);
  }

  private installViewSwitch(wrap: HTMLElement): void {
    const sel = wrap.querySelector('select')!;
    for (const m of VIEW_MODES) sel.add(new Option(m.label, m.value));
    sel.addEventListener('change', () => this.setAttribute('view', sel.value));
    this.viewSelect = sel;
  }

  private applyViewMode(raw: string | null): void {
    const mode = VIEW_MODES.find((m) => m.value === raw)?.value ?? '2d';
    if (raw !== null && mode !== raw) console.warn(`[pbr] <pbr-lobe> view="${raw}" is not 2d, 3d or both; showing 2d.`);
    this.viewMode = mode;
    if (this.viewSelect) this.viewSelect.value = mode;
    (this.root.querySelector('.plot-wrap') as HTMLElement).hidden = mode === '3d';
    this.els.legend.hidden = mode === '3d'; // the legend names the 2D curves
    (this.root.querySelector('.theta3d') as HTMLElement).hidden = mode !== '3d';
    this.view3d.setEnabled(mode !== '2d' && this.isConnected);
    if (mode !== '2d') this.invalidate();
  }

  private downloadCsv(): void {
    const p = this.store.values;
    downloadText(`pbr-lobe-theta${p.theta}-phi${p.phi}-r${p.roughness}.csv`, this.csv);
  }
}

function escapeHtml(s: string): string {
  return s.replace(/[&<>"]/g, (c) => ({ '&': '&amp;', '<': '&lt;', '>': '&gt;', '"': '&quot;' })[c]!);
}

interface ThetaInput {
  setTheta(deg: number, source: ChangeSource): void;
  stepTheta(deltaDeg: number, source: ChangeSource): void;
  thetaTo(deg: number, source: ChangeSource): void;
}

/**
 * The 2D polar view: a static plot SVG (role="img", title and description that follow the state)
 * and an overlay SVG on top holding the focusable handle of v (role="slider"), so the interactive
 * part is not inside the image.
 */
class PolarLobeView implements LobeView {
  private readonly plotSvg: SVGSVGElement;
  private readonly overlay: SVGSVGElement;
  private readonly title: SVGTitleElement;
  private readonly desc: SVGDescElement;
  private readonly g: {
    grid: SVGGElement; arcs: SVGGElement; axis: SVGGElement; curves: SVGGElement; rays: SVGGElement; labels: SVGGElement;
  };
  private readonly curve: Record<'diffuse' | 'specular' | 'total' | 'compareTotal' | 'compareSpecular', SVGPathElement>;
  private readonly handle: SVGCircleElement;
  private readonly hit: SVGLineElement;
  private thetaDeg = 0;

  constructor(host: HTMLElement, uid: string, private readonly input: ThetaInput) {
    const F = LOBE_FRAME;
    const viewBox = `0 0 ${F.width} ${F.height}`;
    this.plotSvg = svgEl('svg', { class: 'plot', viewBox, role: 'img', 'aria-labelledby': `${uid}-title`, 'aria-describedby': `${uid}-desc` }, host);
    this.title = svgEl('title', { id: `${uid}-title` }, this.plotSvg);
    this.desc = svgEl('desc', { id: `${uid}-desc` }, this.plotSvg);
    const root = svgEl('g', { transform: `translate(${F.cx},${F.cy})` }, this.plotSvg);
    this.g = {
      grid: svgEl('g', { class: 'grid' }, root),
      arcs: svgEl('g', { class: 'grid radial-ticks' }, root),
      axis: svgEl('g', { class: 'axis' }, root),
      curves: svgEl('g', { class: 'curves' }, root),
      rays: svgEl('g', { class: 'rays' }, root),
      labels: svgEl('g', { class: 'labels' }, root),
    };
    const path = (cls: string) => svgEl('path', { class: `curve ${cls}` }, this.g.curves);
    this.curve = {
      diffuse: path('curve-diffuse'),
      specular: path('curve-specular'),
      compareSpecular: path('curve-compare-specular'),
      compareTotal: path('curve-compare-total'),
      total: path('curve-total'),
    };
    this.drawAngleGrid();

    this.overlay = svgEl('svg', { class: 'overlay', viewBox }, host);
    const og = svgEl('g', { transform: `translate(${F.cx},${F.cy})` }, this.overlay);
    this.hit = svgEl('line', { class: 'hit', x1: 0, y1: 0 }, og);
    this.handle = svgEl('circle', {
      class: 'handle', r: 9, tabindex: 0, role: 'slider',
      'aria-label': 'View direction v: angle from the normal',
      'aria-valuemin': 0, 'aria-valuemax': MAX_VIEW_ANGLE_DEG, 'aria-orientation': 'horizontal',
    }, og);
    this.installPointer();
    this.installKeyboard();
  }

  private drawAngleGrid(): void {
    const F = LOBE_FRAME;
    for (const t of angleTicks(F.radius)) {
      svgEl('line', { x1: 0, y1: 0, x2: t.x, y2: t.y, class: t.deg === 0 ? 'normal-spoke' : '' }, this.g.grid);
      if (t.label) {
        svgText(t.label.text, { x: t.label.x, y: t.label.y, 'text-anchor': t.deg < 0 ? 'end' : t.deg > 0 ? 'start' : 'middle', 'dominant-baseline': t.deg === 0 ? 'auto' : 'middle' }, this.g.grid);
      }
    }
    svgEl('line', { class: 'surface', x1: -F.radius - 12, y1: 0, x2: F.radius + 12, y2: 0 }, this.g.axis);
    svgText('n', { x: 8, y: -F.radius + 14, class: 'label-normal' }, this.g.axis);
  }

  render(plot: LobePlot, state: LobeViewState): void {
    const F = LOBE_FRAME;
    const axis = radialAxis(state.scale, plot.max, F.radius);
    this.drawRadialGrid(axis, plot);
    const pts = (samples: LobePlot['main']['samples'], part: 'diffuse' | 'specular' | 'total') => samples.map((s) => ({ t: s.t, value: s[part] }));
    this.curve.total.setAttribute('d', radialPath(pts(plot.main.samples, 'total'), axis));
    this.curve.specular.setAttribute('d', radialPath(pts(plot.main.samples, 'specular'), axis));
    this.curve.diffuse.setAttribute('d', radialPath(pts(plot.main.samples, 'diffuse'), axis));
    this.curve.compareTotal.setAttribute('d', plot.compare ? radialPath(pts(plot.compare.samples, 'total'), axis) : '');
    this.curve.compareSpecular.setAttribute('d', plot.compare ? radialPath(pts(plot.compare.samples, 'specular'), axis) : '');
    this.drawRays(plot, axis, state);
    this.updateHandle(plot.input.thetaDeg);
    this.describe(plot, state);
  }

  private drawRadialGrid(axis: RadialAxis, plot: LobePlot): void {
    const F = LOBE_FRAME;
    this.g.arcs.replaceChildren();
    for (const t of axis.ticks) {
      const g = svgEl('g', { class: 'radial-tick' }, this.g.arcs);
      svgEl('path', { d: gridArcPath(t.r), class: 'tick-arc' }, g);
      svgText(t.label, { x: t.r, y: 14, 'text-anchor': 'middle', class: 'tick-label' }, g);
    }
    const quantity = plot.input.quantity === 'fr-cos' ? 'f_r cos θl' : 'f_r';
    svgText(`${quantity} (sr⁻¹), ${axis.kind === 'log' ? 'log scale' : 'linear'}`, { x: -F.radius - 12, y: 28, class: 'axis-title' }, this.g.arcs);
  }

  private drawRays(plot: LobePlot, axis: RadialAxis, state: LobeViewState): void {
    const F = LOBE_FRAME;
    this.g.rays.replaceChildren();
    this.g.labels.replaceChildren();
    const ray = (t: number, r: number, cls: string) => {
      const [x, y] = polarPoint(t, r);
      return svgEl('line', { x1: 0, y1: 0, x2: x, y2: y, class: `ray ${cls}` }, this.g.rays);
    };
    const label = (t: number, r: number, text: string, cls: string, dy = 0) => {
      const [x, y] = polarPoint(t, r);
      svgText(text, { x, y: y + dy, class: cls, 'text-anchor': t < -0.05 ? 'end' : t > 0.05 ? 'start' : 'middle' }, this.g.labels);
    };
    const thetaV = plot.input.thetaDeg * DEG_TO_RAD;
    const near = F.radius + 36; // outside the angle labels (radius + 14)
    ray(-thetaV, F.radius, 'ray-view');
    label(-thetaV, near, 'v', 'label-view');
    const peak = plot.main.peak;
    // When the mirror and peak directions are close (< 8 deg), the label of the one nearer the
    // horizon goes 8 px lower and the other 8 px higher, so both stay legible.
    const close = Math.abs(peak.t - plot.mirror) < 8 * DEG_TO_RAD;
    const peakLower = Math.abs(peak.t) >= Math.abs(plot.mirror);
    ray(plot.mirror, F.radius, 'ray-mirror');
    label(plot.mirror, near, 'mirror', 'label-mirror', close ? (peakLower ? -8 : 8) : 0);
    ray(peak.t, F.radius, 'ray-peak');
    label(peak.t, near, 'peak', 'label-peak', close ? (peakLower ? 8 : -8) : 0);
    const [px, py] = polarPoint(peak.t, axis.toRadius(peak.value));
    svgEl('circle', { cx: px, cy: py, r: 4, class: 'dot-peak' }, this.g.labels);
    if (plot.compare) ray(plot.compare.peak.t, F.radius, 'ray-compare-peak');
    if (state.pickedLight !== null) {
      ray(state.pickedLight, F.radius, 'ray-light');
      label(state.pickedLight, F.radius + 62, 'l (picked)', 'label-light');
    }
  }

  private updateHandle(thetaDeg: number): void {
    this.thetaDeg = thetaDeg;
    const [x, y] = polarPoint(-thetaDeg * DEG_TO_RAD, LOBE_FRAME.radius);
    setAttrs(this.handle, { cx: x, cy: y, 'aria-valuenow': thetaDeg, 'aria-valuetext': `${thetaDeg.toFixed(1)}° from the normal` });
    setAttrs(this.hit, { x2: x, y2: y });
  }

  private describe(plot: LobePlot, state: LobeViewState): void {
    const r = lobeReadout(plot);
    const quantity = r.quantity === 'fr-cos' ? 'f_r cos θl' : 'f_r';
    const where = r.phi === 0 ? 'in the plane of incidence' : `in the slice at φ = ${r.phi.toFixed(0)}° from the plane of incidence`;
    this.title.textContent = `BRDF lobe: ${quantity} ${where}, ${r.main.model}`;
    const sentences = [
      `Polar plot, ${state.scale} radial scale up to ${sig(radialAxis(state.scale, plot.max, 1).domain[1])} per steradian; the normal points up.`,
      `View direction at ${r.theta.toFixed(1)}° from the normal; roughness ${r.roughness.toFixed(2)}, metallic ${r.metallic.toFixed(2)}, albedo ${r.albedoHex}.`,
      `The total peaks at ${r.main.peak.angle.toFixed(1)}° with ${sig(r.main.peak.value)} per steradian; the mirror direction${r.phi === 0 ? '' : ' (projected)'} is at ${r.mirror.toFixed(1)}°, the specular peak ${signed(r.main.offSpecular)}° from it.`,
    ];
    if (r.main.directionalAlbedo !== null) sentences.push(`Directional albedo E(n·v) = ${r.main.directionalAlbedo.toFixed(3)}.`);
    if (r.compare) sentences.push(`Compared with ${r.compare.model}: its total peaks at ${r.compare.peak.angle.toFixed(1)}° with ${sig(r.compare.peak.value)} per steradian.`);
    if (state.pickedLight !== null) sentences.push(`The picked light direction is at ${(state.pickedLight * RAD_TO_DEG).toFixed(1)}°.`);
    this.desc.textContent = sentences.join(' ');
  }

  private installPointer(): void {
    let dragging: number | null = null;
    const toTheta = (e: PointerEvent) => {
      const p = svgPoint(this.overlay, e.clientX, e.clientY);
      if (!p) return;
      const x = p.x - LOBE_FRAME.cx;
      const y = p.y - LOBE_FRAME.cy;
      // Signed angle from the normal (up); v is drawn on the left, so either side maps to |t|.
      const t = Math.atan2(x, -y);
      this.input.setTheta(Math.min(90, Math.abs(t) * RAD_TO_DEG), 'pointer');
    };
    const start = (e: PointerEvent) => {
      if (e.button !== 0) return;
      dragging = e.pointerId;
      (e.target as Element).setPointerCapture?.(e.pointerId);
      this.handle.focus();
      e.preventDefault();
    };
    const targets: SVGElement[] = [this.handle, this.hit];
    for (const el of targets) {
      el.addEventListener('pointerdown', start);
      el.addEventListener('pointermove', (e) => { if (dragging === e.pointerId) toTheta(e); });
      el.addEventListener('pointerup', (e) => { if (dragging === e.pointerId) { toTheta(e); dragging = null; } });
      el.addEventListener('pointercancel', () => { dragging = null; });
    }
  }

  private installKeyboard(): void {
    this.handle.addEventListener('keydown', (e) => {
      const step = e.shiftKey ? 0.1 : 1;
      const keys: Record<string, () => void> = {
        ArrowRight: () => this.input.stepTheta(step, 'keyboard'),
        ArrowUp: () => this.input.stepTheta(step, 'keyboard'),
        ArrowLeft: () => this.input.stepTheta(-step, 'keyboard'),
        ArrowDown: () => this.input.stepTheta(-step, 'keyboard'),
        PageUp: () => this.input.stepTheta(10, 'keyboard'),
        PageDown: () => this.input.stepTheta(-10, 'keyboard'),
        Home: () => this.input.thetaTo(0, 'keyboard'),
        End: () => this.input.thetaTo(MAX_VIEW_ANGLE_DEG, 'keyboard'),
      };
      const act = keys[e.key];
      if (!act) return;
      e.preventDefault();
      act();
    });
  }
}

/** Degrees the 3D camera turns per arrow key press, and per pixel of drag. */
const ORBIT_KEY_STEP_DEG = 10;
const ORBIT_DRAG_DEG_PER_PX = 0.5;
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

/**
 * The 3D view: the lobe over the hemisphere (src/plots/lobe3d.ts) as a three.js surface drawn by
 * the page's one renderer. It rebuilds its mesh only when the lobe's parameters or scale change
 * (not for a comparison model or a picked light, which it does not show), and asks the renderer
 * for a draw only then or when the camera moves: zero draws while idle.
 */
class Lobe3dView implements LobeView, RenderClient {
  readonly canvas: HTMLCanvasElement;
  readonly renderId: string;
  private readonly scene = new Lobe3dScene();
  private handle: ClientHandle | null = null;
  private mesh: LobeMesh | null = null;
  private key = '';
  private last: { plot: LobePlot; state: LobeViewState } | null = null;
  private azimuth = -30;
  private elevation = 25;
  private rebuilds = 0;

  constructor(private readonly host: HTMLElement, uid: string) {
    this.canvas = host.querySelector('canvas')!;
    this.renderId = `${uid}-3d`;
    this.installPointer();
    this.installKeyboard();
  }

  /** Show (and register with the page renderer) or hide (and unregister). */
  setEnabled(on: boolean): void {
    this.host.hidden = !on;
    if (on && !this.handle) {
      this.handle = getPageRenderer().register(this);
      if (this.last) this.render(this.last.plot, this.last.state);
      this.handle.invalidate();
    } else if (!on && this.handle) {
      this.handle.dispose();
      this.handle = null;
    }
  }

  render(plot: LobePlot, state: LobeViewState): void {
    this.last = { plot, state };
    if (!this.handle) return; // off: build when shown
    const p = plot.main.params;
    const key = JSON.stringify([p.material, p.lobe, p.thetaV, p.quantity, p.channel, state.scale]);
    if (key === this.key) return;
    this.key = key;
    this.mesh = buildLobeMesh(p, state.scale);
    this.scene.setMesh(this.mesh);
    this.rebuilds++;
    this.describe();
    this.handle.invalidate();
  }

  draw(renderer: WebGLRenderer, width: number, height: number): void {
    this.scene.draw(renderer, width, height);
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

  private orbit(dAzimuth: number, dElevation: number): void {
    const [lo, hi] = ORBIT_ELEVATION_RANGE;
    const az = (((this.azimuth + dAzimuth + 180) % 360) + 360) % 360 - 180;
    const el = Math.min(hi, Math.max(lo, this.elevation + dElevation));
    if (az === this.azimuth && el === this.elevation) return;
    this.azimuth = az;
    this.elevation = el;
    this.scene.setCamera(az, el);
    this.describe();
    this.handle?.invalidate();
  }

  private describe(): void {
    const m = this.mesh;
    const plot = this.last?.plot;
    if (!m || !plot) return;
    const r = lobeReadout(plot);
    const quantity = r.quantity === 'fr-cos' ? 'f_r cos θl' : 'f_r';
    const d = m.peak.direction;
    const inPlane = signedIncidenceAngle(d);
    const where = Number.isNaN(inPlane)
      ? `${(Math.acos(Math.min(1, d[2])) * RAD_TO_DEG).toFixed(0)}° from the normal at azimuth ${(Math.atan2(d[1], d[0]) * RAD_TO_DEG).toFixed(0)}°`
      : `${(inPlane * RAD_TO_DEG).toFixed(0)}° from the normal in the plane of incidence`;
    this.canvas.setAttribute('aria-label',
      `3D BRDF lobe: ${quantity} over the hemisphere, ${this.last!.state.scale} scale, coloured by value, ${r.main.model}; ` +
      `roughness ${r.roughness.toFixed(2)}, metallic ${r.metallic.toFixed(2)}, view angle ${r.theta.toFixed(1)}°; ` +
      `peak toward ${where} with ${sig(m.peak.value)} per steradian; arrows show n, v and the mirror direction; ` +
      `camera azimuth ${this.azimuth.toFixed(0)}°, elevation ${this.elevation.toFixed(0)}°.`);
  }

  private installPointer(): void {
    let drag: { id: number; x: number; y: number } | null = null;
    this.canvas.addEventListener('pointerdown', (e) => {
      if (e.button !== 0) return;
      drag = { id: e.pointerId, x: e.clientX, y: e.clientY };
      this.canvas.setPointerCapture?.(e.pointerId);
      this.canvas.focus();
      e.preventDefault();
    });
    this.canvas.addEventListener('pointermove', (e) => {
      if (!drag || e.pointerId !== drag.id) return;
      const dx = e.clientX - drag.x;
      const dy = e.clientY - drag.y;
      drag.x = e.clientX;
      drag.y = e.clientY;
      // Dragging right turns the lobe right (the camera moves left); dragging down looks from higher up.
      this.orbit(-dx * ORBIT_DRAG_DEG_PER_PX, dy * ORBIT_DRAG_DEG_PER_PX);
    });
    const end = (e: PointerEvent) => { if (drag && e.pointerId === drag.id) drag = null; };
    this.canvas.addEventListener('pointerup', end);
    this.canvas.addEventListener('pointercancel', end);
  }

  private installKeyboard(): void {
    this.canvas.addEventListener('keydown', (e) => {
      const step = e.shiftKey ? 1 : ORBIT_KEY_STEP_DEG;
      const moves: Record<string, [number, number]> = {
        ArrowLeft: [step, 0],
        ArrowRight: [-step, 0],
        ArrowUp: [0, step],
        ArrowDown: [0, -step],
      };
      const m = moves[e.key];
      if (!m) return;
      e.preventDefault();
      this.orbit(m[0], m[1]);
    });
  }
}

type LobeProps = { -readonly [K in keyof LobeValues]: LobeValues[K] };

// Properties for every schema parameter (camelCase), through the same validation as attributes.
for (const name of Object.keys(LOBE_SCHEMA) as LobeParamName[]) {
  Object.defineProperty(PbrLobe.prototype, name, {
    configurable: true,
    enumerable: true,
    get(this: PbrLobe) {
      return (this as unknown as { store: ParamStore<typeof LOBE_SCHEMA> }).store.values[name];
    },
    set(this: PbrLobe, value: unknown) {
      (this as unknown as { store: ParamStore<typeof LOBE_SCHEMA> }).store.set(name, value, 'property');
    },
  });
}

// eslint-disable-next-line @typescript-eslint/no-empty-object-type
export interface PbrLobe extends LobeProps {}

if (!customElements.get('pbr-lobe')) customElements.define('pbr-lobe', PbrLobe);

declare global {
  interface HTMLElementTagNameMap {
    'pbr-lobe': PbrLobe;
  }
}
