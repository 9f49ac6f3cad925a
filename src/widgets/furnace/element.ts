/**
 * <pbr-furnace>: the white furnace test. Spheres (a row of roughness values times a column of
 * metallic values) in an environment of radiance 1 in every direction, rendered on the GPU twice,
 * side by side: the ground truth, by Monte Carlo integration of the shader's own BRDF
 * (progressive: src/gl/furnace/progressive.ts, a batch of samples per frame into an RGBA32F
 * sum, the count shown, then it stops), and the fast path, split-sum LUT plus energy
 * compensation. A sphere that reflects all the light it receives reads 1 and vanishes into the
 * background.
 *
 * Every parameter of FURNACE_SCHEMA (src/state/furnace.ts) is an attribute and a property,
 * through the base element (../base/element.ts), which also fires `change`, shows messages and
 * checks for unknown attributes:
 *   roughness="0.05 0.25 0.5 0.75 1"  up to 8 values in [0, 1] (the columns)
 *   metallic="1"                      up to 4 values in [0, 1] (the rows)
 *   albedo="#ffffff"  geometry="schlick-ggx|smith-separable|smith-height-correlated"
 *   multi-scatter (boolean)  view="image|heat-map"  samples="512"  resolution="49"
 * and the common attribute `label`.
 *
 * `readout` holds the numbers (read back from the float targets; ./readout.ts); `ready`
 * resolves once the ground truth has all its samples; `pixelValues(i)` gives sphere i pixel by
 * pixel with each pixel's n.v. Keys and pointer: ./interaction.ts.
 */
import type { PropertyValues } from '@lit/reactive-element';
import type { WebGLRenderer } from 'three';
import type { RenderClient } from '../../gl/core/renderer';
import { spherePixels } from '../../gl/furnace/layout';
import { FurnaceProgress } from '../../gl/furnace/progressive';
import { FURNACE_SCHEMA, type FurnaceScalarName, type FurnaceScalars, type FurnaceSchema } from '../../state/furnace';
import { isReaderChange, type ParamChange } from '../../state/schema';
import { PbrElement, defineWidget } from '../base/element';
import { schemaControl, type Control } from '../base/controls';
import { RendererHandle } from '../base/renderer';
import { widgetStyles } from '../base/styles';
import { copyCanvas, type WidgetExports } from '../base/exports';
import { toCsv } from '../../plots/csv';
import { furnaceCsv } from './csv';
import { FurnaceCanvas, type CanvasElements } from './canvas';
import { installKeyboard, installPointer, type InteractionTarget } from './interaction';
import { buildLegend, showLegend } from './legend';
import { renderNumbers } from './numbers';
import { furnaceReadout, textAlternative, pointSentence, progressText, sphereSentence, type FurnaceReadout, type SpherePixelValues } from './readout';
import { FURNACE_TEMPLATE } from './template';
import STYLES from './styles.css?inline';

export type { FurnaceReadout, SphereReadout, SpherePixelValues } from './readout';

/** The parameters the panel shows (the lists are attributes and properties only). */
const CONTROLLED: readonly FurnaceScalarName[] = ['multiScatter', 'view', 'geometry', 'albedo'];

export class PbrFurnace extends PbrElement<FurnaceSchema> implements RenderClient {
  static override schema = FURNACE_SCHEMA;
  static override commonAttributes = ['label'] as const;
  static override template = FURNACE_TEMPLATE;
  static override styles = widgetStyles(STYLES);

  readonly canvas: HTMLCanvasElement;
  private readonly progress = new FurnaceProgress(
    () => this.store.values,
    () => this.groundTruthComplete(),
  );
  private readonly renderer = new RendererHandle(this, this, {
    onRestored: () => this.progress.contextRestored(),
    onRelease: () => this.progress.release(),
  });
  private readonly picture: FurnaceCanvas;
  private readonly els: {
    progress: HTMLElement;
    progressBar: HTMLProgressElement;
    live: HTMLElement;
    legend: HTMLElement;
    controls: HTMLElement;
    numbers: HTMLTableSectionElement;
    pick: HTMLElement;
  };
  private readonly controlsShown = new Map<FurnaceScalarName, Control>();
  private readonly hostResize = new ResizeObserver(() => this.resize());
  private selected = -1;
  /** A person changed a setting: announce when the new ground truth is complete (not on page load). */
  private announceCompletion = false;

