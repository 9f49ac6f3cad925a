/**
 * <pbr-material>: a sphere (or plane) under one to three lights, shaded by the GLSL
 * Cook-Torrance BRDF, with a control per parameter and per term, pixel picking against the TS
 * reference, and equation links (hovering a term of a formula shows that term alone).
 *
 * Every parameter of MATERIAL_SCHEMA (src/state/material.ts) is an attribute (kebab-case) and a
 * property (camelCase); a change from any source fires `change` (bubbles, composed) with
 * `detail = { name, value, source }`. Bad input is clamped or refused with a visible message and
 * a console warning; the widget keeps rendering. Extra attributes: `compact` (canvas only) and
 * `controls` (space-separated group or parameter names; see CONTROL_GROUPS).
 *
 * Pointer: drag moves the key light, Shift+drag (or the "Drag moves: camera" switch) orbits the
 * camera, a click picks the point. Keyboard on the focused canvas: arrows move the light,
 * Shift+arrows orbit the camera, Enter or Space picks the centre, Escape clears the pick.
 * A pick fires `pbr-pick` (bubbles, composed) with `detail: PickDetail`.
 */
import type { WebGLRenderer } from 'three';
import type { BrdfTerms, BrdfValue, Material, ResolvedModel, Vec3 } from '../brdf/index';
import { evaluateTerms, evaluateBrdf, evaluateBlinnPhong, directionalReflectance, specularF0, alphaFromRoughness } from '../brdf/index';
import { getPageRenderer, type ClientHandle, type RenderClient } from '../gl/renderer';
import { MaterialView, directionFromAngles } from '../gl/materialView';
import {
  materialFromParams, modelFromParams, uniformsFromParams, variantFromParams, type DebugView,
} from '../gl/materialParams';
import { hexToLinear } from '../state/color';
import {
  CONTROL_GROUPS, DEFAULT_CONTROLS, GROUP_LABELS, LINKABLE_TERMS, MATERIAL_SCHEMA, TERM_NAMES,
  type LinkableTerm, type MaterialParamName, type MaterialParams,
} from '../state/material';
import { ParamStore, attributeToName, formatValue, type ChangeSource } from '../state/schema';
import { renderMessageBox, schemaControl, unknownAttributes, type Control } from './controls';

/** Degrees the light or camera moves per arrow key press. */
const KEY_STEP_DEG = 5;
/** Degrees per CSS pixel of drag. */
const DRAG_DEG_PER_PX = 0.5;
/** A press that moves less than this (CSS px) is a click (a pick), not a drag. */
const CLICK_SLOP_PX = 4;

export interface PickDetail {
  /** Where on the canvas, in CSS pixels from its top-left corner. */
  canvas: { x: number; y: number };
  point: Vec3;
  n: Vec3;
  v: Vec3;
  /** Direction to the key light (the one the readout is for). */
  l: Vec3;
  material: Material;
  model: ResolvedModel;
  /** The shading model the sphere shows ('blinn-phong' is the legacy baseline of lesson 2). */
  shading: 'cook-torrance' | 'blinn-phong';
  /** The reference terms at (n, v, l), or null where the BRDF is zero (light below the horizon). */
  terms: BrdfTerms | null;
  /** f_r at (n, v, l) as the sphere computes it: Cook-Torrance (= terms) or legacy Blinn-Phong. */
  lobes: BrdfValue;
  /**
   * R(v) = integral f_r (n.l) dω_l per channel: the fraction of uniform white light this point
   * reflects toward the viewer (energy conservation: <= 1), from the TS reference.
   */
  reflectance: Vec3;
}

export interface MaterialReadout {
  params: MaterialParams;
  albedoLinear: Vec3;
  alpha: number;
  F0: Vec3;
  /** The debug view shown now (an equation hover overrides the `view` parameter). */
  view: DebugView;
  /** The equation term being pointed at, or null. */
  linkedTerm: LinkableTerm | null;
  pick: PickDetail | null;
}

const NAME_BY_ATTRIBUTE = attributeToName(MATERIAL_SCHEMA);

