/**
 * <pbr-material>: a sphere (or plane) under one to three lights, shaded by the GLSL
 * Cook-Torrance BRDF, with a control per parameter and per term, pixel picking against the TS
 * reference, and equation links (hovering a term of a formula shows that term alone).
 *
 * Every parameter of MATERIAL_SCHEMA (src/state/material.ts) is an attribute (kebab-case) and a
 * property (camelCase), through the base element (../base/element.ts), which also fires
 * `change`, shows messages and checks for unknown attributes. Common attributes: `compact`
 * (canvas only), `label` and `controls` (space-separated group or parameter names; see
 * CONTROL_GROUPS). Pointer and keys: ./interaction.ts. A pick fires `pbr-pick` (bubbles,
 * composed) with `detail: PickDetail` (./pick.ts).
 */
import type { PropertyValues } from '@lit/reactive-element';
import type { WebGLRenderer } from 'three';
import { alphaFromRoughness, specularF0 } from '../../brdf/index';
import type { RenderClient } from '../../gl/core/renderer';
import { MaterialView } from '../../gl/material/view';
import { materialFromParams, uniformsFromParams, variantFromParams, type DebugView } from '../../gl/material/params';
import { hexToLinear } from '../../color/srgb';
import {
  CONTROL_GROUPS,
  DEFAULT_CONTROLS,
  GROUP_LABELS,
  LINKABLE_TERMS,
  MATERIAL_SCHEMA,
  TERM_NAMES,
  type LinkableTerm,
  type MaterialParamName,
  type MaterialParams,
  type MaterialSchema,
} from '../../state/material';
import type { ChangeSource, ParamChange } from '../../state/schema';
import { PbrElement, defineWidget } from '../base/element';
import { buildPanelWithMore, selectControls, type Control } from '../base/controls';
import { linkPanel, type PanelLink } from './controls-from';
import { RendererHandle } from '../base/renderer';
import { widgetStyles } from '../base/styles';
import { EXPORT_SCALE, type WidgetExports } from '../base/exports';
import { dragModeControl, installKeyboard, installPointer, wrapDegrees, type DragMode, type InteractionTarget } from './interaction';
import { PickEvaluator, pickSentence, pickTable, type PickDetail, type PickHit } from './pick';
import { textAlternative, type MaterialReadout } from './readout';
import { MATERIAL_TEMPLATE } from './template';
import STYLES from './styles.css?inline';

export type { PickDetail } from './pick';
export type { MaterialReadout } from './readout';

export class PbrMaterial extends PbrElement<MaterialSchema> implements RenderClient, InteractionTarget {
  static override schema = MATERIAL_SCHEMA;
  static override commonAttributes = ['compact', 'controls', 'label'] as const;
  /** `controls-from="id"`: no panel of its own; the panel of <pbr-material id="id"> drives both (./controls-from.ts). */
  static override extraAttributes = ['controls-from'];
  static override template = MATERIAL_TEMPLATE;
  static override styles = widgetStyles(STYLES);
  /** Names people reach for first, and what this element calls them. */
  static override attributeHints = {
    'debug-view': 'view="D|G|F|diffuse|specular"',
    'light-theta': 'light-azimuth (0 = beside the camera, 180 = behind the object) and light-elevation',
    mistake: 'mistake-linear-roughness, mistake-no-fresnel, mistake-zero-f0, mistake-baked-lighting (each on/off) or normal-map="tangent|wrong-space"',
  };

  readonly canvas: HTMLCanvasElement;
  dragMode: DragMode = 'light';
  private readonly scene3d = new MaterialView();
  private readonly renderer = new RendererHandle(this, this);
  private readonly els: {
    marker: HTMLElement;
    badge: HTMLElement;
    status: HTMLElement;
    controls: HTMLElement;
    pick: HTMLElement;
  };
  private readonly controlsShown = new Map<MaterialParamName, Control>();
  private panelLink: PanelLink | null = null;
  private readonly picker = new PickEvaluator();
  private linkedTerm: LinkableTerm | null = null;
  private pickHit: PickHit | null = null;
  private pickDetail: PickDetail | null = null;
  private variantKeyShown = '';

  constructor() {
    super();
    const q = <T extends HTMLElement>(sel: string) => this.root.querySelector(sel) as T;
    this.canvas = q<HTMLCanvasElement>('canvas');
    this.els = { marker: q('.marker'), badge: q('.badge'), status: q('.status'), controls: q('.controls'), pick: q('.pick') };
    installPointer(this.canvas, this);
    installKeyboard(this.canvas, this);
    this.applyToView();
    this.buildControls();
  }