  constructor() {
    super();
    const q = <T extends Element>(sel: string) => this.root.querySelector(sel) as T;
    this.canvas = q<HTMLCanvasElement>('canvas');
    this.els = {
      progress: q('.progress span'),
      progressBar: q('progress'),
      live: q('.live'),
      legend: q('.legend'),
      controls: q('.controls'),
      numbers: q('tbody'),
      pick: q('.pick'),
    };
    const p = this.store.values;
    const stage: CanvasElements = { stage: q('.stage'), canvas: this.canvas, overlay: q('.overlay'), selection: q('.selection') };
    this.picture = new FurnaceCanvas(stage, p.roughness.length, p.metallic.length, this);
    this.buildControls();
    buildLegend(this.els.legend, this);
    const target = this.interactionTarget();
    installKeyboard(this.canvas, target);
    installPointer(this.canvas, target);
    this.relayout();
  }

  /** The numbers shown, from the float targets as last read back. */
  /**
   * The spheres as they are now (the ground truth converges over frames, so the picture is
   * copied, not drawn again at 2x) and the table's numbers.
   */
  override get exports(): WidgetExports {
    return {
      image: async () => copyCanvas(this.canvas),
      csv: () => ({ name: 'pbr-furnace.csv', text: toCsv(furnaceCsv(this.readout)) }),
    };
  }

  get readout(): FurnaceReadout {
    return furnaceReadout(this.store.values, this.progress);
  }

  /** Sphere `index` (row-major: roughness fastest) pixel by pixel: n.v, ground truth, fast path. */
  pixelValues(index: number): SpherePixelValues | null {
    const columns = this.store.values.roughness.length;
    const size = this.progress.size;
    if (index < 0 || index >= this.sphereCount()) return null;
    const values = this.progress.values(index % columns, Math.floor(index / columns));
    if (!size || !values) return null;
    return { NdotV: spherePixels(size.cell).map((px) => px.NdotV), ...values };
  }

  /** Resolves once the ground truth has every sample of the current settings (the widget must be in view). */
  get ready(): Promise<void> {
    return this.progress.ready;
  }

  /** RenderClient: one frame of the progressive schedule, then the text that follows it. */
  draw(renderer: WebGLRenderer, width: number, height: number): boolean {
    const { more, shown } = this.progress.draw(renderer, width, height, this.picture.layout, this.store.values.view);
    this.renderText();
    // Another frame for the next batch (the renderer marks a client clean before its draw, so
    // an invalidate() from inside draw() keeps it dirty).
    if (more) this.renderer.invalidate();
    else this.announceCompletion = false;
    return shown;
  }

  override connectedCallback(): void {
    super.connectedCallback();
    this.hostResize.observe(this);
  }

  override disconnectedCallback(): void {
    super.disconnectedCallback();
    this.hostResize.unobserve(this);
  }

  protected override updated(changed: PropertyValues<this>): void {
    super.updated(changed);
    if (changed.has('label')) this.renderText();
  }

  protected paramChanged({ name, source }: ParamChange): void {
    this.controlsShown.get(name as FurnaceScalarName)?.sync();
    if (name === 'roughness' || name === 'metallic') this.gridChanged();
    else if (name === 'view') {
      showLegend(this.els.legend, this.store.values.view);
      this.progress.requestPicture();
      this.renderer.invalidate();
      this.renderText();
    } else if (name === 'samples') {
      // More samples continue the sum; fewer stop it (the sum keeps what it has).
      this.renderer.invalidate();
      this.renderText();
    } else {
      this.restart();
    }
    if (isReaderChange(source)) this.announceCompletion = true;
  }

