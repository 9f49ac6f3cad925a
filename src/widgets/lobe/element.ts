/**
 * <pbr-lobe>: the BRDF lobe as a 2D polar plot in a plane through the normal (the plane of
 * incidence, or an out-of-plane slice at azimuth phi): f_r cos(theta_l) or f_r, linear or log,
 * with the diffuse, specular and total curves, an optional comparison model, the mirror and
 * peak directions, and the view direction as a draggable, focusable handle (./polar-view.ts);
 * and the same lobe over the whole hemisphere as a 3D surface (./view3d.ts).
 *
 * Every parameter of LOBE_SCHEMA (src/state/lobe.ts) is an attribute (kebab-case) and a
 * property (camelCase), through the base element (../base/element.ts), which also fires
 * `change` (`{ name, value, source }`, also for `compare`), shows messages and checks for
 * unknown attributes. Common attribute: `compact` (no panel). Own attributes:
 * compare ("geometry:..." "fresnel:exact" "shading:blinn-phong"; ./compare.ts), follow-pick
 * (boolean, or the id of the <pbr-material> to follow), view (2d|3d|both; default 2d: the view
 * switch is shown, and a 2D-only lobe makes no WebGL context). `readout` holds the plotted
 * numbers (./readout.ts). Pointer and keys: ./interaction.ts.
 */
import { unsafeCSS } from '@lit/reactive-element';
import type { Material } from '../../brdf';
import { hexToLinear } from '../../color/srgb';
import { attributeText, quoted } from '../../format';
import type { PropertyValues } from '@lit/reactive-element';
import type { ChangeSource, ParamChange } from '../../state/schema';
import { LOBE_SCHEMA, MAX_VIEW_ANGLE_DEG, type LobeSchema, type LobeValues } from '../../state/lobe';
import { lobeModel } from '../../plots/lobe';
import { buildLobePlot, lobeCsv, lobeReadout, RAD_TO_DEG, type LobeInput, type LobePlot } from '../../plots/lobe-plot';
import { LOBE_FRAME, radialAxis } from '../../plots/polar';
import { toCsv } from '../../plots/csv';
import { PbrElement, defineWidget } from '../base/element';
import { buildPanelWithMore, schemaControl, selectControls, type Control } from '../base/controls';
import { downloadText } from '../base/download';
import { PLOT_STYLES, WIDGET_STYLES } from '../base/styles';
import { ComparePicker, Comparison } from './compare';
import { followedPick, lobeOfPick } from './follow-pick';
import type { ThetaInput } from './interaction';
import { PolarLobeView } from './polar-view';
import { legendElements, readoutHtml, type LobeElementReadout, type LobeViewState } from './readout';
import { LOBE_TEMPLATE } from './template';
import { Lobe3dView, type Lobe3dState } from './view3d';
import STYLES from './styles.css?inline';
import { setHtml } from '../base/html';
import { combinedSvg, rasterizeSvg, plotSvgs, type WidgetExports } from '../base/exports';
import { DEFAULT_CAMERA } from '../../gl/lobe3d/constants';
import type { LinkValue } from '../../state/link';

export type { LobeElementReadout } from './readout';
export type { Lobe3dState } from './view3d';

type LobeParamName = keyof LobeSchema & string;

export type LobeViewMode = '2d' | '3d' | 'both';
const VIEW_MODES: readonly { value: LobeViewMode; label: string }[] = [
  { value: '2d', label: '2D plot' },
  { value: '3d', label: '3D surface' },
  { value: 'both', label: 'Both' },
];

/** The panel's groups (the view angle is the handle of v; in 3D-only mode a slider of its own). */
const CONTROL_GROUPS = {
  Material: ['albedo', 'metallic', 'roughness'],
  Plot: ['phi', 'quantity', 'scale', 'channel'],
  Model: ['shading', 'geometry', 'fresnel', 'diffuse', 'multiScatter'],
} as const satisfies Record<string, readonly LobeParamName[]>;

export class PbrLobe extends PbrElement<LobeSchema> {
  static override schema = LOBE_SCHEMA;
  static override commonAttributes = ['compact', 'controls'] as const;
  static override extraAttributes = ['compare', 'follow-pick', 'view'];
  static override template = LOBE_TEMPLATE;
  /** The shared rules, then plots.css, then the lobe's own (the cascade order it always had). */
  static override styles = [WIDGET_STYLES, PLOT_STYLES, unsafeCSS(STYLES)];

  private readonly polarView: PolarLobeView;
  private readonly view3d: Lobe3dView;
  private readonly els: { readout: HTMLElement; legend: HTMLElement; plot: HTMLElement; theta3d: HTMLElement; viewSelect: HTMLSelectElement };
  private readonly controlsShown = new Map<LobeParamName, Control>();
  private readonly comparePicker = new ComparePicker('c-compare', (text) => this.writeCompare(text, 'control'));
  private viewMode: LobeViewMode = '2d';
  private readonly comparison = new Comparison();
  /** Where the next `compare` attribute change comes from (the picker and the property write it). */
  private compareSource: ChangeSource = 'attribute';
  private pickedLight: number | null = null;
  private applyingPick = false;
  private plot: LobePlot | null = null;
  private dirty = true;
  private scheduled = false;