/** phi steps of the picked point's R(v) integral: ~1e-5 accurate, ~10 ms per pick here. */
const PICK_REFLECTANCE_PHI_STEPS = 64;
const EXTRA_ATTRIBUTES = ['compact', 'controls', 'label'] as const;
let instanceCounter = 0;

export class PbrMaterial extends HTMLElement implements RenderClient {
  static readonly observedAttributes = [...NAME_BY_ATTRIBUTE.keys(), ...EXTRA_ATTRIBUTES];

  readonly canvas: HTMLCanvasElement;
  private readonly store = new ParamStore(MATERIAL_SCHEMA);
  private readonly scene3d = new MaterialView();
  private readonly root: ShadowRoot;
  private readonly els: {
    stage: HTMLElement; marker: HTMLElement; badge: HTMLElement; caption: HTMLElement; status: HTMLElement;
    messages: HTMLElement; controls: HTMLElement; pick: HTMLElement; help: HTMLElement;
  };
  private readonly controls = new Map<MaterialParamName, Control>();
  private handle: ClientHandle | null = null;
  private linkedTerm: LinkableTerm | null = null;
  private pickState: { x: number; y: number; point: Vec3; n: Vec3; v: Vec3 } | null = null;
  private pickDetail: PickDetail | null = null;
  /** The last picked point's R(v) and what it was computed from (see reflectanceAt). */
  private reflectanceCache: { key: unknown[]; value: Vec3 } | null = null;
  private controlsMessage: string | null = null;
  private attributeMessage: string | null = null;
  private dragMode: 'light' | 'camera' = 'light';
  private variantKeyShown = '';
  private autoId: string;

  constructor() {
    super();
    this.autoId = `pbr-material-${++instanceCounter}`;
    this.root = this.attachShadow({ mode: 'open' });
    this.root.innerHTML = `<style>${STYLES}</style>
      <div class="frame">
        <div class="stage">
          <canvas tabindex="0" role="img" aria-describedby="help"></canvas>
          <div class="marker" hidden></div>
          <div class="badge" hidden></div>
        </div>
        <p class="caption" hidden></p>
        <p class="status" aria-live="polite"></p>
        <div class="messages" role="status" hidden><ul></ul></div>
        <div class="controls"></div>
        <section class="pick" hidden aria-label="Picked point"></section>
        <p id="help" class="sr-only">Arrow keys move the light; Shift and arrow keys orbit the camera;
          Enter picks the point at the centre; Escape clears the pick.</p>
      </div>`;
    const q = <T extends HTMLElement>(sel: string) => this.root.querySelector(sel) as T;
    this.canvas = q<HTMLCanvasElement>('canvas');
    this.els = {
      stage: q('.stage'), marker: q('.marker'), badge: q('.badge'), caption: q('.caption'), status: q('.status'),
      messages: q('.messages'), controls: q('.controls'), pick: q('.pick'), help: q('#help'),
    };
    this.store.onChange((c) => this.onParamChange(c.name as MaterialParamName, c.source));
    this.store.onMessages(() => this.renderMessages());
    this.installPointer();
    this.installKeyboard();
    this.applyToView();
    this.buildControls();
  }

  /** Key of this widget in the renderer's stats: its id, or an automatic one. */
  get renderId(): string {
    return this.id || this.autoId;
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

  /** Messages currently shown for bad input. */
  get messages(): string[] {
    const m = this.store.allMessages();
    if (this.controlsMessage) m.push(this.controlsMessage);
    if (this.attributeMessage) m.push(this.attributeMessage);
    return m;
  }

  connectedCallback(): void {
    this.checkUnknownAttributes();
    this.handle ??= getPageRenderer().register(this);
    this.handle.invalidate();
  }

  disconnectedCallback(): void {
    this.handle?.dispose();
    this.handle = null;
  }

  attributeChangedCallback(attr: string, _old: string | null, value: string | null): void {
    if (attr === 'compact' || attr === 'controls') {
      this.buildControls();
      return;
    }
    if (attr === 'label') {
      this.els.caption.textContent = value ?? '';
      this.els.caption.hidden = !value;
      this.applyToView(false);
      return;
    }
    const name = NAME_BY_ATTRIBUTE.get(attr) as MaterialParamName | undefined;
    if (!name) return;
    if (value === null) {
      this.store.clearMessage(name);
      this.store.set(name, MATERIAL_SCHEMA[name].default, 'attribute');
    } else {
      this.store.set(name, value, 'attribute');
    }
  }

  /** RenderClient: draw with the shared renderer (called by src/gl/renderer.ts). */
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
    this.pickState = { x, y, ...hit };
    this.updatePick(true);
    return this.pickDetail;
  }