  // ---- state -> views ---------------------------------------------------------------------

  private groundTruthComplete(): void {
    if (this.announceCompletion) this.announce(`Ground truth complete: ${this.store.values.samples} samples per pixel.`);
  }

  private gridChanged(): void {
    this.selected = Math.min(this.selected, this.sphereCount() - 1);
    this.restart();
    this.relayout();
  }

  private restart(): void {
    this.progress.restart();
    this.els.pick.hidden = true;
    this.renderer.invalidate();
    this.renderText();
  }

  private sphereCount(): number {
    const p = this.store.values;
    return p.roughness.length * p.metallic.length;
  }

  private resize(): void {
    const p = this.store.values;
    if (!this.picture.resize(p.roughness.length, p.metallic.length, this.getBoundingClientRect().width)) return;
    this.placeSelection();
    this.renderText();
    this.renderer.invalidate();
  }

  private relayout(): void {
    const p = this.store.values;
    this.picture.relayout(p.roughness.length, p.metallic.length);
    this.placeSelection();
    this.renderText();
  }

  private placeSelection(): void {
    this.picture.placeSelection(this.selected, this.store.values.roughness.length, this.sphereCount());
  }

  private renderText(): void {
    const p = this.store.values;
    const r = this.readout;
    this.picture.showText(r, p.metallic.length);
    this.els.progress.textContent = progressText(r);
    this.els.progressBar.value = r.targetSamples > 0 ? Math.min(1, r.samples / r.targetSamples) : 0;
    renderNumbers(this.els.numbers, r, this.selected);
    const description = textAlternative(p, r, this.picture.arrangement);
    this.canvas.setAttribute('aria-label', this.label ? `${this.label}. ${description}` : description);
  }

  private announce(text: string): void {
    this.els.live.textContent = text;
  }

  // ---- selection and picking ----------------------------------------------------------------

  private select(index: number, announce: boolean): void {
    const count = this.sphereCount();
    if (count === 0) return;
    this.selected = ((index % count) + count) % count;
    this.placeSelection();
    const r = this.readout;
    renderNumbers(this.els.numbers, r, this.selected);
    if (announce) this.announce(sphereSentence(r.spheres[this.selected]));
  }

  private clearSelection(): void {
    this.selected = -1;
    this.placeSelection();
    renderNumbers(this.els.numbers, this.readout, this.selected);
  }

  private pickAt(clientX: number, clientY: number): void {
    const hit = this.picture.cellAt(clientX, clientY);
    if (!hit) return;
    const text = pointSentence(this.readout.spheres[hit.index]!, hit, this.progress);
    this.select(hit.index, false);
    this.els.pick.textContent = text;
    this.els.pick.hidden = false;
    this.announce(text);
  }

  /** What the keys and the pointer act on (./interaction.ts). */
  private interactionTarget(): InteractionTarget {
    return {
      selected: () => this.selected,
      columns: () => this.store.values.roughness.length,
      values: () => this.store.values,
      select: (index, announce) => this.select(index, announce),
      clearSelection: () => this.clearSelection(),
      setParam: (name, value, source) => this.store.set(name, value, source),
      announce: (text) => this.announce(text),
      pickAt: (x, y) => this.pickAt(x, y),
    };
  }

  private buildControls(): void {
    for (const name of CONTROLLED) {
      const control = schemaControl(this.store, name, 'c', (value) => {
        this.store.set(name, value, 'control');
        this.controlsShown.get(name)?.sync();
      });
      this.controlsShown.set(name, control);
      this.els.controls.append(control.row);
    }
  }
}

export interface PbrFurnace extends FurnaceScalars {}

defineWidget('pbr-furnace', PbrFurnace);

declare global {
  interface HTMLElementTagNameMap {
    'pbr-furnace': PbrFurnace;
  }
}