  constructor() {
    super();
    const q = <T extends Element>(sel: string) => this.root.querySelector(sel) as T;
    this.els = { readout: q('.readout'), legend: q('.legend'), plot: q('.plot-wrap'), theta3d: q('.theta3d'), viewSelect: q('#view-select') };
    const theta: ThetaInput = {
      setTheta: (deg, source) => this.setTheta(deg, source),
      stepTheta: (delta, source) => this.setTheta(this.store.values.theta + delta, source),
      thetaTo: (deg, source) => this.setTheta(deg, source),
    };
    this.polarView = new PolarLobeView(this.els.plot, theta);
    this.view3d = new Lobe3dView(q<HTMLElement>('.view3d'), this);
    for (const m of VIEW_MODES) this.els.viewSelect.add(new Option(m.label, m.value));
    this.els.viewSelect.addEventListener('change', () => this.setAttribute('view', this.els.viewSelect.value));
    q<HTMLButtonElement>('.csv').addEventListener('click', () => this.downloadCsv());
    this.buildControls();
  }

  override connectedCallback(): void {
    super.connectedCallback();
    document.addEventListener('pbr-pick', this.onPick);
    this.view3d.setEnabled(this.viewMode !== '2d');
    this.invalidate();
  }

  override disconnectedCallback(): void {
    super.disconnectedCallback();
    document.removeEventListener('pbr-pick', this.onPick);
    this.view3d.setEnabled(false);
  }

  /** The plotted numbers (degrees; values per steradian), computed now if a change is pending. */
  /** The polar plot (SVG, or a PNG of it at twice the resolution); the CSV has its own button. */
  override get exports(): WidgetExports {
    const svg = () => combinedSvg(plotSvgs(this.els.plot));
    return {
      image: async () => {
        const doc = svg();
        return doc ? rasterizeSvg(doc) : null;
      },
      svg,
    };
  }

  get readout(): LobeElementReadout {
    const plot = this.flush();
    const axis = radialAxis(this.store.values.scale, plot.max, LOBE_FRAME.radius);
    return {
      ...lobeReadout(plot),
      scale: this.store.values.scale,
      axis: axis.domain,
      compareAttribute: this.comparison.text,
      pickedLight: this.pickedLight === null ? null : this.pickedLight * RAD_TO_DEG,
      messages: this.messages,
    };
  }

  /** The CSV of the plotted data (what "Download CSV" saves). */
  get csv(): string {
    return toCsv(lobeCsv(this.flush()));
  }

  /** The comparison, as compare-attribute text ('' for none). */
  get compare(): string {
    return this.comparison.text;
  }

  set compare(text: string) {
    this.writeCompare(attributeText(text), 'property');
  }

  /** Which views are shown: the 2D polar plot, the 3D surface, or both. */
  get view(): LobeViewMode {
    return this.viewMode;
  }

  set view(mode: LobeViewMode) {
    this.setAttribute('view', attributeText(mode));
  }

  /** What the 3D view shows (null while it is off): its mesh peak and camera. For tests. */
  get view3dState(): Lobe3dState | null {
    if (this.viewMode === '2d') return null;
    this.flush();
    return this.view3d.state();
  }

  /** Follow the picks of a <pbr-material> on the page (the attribute may name one by id). */
  get followPick(): boolean {
    return this.hasAttribute('follow-pick');
  }

  set followPick(on: boolean) {
    this.toggleAttribute('follow-pick', Boolean(on));
  }

  protected override updated(changed: PropertyValues<this>): void {
    super.updated(changed);
    if (changed.has('controls')) this.buildControls();
  }

  protected override extraAttributeChanged(attr: string, value: string | null): void {
    if (attr === 'compare') this.setCompare(value);
    else if (attr === 'view') this.applyViewMode(value);
    // follow-pick is read when a pick arrives
  }

  /** Lobe3dOwner: the 3D camera turned; the change event names it `camera` ([azimuth, elevation], degrees). */
  cameraChanged(camera: readonly [number, number], source: ChangeSource): void {
    this.fireChange('camera', [...camera], source);
  }

  /** The 3D camera, in a link when it was turned. */
  protected override linkExtras(): Record<string, LinkValue> | null {
    const camera = this.view3d.camera;
    return camera[0] === DEFAULT_CAMERA[0] && camera[1] === DEFAULT_CAMERA[1] ? null : { camera };
  }

  protected override applyLinkExtras(extras: Readonly<Record<string, unknown>>): string[] {
    const bad: string[] = [];
    for (const [name, value] of Object.entries(extras)) {
      const ok = name === 'camera' && Array.isArray(value) && value.length === 2 && value.every((v) => typeof v === 'number' && Number.isFinite(v));
      if (ok) this.view3d.setCamera(value[0] as number, value[1] as number, 'link');
      else bad.push(name);
    }
    return bad;
  }