  clearPick(statusText = ''): void {
    this.pickState = null;
    this.pickDetail = null;
    this.renderPick();
    this.els.marker.hidden = true;
    if (statusText) this.els.status.textContent = statusText;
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
    const description = describe(p, this.effectiveView(), this.linkedTerm);
    this.canvas.setAttribute('aria-label', label ? `${label}. ${description}` : description);
    if (redraw) this.handle?.invalidate();
  }

  private onParamChange(name: MaterialParamName, source: ChangeSource): void {
    this.applyToView();
    this.syncControl(name);
    if (name === 'cameraAzimuth' || name === 'cameraElevation' || name === 'surface') {
      this.clearPick();
    } else if (this.pickState) {
      this.updatePick(false);
    }
    if (this.isConnected) {
      this.dispatchEvent(new CustomEvent('change', {
        bubbles: true, composed: true, detail: { name, value: this.store.values[name], source },
      }));
    }
  }

  private updatePick(announce: boolean): void {
    const s = this.pickState;
    if (!s) return;
    const p = this.store.values;
    const material = materialFromParams(p);
    const model = modelFromParams(p);
    const l = directionFromAngles(p.lightAzimuth, p.lightElevation);
    const terms = evaluateTerms(material, s.n, s.v, l, model);
    const shading = p.shading;
    const brdf = (toLight: Vec3): BrdfValue => shading === 'blinn-phong'
      ? evaluateBlinnPhong(material, s.n, s.v, toLight)
      : evaluateBrdf(material, s.n, s.v, toLight, model);
    const reflectance = this.reflectanceAt(brdf, material, model, shading, s.n, s.v);
    this.pickDetail = { canvas: { x: s.x, y: s.y }, point: s.point, n: s.n, v: s.v, l, material, model, shading, terms, lobes: brdf(l), reflectance };
    const m = this.els.marker;
    m.style.left = `${s.x}px`;
    m.style.top = `${s.y}px`;
    m.hidden = false;
    this.renderPick();
    if (announce) {
      this.els.status.textContent = terms
        ? `Picked a point: n·l ${terms.NdotL.toFixed(3)}, D ${fmt(terms.D)}, G ${fmt(terms.G)}.`
        : 'Picked a point where the light is below the horizon: the BRDF is zero there.';
      this.dispatchEvent(new CustomEvent<PickDetail>('pbr-pick', { bubbles: true, composed: true, detail: this.pickDetail }));
    }
  }

  /**
   * R(v) of the picked point, the slow part of a pick. It depends only on the material, the
   * model, the shading and the point's n and v (not on the lights or the display), so it is
   * recomputed only when one of those changes; each pick gets its own copy of the array.
   */
  private reflectanceAt(
    brdf: (toLight: Vec3) => BrdfValue, material: Material, model: ResolvedModel, shading: PickDetail['shading'], n: Vec3, v: Vec3,
  ): Vec3 {
    const key: unknown[] = [shading, ...material.albedo, material.metallic, material.roughness, ...Object.values(model), ...n, ...v];
    const cached = this.reflectanceCache;
    if (cached && cached.key.length === key.length && cached.key.every((k, i) => Object.is(k, key[i]))) {
      return [...cached.value];
    }
    const total = (toLight: Vec3): Vec3 => {
      const f = brdf(toLight);
      return [f.diffuse[0] + f.specular[0], f.diffuse[1] + f.specular[1], f.diffuse[2] + f.specular[2]];
    };
    const value = directionalReflectance(total, n, v, alphaFromRoughness(material.roughness), PICK_REFLECTANCE_PHI_STEPS);
    this.reflectanceCache = { key, value };
    return [...value];
  }