  /** The id of the <pbr-material> whose panel drives this one too (no panel here; what the pair compares stays). */
  get controlsFrom(): string | null {
    return this.getAttribute('controls-from');
  }

  set controlsFrom(id: string | null) {
    if (id === null) this.removeAttribute('controls-from');
    else this.setAttribute('controls-from', id);
  }

  /** The sphere drawn again at EXPORT_SCALE (the draw of a frame, at twice the pixels). */
  override get exports(): WidgetExports {
    return { image: async () => this.renderer.snapshot(EXPORT_SCALE) };
  }

  get readout(): MaterialReadout {
    const p = { ...this.store.values };
    return {
      params: p,
      albedoLinear: hexToLinear(p.albedo),
      alpha: alphaFromRoughness(p.roughness),
      F0: specularF0(materialFromParams(p)),
      view: this.effectiveView(),
      linkedTerm: this.linkedTerm,
      pick: this.pickDetail,
    };
  }

  /** RenderClient: draw with the shared renderer (called by src/gl/core/renderer.ts). */
  draw(renderer: WebGLRenderer, width: number, height: number): void {
    this.scene3d.draw(renderer, width, height);
  }

  /**
   * Show one term alone (an equation link) or restore (null). Transient: the `view` parameter
   * is untouched and no change event fires.
   */
  showTermAlone(term: LinkableTerm | null): void {
    if (term !== null && !LINKABLE_TERMS.includes(term)) {
      console.warn(`[pbr] unknown equation term ${String(term)}; ignored.`);
      return;
    }
    if (term === this.linkedTerm) return;
    const before = this.effectiveView();
    this.linkedTerm = term;
    // The denominator has no view of its own: only the words change, so nothing is redrawn.
    this.applyToView(this.effectiveView() !== before);
    this.renderStatus();
    this.renderPick();
  }

  /** Pick the surface point under a canvas position (CSS pixels from the top-left corner). */
  pickAt(x: number, y: number): PickDetail | null {
    const rect = this.canvas.getBoundingClientRect();
    const w = rect.width || 1;
    const h = rect.height || 1;
    const hit = this.scene3d.pick((x / w) * 2 - 1, 1 - (y / h) * 2, w / h);
    if (!hit) {
      this.clearPick('No surface under that point.');
      return null;
    }
    this.pickHit = { x, y, ...hit };
    this.updatePick(true);
    return this.pickDetail;
  }

  clearPick(statusText = ''): void {
    this.pickHit = null;
    this.pickDetail = null;
    this.renderPick();
    this.els.marker.hidden = true;
    if (statusText) this.els.status.textContent = statusText;
  }

  /** InteractionTarget: move the key light or orbit the camera by whole degrees. */
  moveBy(mode: DragMode, dAzimuth: number, dElevation: number, source: ChangeSource): void {
    const p = this.store.values;
    const [az, el] = mode === 'light' ? (['lightAzimuth', 'lightElevation'] as const) : (['cameraAzimuth', 'cameraElevation'] as const);
    this.store.set(az, wrapDegrees(p[az] + dAzimuth), source);
    const spec = MATERIAL_SCHEMA[el];
    this.store.set(el, Math.min(spec.max, Math.max(spec.min, p[el] + dElevation)), source);
  }

  override connectedCallback(): void {
    super.connectedCallback();
    if (this.hasAttribute('controls-from')) this.buildControls();
  }

  override disconnectedCallback(): void {
    super.disconnectedCallback();
    this.panelLink?.disconnect();
    this.panelLink = null;
  }

  protected override extraAttributeChanged(attr: string): void {
    if (attr === 'controls-from') this.buildControls();
  }

  protected override updated(changed: PropertyValues<this>): void {
    super.updated(changed);
    if (changed.has('compact') || changed.has('controls')) this.buildControls();
    if (changed.has('label')) this.applyToView(false);
  }

  protected paramChanged({ name }: ParamChange): void {
    this.applyToView();
    this.controlsShown.get(name as MaterialParamName)?.sync();
    if (name === 'cameraAzimuth' || name === 'cameraElevation' || name === 'surface') this.clearPick();
    else if (this.pickHit) this.updatePick(false);
  }

  // ---- state -> view ---------------------------------------------------------------------

  private effectiveView(): DebugView {
    const t = this.linkedTerm;
    if (t && t !== 'denominator') return t;
    return this.store.values.view;
  }