  protected paramChanged({ name }: ParamChange): void {
    if ((name === 'theta' || name === 'phi') && !this.applyingPick) this.pickedLight = null;
    this.controlsShown.get(name as LobeParamName)?.sync();
    this.invalidate();
  }

  // ---- state ---------------------------------------------------------------------------------

  private input(): LobeInput {
    const p = this.store.values;
    const material: Material = { albedo: hexToLinear(p.albedo), metallic: p.metallic, roughness: p.roughness };
    const lobe = lobeModel({ geometry: p.geometry, fresnel: p.fresnel, diffuse: p.diffuse, multiScatter: p.multiScatter }, p.shading);
    return { material, lobe, compare: this.comparison.model(lobe), thetaDeg: p.theta, phiDeg: p.phi, quantity: p.quantity, channel: p.channel };
  }

  /** The view angle from the handle or the 3D-mode slider, to 0.1°, in [0, MAX_VIEW_ANGLE_DEG]. */
  private setTheta(deg: number, source: ChangeSource): void {
    this.store.set('theta', Math.round(Math.min(MAX_VIEW_ANGLE_DEG, Math.max(0, deg)) * 10) / 10, source);
    this.controlsShown.get('theta')?.sync();
  }

  /** Write the `compare` attribute on behalf of `source` (its change event names that source). */
  private writeCompare(text: string, source: ChangeSource): void {
    this.compareSource = source;
    try {
      this.setAttribute('compare', text);
    } finally {
      this.compareSource = 'attribute';
    }
  }

  private setCompare(raw: string | null): void {
    const { changed, message } = this.comparison.read(raw);
    this.setMessage('compare', message);
    this.comparePicker.sync(this.comparison.text);
    this.invalidate();
    if (changed) this.fireChange('compare', this.comparison.text, this.compareSource);
  }

  private readonly onPick = (e: Event): void => {
    const d = followedPick(e, this.getAttribute('follow-pick'));
    if (!d) return;
    const picked = lobeOfPick(d);
    this.applyingPick = true;
    try {
      for (const [name, value] of picked.values) this.store.set(name, value, 'property');
      if (picked.light !== null) this.pickedLight = picked.light;
    } finally {
      this.applyingPick = false;
    }
    for (const c of this.controlsShown.values()) c.sync();
    this.invalidate();
  };

  // ---- rendering (batched: one redraw per microtask, or at once when the readout is read) ----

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
    this.els.legend.replaceChildren(...legendElements(plot));
    setHtml(this.els.readout, readoutHtml(plot));
    return plot;
  }

  // ---- the DOM parts -------------------------------------------------------------------------

  /** The panel (hidden by CSS when compact), with the comparison picker in the Model group. */
  private buildControls(): void {
    // `controls` chooses what the panel shows (every group without it); the rest is behind "More controls".
    const selection = selectControls(this.getAttribute('controls'), CONTROL_GROUPS, LOBE_SCHEMA, Object.keys(CONTROL_GROUPS));
    this.setMessage('controls', selection.message);
    const panel = buildPanelWithMore(this.store, CONTROL_GROUPS, {}, selection.names, this.controlsShown);
    const host = this.root.querySelector('.controls')!;
    host.replaceChildren(...panel);
    // The comparison picker goes in the Model group, wherever that group is.
    const model = [...host.querySelectorAll('fieldset')].find((f) => f.querySelector('legend')?.textContent === 'Model');
    (model ?? host).append(this.comparePicker.row);
    this.comparePicker.sync(this.comparison.text);
    // In 3D-only mode the 2D plot's handle of v is hidden: a slider sets the view angle instead.
    const theta = schemaControl(this.store, 'theta', 'c', (v) => this.setTheta(v as number, 'control'));
    this.controlsShown.set('theta', theta);
    this.els.theta3d.append(theta.row);
  }

  private applyViewMode(raw: string | null): void {
    const mode = VIEW_MODES.find((m) => m.value === raw)?.value ?? '2d';
    this.setMessage('view', raw !== null && mode !== raw ? `view=${quoted(raw)} is not 2d, 3d or both; showing 2d.` : null);
    this.viewMode = mode;
    this.els.viewSelect.value = mode;
    this.els.plot.hidden = mode === '3d';
    this.els.legend.hidden = mode === '3d'; // the legend names the 2D curves
    this.els.theta3d.hidden = mode !== '3d';
    this.view3d.setEnabled(mode !== '2d' && this.isConnected);
    if (mode !== '2d') this.invalidate();
  }

  private downloadCsv(): void {
    const p = this.store.values;
    downloadText(`pbr-lobe-theta${p.theta}-phi${p.phi}-r${p.roughness}.csv`, this.csv);
  }
}

export interface PbrLobe extends LobeValues {}
defineWidget('pbr-lobe', PbrLobe);

declare global {
  interface HTMLElementTagNameMap {
    'pbr-lobe': PbrLobe;
  }
}