  // ---- rendering of the DOM parts -------------------------------------------------------

  private renderStatus(): void {
    const t = this.linkedTerm;
    const badge = this.els.badge;
    if (!t) {
      this.els.status.textContent = '';
      badge.hidden = true;
      return;
    }
    const text = t === 'denominator'
      ? 'The denominator 4 (n·l)(n·v) has no picture of its own: it rescales the specular term (see its value in the picked point).'
      : `Showing ${TERM_NAMES[t]}, alone (from the equation).`;
    this.els.status.textContent = text;
    badge.textContent = t === 'denominator' ? '4 (n·l)(n·v)' : `${t} alone`;
    badge.hidden = false;
  }

  private renderMessages(): void {
    renderMessageBox(this.els.messages, this.messages);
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
    const rows: [string, string, string?][] = [
      ['n', vec(d.n)], ['v', vec(d.v)], ['l', vec(d.l)],
    ];
    const t = d.terms;
    if (t && d.shading === 'blinn-phong') {
      rows.push(
        ['h', vec(t.h)],
        ['n·l, n·v', `${t.NdotL.toFixed(3)}, ${t.NdotV.toFixed(3)}`],
        ['n·h', t.NdotH.toFixed(3)],
        ['diffuse f_d (r, g, b)', rgb(d.lobes.diffuse), 'diffuse'],
        ['highlight k_s (n·h)^s (r, g, b)', rgb(d.lobes.specular), 'specular'],
      );
    } else if (t) {
      rows.push(
        ['h', vec(t.h)],
        ['n·l, n·v', `${t.NdotL.toFixed(3)}, ${t.NdotV.toFixed(3)}`],
        ['n·h, v·h', `${t.NdotH.toFixed(3)}, ${t.VdotH.toFixed(3)}`],
        ['α = roughness²', fmt(t.alpha)],
        ['D', fmt(t.D), 'D'],
        ['G', fmt(t.G), 'G'],
        ['4 (n·l)(n·v)', fmt(4 * t.NdotL * t.NdotV), 'denominator'],
        ['F (r, g, b)', rgb(t.F), 'F'],
        ['diffuse f_d (r, g, b)', rgb(t.diffuse), 'diffuse'],
        ['specular f_s (r, g, b)', rgb(t.specular), 'specular'],
      );
    }
    rows.push(['reflected energy R(v), white light = 1 (r, g, b)', rgb(d.reflectance)]);
    const table = document.createElement('table');
    const caption = document.createElement('caption');
    const model = d.shading === 'blinn-phong' ? 'legacy Blinn-Phong: no D, G or F' : 'TS reference';
    caption.textContent = t
      ? `Picked point (${model}, key light; values per steradian where a BRDF)`
      : 'Picked point: the light is below the horizon, so the BRDF is zero';
    table.append(caption);
    for (const [label, value, term] of rows) {
      const tr = document.createElement('tr');
      if (term && term === this.linkedTerm) tr.className = 'linked';
      const th = document.createElement('th');
      th.scope = 'row';
      th.textContent = label;
      const td = document.createElement('td');
      td.textContent = value;
      tr.append(th, td);
      table.append(tr);
    }
    box.replaceChildren(table);
  }

  /** An attribute that is neither ours nor global is most likely a typo: say so, with a guess. */
  private checkUnknownAttributes(): void {
    const known = new Set<string>(PbrMaterial.observedAttributes);
    const unknown = unknownAttributes(this, PbrMaterial.observedAttributes);
    const message = unknown.length
      ? unknown.map((a) => `${a} is not an attribute of <pbr-material>${suggest(a, known)}`).join('; ') + '; ignored.'
      : null;
    if (message !== this.attributeMessage) {
      this.attributeMessage = message;
      if (message) console.warn(`[pbr] ${message}`);
      this.renderMessages();
    }
  }

  // ---- controls ---------------------------------------------------------------------------