  private applyToView(redraw = true): void {
    const p = this.store.values;
    const override = this.linkedTerm && this.linkedTerm !== 'denominator' ? this.linkedTerm : null;
    const variant = variantFromParams(p, override);
    const key = JSON.stringify(variant);
    if (key !== this.variantKeyShown) {
      this.scene3d.setVariant(variant);
      this.variantKeyShown = key;
    }
    this.scene3d.setUniforms(uniformsFromParams(p));
    this.scene3d.setCamera(p.cameraAzimuth, p.cameraElevation);
    const label = this.getAttribute('label');
    const description = textAlternative(p, this.effectiveView(), this.linkedTerm);
    this.canvas.setAttribute('aria-label', label ? `${label}. ${description}` : description);
    if (redraw) this.renderer.invalidate();
  }

  private updatePick(announce: boolean): void {
    if (!this.pickHit) return;
    this.pickDetail = this.picker.evaluate(this.pickHit, this.store.values);
    const m = this.els.marker;
    m.style.left = `${this.pickHit.x}px`;
    m.style.top = `${this.pickHit.y}px`;
    m.hidden = false;
    this.renderPick();
    if (announce) {
      this.els.status.textContent = pickSentence(this.pickDetail);
      this.dispatchEvent(new CustomEvent<PickDetail>('pbr-pick', { bubbles: true, composed: true, detail: this.pickDetail }));
    }
  }

  // ---- the DOM parts ---------------------------------------------------------------------

  private renderStatus(): void {
    const t = this.linkedTerm;
    const badge = this.els.badge;
    if (!t) {
      this.els.status.textContent = '';
      badge.hidden = true;
      return;
    }
    this.els.status.textContent =
      t === 'denominator'
        ? 'The denominator 4 (n·l)(n·v) has no picture of its own: it rescales the specular term (see its value in the picked point).'
        : `Showing ${TERM_NAMES[t]}, alone (from the equation).`;
    badge.textContent = t === 'denominator' ? '4 (n·l)(n·v)' : `${t} alone`;
    badge.hidden = false;
  }

  private renderPick(): void {
    const box = this.els.pick;
    const d = this.pickDetail;
    if (!d || this.hasAttribute('compact')) {
      box.hidden = true;
      box.replaceChildren();
      return;
    }
    box.hidden = false;
    box.replaceChildren(pickTable(d, this.linkedTerm));
  }

  private buildControls(): void {
    const host = this.els.controls;
    const compact = this.hasAttribute('compact');
    const selection = selectControls(this.getAttribute('controls'), CONTROL_GROUPS, MATERIAL_SCHEMA, DEFAULT_CONTROLS);
    this.setMessage('controls', selection.message);
    host.hidden = compact;
    this.renderPick();
    if (compact) {
      this.controlsShown.clear();
      host.replaceChildren();
      return;
    }
    if (this.followPanel()) return;
    const panel = buildPanelWithMore(this.store, CONTROL_GROUPS, GROUP_LABELS, selection.names, this.controlsShown);
    const dragMode = dragModeControl(this.dragMode, (mode) => {
      this.dragMode = mode;
    });
    host.replaceChildren(...panel);
    // What dragging moves belongs with the chosen controls, before the "More controls" button.
    host.insertBefore(dragMode, host.querySelector('.more-toggle'));
  }
  /**
   * With `controls-from`, link to the leader and show a note in place of the panel; false (build
   * the own panel) without the attribute or when there is no such leader (with a message).
   */
  private followPanel(): boolean {
    this.panelLink?.disconnect();
    this.panelLink = null;
    const id = this.getAttribute('controls-from');
    this.setMessage('controls-from', null);
    if (id === null || !this.isConnected) return false;
    const link = linkPanel(this, id, new Map(Object.entries(MATERIAL_SCHEMA).map(([name, spec]) => [name, spec.attribute])));
    if (!link.leader) {
      this.setMessage('controls-from', `controls-from="${id}": no other <pbr-material id="${id}"> on the page; this one keeps its own panel.`);
      return false;
    }
    this.panelLink = link;
    this.controlsShown.clear();
    const note = document.createElement('p');
    note.className = 'driven';
    note.textContent = `Its controls: the panel of “${link.leader.getAttribute('label') ?? id}”, which drives both pictures.`;
    this.els.controls.replaceChildren(note);
    return true;
  }
}

export interface PbrMaterial extends MaterialParams {}

defineWidget('pbr-material', PbrMaterial);

declare global {
  interface HTMLElementTagNameMap {
    'pbr-material': PbrMaterial;
  }
}