  private selectedControls(): Set<MaterialParamName> {
    const raw = this.getAttribute('controls');
    const tokens = raw === null ? [...DEFAULT_CONTROLS] : raw.split(/[\s,]+/).filter(Boolean);
    const out = new Set<MaterialParamName>();
    const unknown: string[] = [];
    for (const tok of tokens) {
      const group = CONTROL_GROUPS[tok];
      if (group) for (const n of group) out.add(n);
      else if (tok in MATERIAL_SCHEMA) out.add(tok as MaterialParamName);
      else if (tok !== 'none') unknown.push(tok);
    }
    const message = unknown.length
      ? `controls="${raw}": ${unknown.join(', ')} is not a control group or parameter; ignored.`
      : null;
    if (message !== this.controlsMessage) {
      this.controlsMessage = message;
      if (message) console.warn(`[pbr] ${message}`);
      this.renderMessages();
    }
    return out;
  }

  private buildControls(): void {
    const host = this.els.controls;
    this.controls.clear();
    host.replaceChildren();
    const compact = this.hasAttribute('compact');
    const selected = this.selectedControls();
    host.hidden = compact;
    this.renderPick();
    if (compact) return;
    for (const [group, names] of Object.entries(CONTROL_GROUPS)) {
      const shown = names.filter((n) => selected.has(n));
      if (!shown.length) continue;
      const fs = document.createElement('fieldset');
      const legend = document.createElement('legend');
      legend.textContent = GROUP_LABELS[group] ?? group;
      fs.append(legend);
      for (const name of shown) fs.append(this.controlFor(name));
      host.append(fs);
    }
    host.append(this.dragModeControl());
  }

  private controlFor(name: MaterialParamName): HTMLElement {
    const control = schemaControl(this.store, name, 'c', (value) => this.fromControl(name, value));
    this.controls.set(name, control);
    return control.row;
  }

  private dragModeControl(): HTMLElement {
    const fs = document.createElement('fieldset');
    fs.className = 'drag-mode';
    const legend = document.createElement('legend');
    legend.textContent = 'Dragging the picture moves';
    fs.append(legend);
    for (const mode of ['light', 'camera'] as const) {
      const id = `drag-${mode}`;
      const input = document.createElement('input');
      input.type = 'radio';
      input.name = 'drag-mode';
      input.id = id;
      input.value = mode;
      input.checked = this.dragMode === mode;
      input.addEventListener('change', () => { if (input.checked) this.dragMode = mode; });
      const label = document.createElement('label');
      label.htmlFor = id;
      label.textContent = mode === 'light' ? 'the light' : 'the camera (or Shift+drag)';
      const pair = document.createElement('span');
      pair.className = 'radio';
      pair.append(input, label);
      fs.append(pair);
    }
    return fs;
  }

  private fromControl(name: MaterialParamName, value: unknown): void {
    this.store.set(name, value, 'control');
    this.syncControl(name); // a refused value snaps the control back
  }

  private syncControl(name: MaterialParamName): void {
    this.controls.get(name)?.sync();
  }

  // ---- pointer and keyboard ------------------------------------------------------------------

  private setAngle(name: MaterialParamName, value: number, source: ChangeSource): void {
    this.store.set(name, value, source);
  }

  private moveBy(mode: 'light' | 'camera', dAzimuth: number, dElevation: number, source: ChangeSource): void {
    const p = this.store.values;
    if (mode === 'light') {
      this.setAngle('lightAzimuth', wrapDegrees(p.lightAzimuth + dAzimuth), source);
      this.setAngle('lightElevation', clampTo('lightElevation', p.lightElevation + dElevation), source);
    } else {
      this.setAngle('cameraAzimuth', wrapDegrees(p.cameraAzimuth + dAzimuth), source);
      this.setAngle('cameraElevation', clampTo('cameraElevation', p.cameraElevation + dElevation), source);
    }
  }

  private installPointer(): void {
    let start: { x: number; y: number; lastX: number; lastY: number; id: number; mode: 'light' | 'camera'; dragging: boolean } | null = null;
    const local = (e: PointerEvent) => {
      const r = this.canvas.getBoundingClientRect();
      return { x: e.clientX - r.left, y: e.clientY - r.top };
    };
    this.canvas.addEventListener('pointerdown', (e) => {
      if (e.button !== 0 && e.button !== 2) return;
      const { x, y } = local(e);
      const mode = e.shiftKey || e.button === 2 ? 'camera' : this.dragMode;
      start = { x, y, lastX: x, lastY: y, id: e.pointerId, mode, dragging: false };
      this.canvas.setPointerCapture?.(e.pointerId);
    });
    this.canvas.addEventListener('pointermove', (e) => {
      if (!start || e.pointerId !== start.id) return;
      const { x, y } = local(e);
      if (!start.dragging && Math.hypot(x - start.x, y - start.y) < CLICK_SLOP_PX) return;
      start.dragging = true;
      const dx = x - start.lastX;
      const dy = y - start.lastY;
      start.lastX = x;
      start.lastY = y;
      // Dragging right moves the light right; for the camera, the object turns with the drag.
      const sign = start.mode === 'light' ? 1 : -1;
      this.moveBy(start.mode, sign * dx * DRAG_DEG_PER_PX, sign * -dy * DRAG_DEG_PER_PX, 'pointer');
    });
    const end = (e: PointerEvent, cancelled: boolean) => {
      if (!start || e.pointerId !== start.id) return;
      const wasClick = !start.dragging && !cancelled;
      start = null;
      if (wasClick) {
        const { x, y } = local(e);
        this.pickAt(x, y);
      }
    };
    this.canvas.addEventListener('pointerup', (e) => end(e, false));
    this.canvas.addEventListener('pointercancel', (e) => end(e, true));
    this.canvas.addEventListener('contextmenu', (e) => e.preventDefault());
  }

  private installKeyboard(): void {
    this.canvas.addEventListener('keydown', (e) => {
      const mode = e.shiftKey ? 'camera' : this.dragMode;
      const sign = mode === 'light' ? 1 : -1;
      let handled = true;
      switch (e.key) {
        case 'ArrowLeft': this.moveBy(mode, -KEY_STEP_DEG * sign, 0, 'keyboard'); break;
        case 'ArrowRight': this.moveBy(mode, KEY_STEP_DEG * sign, 0, 'keyboard'); break;
        case 'ArrowUp': this.moveBy(mode, 0, KEY_STEP_DEG * sign, 'keyboard'); break;
        case 'ArrowDown': this.moveBy(mode, 0, -KEY_STEP_DEG * sign, 'keyboard'); break;
        case 'Enter':
        case ' ': {
          const r = this.canvas.getBoundingClientRect();
          this.pickAt(r.width / 2, r.height / 2);
          break;
        }
        case 'Escape': this.clearPick('Pick cleared.'); break;
        default: handled = false;
      }
      if (handled) e.preventDefault();
    });
  }
}

// Properties: one getter/setter per schema parameter, all through the validating store.
export interface PbrMaterial extends MaterialParams {}
for (const name of Object.keys(MATERIAL_SCHEMA) as MaterialParamName[]) {
  Object.defineProperty(PbrMaterial.prototype, name, {
    configurable: true,
    enumerable: true,
    get(this: PbrMaterial) {
      return (this as unknown as { store: ParamStore<typeof MATERIAL_SCHEMA> }).store.values[name];
    },
    set(this: PbrMaterial, value: unknown) {
      (this as unknown as { store: ParamStore<typeof MATERIAL_SCHEMA> }).store.set(name, value, 'property');
    },
  });
}

/** Names people reach for first, and what this element calls them. */
const HINTS: Readonly<Record<string, string>> = {
  'debug-view': 'view="D|G|F|diffuse|specular"',
  'light-theta': 'light-azimuth (0 = beside the camera, 180 = behind the object) and light-elevation',
  mistake: 'mistake-linear-roughness, mistake-no-fresnel, mistake-zero-f0, mistake-baked-lighting (each on/off) or normal-map="tangent|wrong-space"',
};

/** Known attributes sharing a word with `attr` ("debug-view" -> "view"). */
function suggest(attr: string, known: Set<string>): string {
  if (HINTS[attr]) return ` (did you mean ${HINTS[attr]}?)`;
  const words = attr.split('-');
  const hits = [...known].filter((k) => k.split('-').some((w) => words.includes(w)));
  return hits.length ? ` (did you mean ${hits.slice(0, 4).join(', ')}?)` : '';
}

function clampTo(name: MaterialParamName, x: number): number {
  const spec = MATERIAL_SCHEMA[name];
  return spec.type === 'number' ? Math.min(spec.max, Math.max(spec.min, x)) : x;
}

function wrapDegrees(x: number): number {
  const w = ((((x + 180) % 360) + 360) % 360) - 180;
  return Math.round(w * 1000) / 1000;
}

function fmt(x: number): string {
  if (x === 0) return '0';
  const a = Math.abs(x);
  return a >= 1e4 || a < 1e-3 ? x.toExponential(3) : x.toPrecision(4);
}
const vec = (v: Vec3) => `(${v.map((c) => c.toFixed(3)).join(', ')})`;
const rgb = (v: Vec3) => v.map(fmt).join(', ');

/** Words for where the key light is, seen from the camera. */
function lightWords(p: MaterialParams): string {
  const rel = wrapDegrees(p.lightAzimuth - p.cameraAzimuth);
  const side = Math.abs(rel) < 20 ? '' : rel > 0 ? 'right' : 'left';
  const depth = Math.abs(rel) > 110 ? 'behind' : '';
  const el = p.lightElevation - p.cameraElevation;
  const vert = el > 20 ? 'upper' : el < -20 ? 'lower' : '';
  const words = [vert, side, depth].filter(Boolean).join(' ');
  return words ? `lit from the ${words}` : 'lit from the front';
}

/** The canvas's text alternative: follows every parameter that changes the picture. */
function describe(p: MaterialParams, view: DebugView, linked: LinkableTerm | null): string {
  const S = MATERIAL_SCHEMA;
  const off = (['termD', 'termG', 'termF', 'termDiffuse', 'termSpecular'] as const)
    .filter((k) => !p[k]).map((k) => S[k].label);
  const parts = [
    `${p.surface === 'plane' ? 'Plane' : 'Sphere'}: albedo ${p.albedo}, metallic ${p.metallic.toFixed(2)}, roughness ${p.roughness.toFixed(2)}`,
    `${lightWords(p)}${p.lights > 1 ? ` plus ${p.lights - 1} dimmer light${p.lights > 2 ? 's' : ''}` : ''}, ${formatValue(S.lightIntensity, p.lightIntensity)}`,
    p.shading === 'blinn-phong' ? 'Blinn-Phong shading'
      : `${S.geometry.options.find((o) => o.value === p.geometry)?.label}, ${p.fresnel} Fresnel, ${p.diffuse} diffuse${p.multiScatter ? ', multiple scattering' : ''}`,
  ];
  if (view !== 'none') parts.push(`showing ${view} alone${linked ? ' (from the equation)' : ''}`);
  if (off.length) parts.push(`switched off: ${off.join(', ')}`);
  if (p.exposure !== 0) parts.push(`exposure ${formatValue(S.exposure, p.exposure)}`);
  return parts.join('; ') + '.';
}

const STYLES = /* css */ `
:host { display: block; container-type: inline-size; margin: 1.25rem 0; color: #1d1f23; font: 14px/1.4 system-ui, sans-serif;
  --pbr-size: 300px; --pbr-accent: #1f5fbf; }
:host([compact]) { margin: 0; --pbr-size: 100%; }
:host([hidden]) { display: none; }
[hidden] { display: none !important; }
.frame { display: grid; grid-template-columns: minmax(140px, var(--pbr-size)) minmax(0, 1fr);
  grid-template-areas: "stage controls" "caption controls" "status controls" "messages controls" "pick controls";
  grid-template-rows: auto auto auto auto 1fr; gap: 0.5rem 1.25rem; align-items: start; }
:host([compact]) .frame { grid-template-columns: 100%; grid-template-areas: "stage" "caption" "messages"; gap: 0.25rem; }
@container (max-width: 640px) {
  .frame { grid-template-columns: 100%; grid-template-areas: "stage" "caption" "status" "messages" "controls" "pick"; }
  :host(:not([compact])) .stage, :host(:not([compact])) .caption { max-width: var(--pbr-size); }
}
.stage { grid-area: stage; position: relative; width: 100%; }
canvas { display: block; width: 100%; aspect-ratio: 1 / 1; border-radius: 6px; background: #1c1e22;
  touch-action: none; cursor: grab; }
:host([compact]) canvas { touch-action: pan-y; }
canvas:focus-visible { outline: 3px solid var(--pbr-accent); outline-offset: 2px; }
.marker { position: absolute; width: 14px; height: 14px; margin: -8px 0 0 -8px; border: 2px solid #fff;
  border-radius: 50%; box-shadow: 0 0 0 1.5px #000; pointer-events: none; }
.badge { position: absolute; left: 6px; top: 6px; padding: 1px 6px; border-radius: 4px;
  background: #fff; color: #1d1f23; font-size: 12px; font-weight: 600; pointer-events: none; }
.caption { grid-area: caption; margin: 0; font-size: 13px; color: #33363c; text-align: center; }
.status { grid-area: status; margin: 0; min-height: 1.4em; font-size: 13px; color: #33363c; }
:host([compact]) .status { position: absolute; width: 1px; height: 1px; overflow: hidden; clip-path: inset(50%); }
.messages { grid-area: messages; padding: 0.35rem 0.6rem; border-left: 4px solid #a35200;
  background: #fff4e5; color: #5c2e00; font-size: 13px; }
.messages ul { margin: 0; padding-left: 1rem; }
.controls { grid-area: controls; display: grid; grid-template-columns: repeat(auto-fill, minmax(min(100%, 250px), 1fr)); gap: 0.5rem 1rem; }
fieldset { margin: 0; padding: 0.4rem 0.6rem 0.5rem; border: 1px solid #c9ccd2; border-radius: 6px; min-width: 0; }
legend { padding: 0 0.25rem; font-weight: 600; }
.row { display: grid; grid-template-columns: minmax(6.5rem, 8.5rem) minmax(4rem, 1fr) minmax(3.4rem, auto); align-items: center; gap: 0.4rem; min-height: 1.9rem; }
.row.boolean { grid-template-columns: auto 1fr; }
.row.enum { grid-template-columns: minmax(6.5rem, 8.5rem) minmax(0, 1fr); }
.row.enum output { display: none; }
.row output { font-variant-numeric: tabular-nums; font-size: 13px; text-align: right; white-space: nowrap; }
.row.color { grid-template-columns: minmax(6.5rem, 8.5rem) 3rem minmax(0, 1fr); }
.row.color output { font-size: 12px; text-align: left; }
input[type=color] { width: 3rem; height: 1.7rem; padding: 1px; }
input[type=range] { width: 100%; margin: 0; accent-color: var(--pbr-accent); }
input[type=checkbox], input[type=radio] { accent-color: var(--pbr-accent); width: 1rem; height: 1rem; }
select { font: inherit; min-width: 0; max-width: 100%; }
input:focus-visible, select:focus-visible { outline: 2px solid var(--pbr-accent); outline-offset: 2px; }
.drag-mode { display: flex; flex-wrap: wrap; align-items: center; gap: 0.2rem 1rem; }
.drag-mode .radio { display: inline-flex; align-items: center; gap: 0.35rem; }
.pick { grid-area: pick; font-size: 13px; }
.pick table { border-collapse: collapse; width: 100%; font-variant-numeric: tabular-nums; }
.pick caption { text-align: left; font-weight: 600; padding-bottom: 0.25rem; }
.pick th { text-align: left; font-weight: 500; padding: 1px 0.6rem 1px 0; white-space: nowrap; }
.pick td { padding: 1px 0; }
.pick tr.linked { background: #e6efff; }
.sr-only { position: absolute; width: 1px; height: 1px; overflow: hidden; clip-path: inset(50%); white-space: nowrap; }
@media (prefers-reduced-motion: reduce) { * { transition: none !important; animation: none !important; scroll-behavior: auto !important; } }
`;

if (!customElements.get('pbr-material')) customElements.define('pbr-material', PbrMaterial);

declare global {
  interface HTMLElementTagNameMap {
    'pbr-material': PbrMaterial;
  }
}
