/**
 * <pbr-energy>: where single-scattering microfacet BRDFs lose energy. Two plots of a white metal
 * (F = 1): the directional albedo E(n·v) at one roughness (./albedo-view.ts), and its
 * cosine-weighted average E_avg against roughness (./average-view.ts), for each geometry model,
 * single scattering (solid) and with Kulla-Conty compensation (dashed). The lost energy 1 - E of
 * the highlighted model is shaded; hovering or focusing a plot reads every curve out at the
 * nearest plotted point (./panel.ts, ./interaction.ts). The headline numbers (1 - ln 2 facing
 * the viewer, about 41% on average at roughness 1) are computed, not typed (./readout.ts).
 *
 * Every parameter of ENERGY_SCHEMA (src/state/energy.ts) is an attribute and a property, through
 * the base element (../base/element.ts), which also fires `change` ({ name, value, source }, at
 * once; await `ready` for the new curves), shows messages and checks for unknown attributes:
 * roughness, geometry (the highlighted model), multi-scatter (highlight the compensated curve),
 * view (both|albedo|average). `readout` holds the numbers; `ready` resolves once every curve is
 * computed (E_avg takes ~1e5 BRDF integrals, done in slices: ./curves.ts).
 */
import { ENERGY_SCHEMA, type EnergyParamName, type EnergySchema, type EnergyValues } from '../../state/energy';
import type { PropertyValues } from '@lit/reactive-element';
import type { ParamChange } from '../../state/schema';
import { PbrElement, defineWidget } from '../base/element';
import { buildPanelWithMore, selectControls, type Control } from '../base/controls';
import { PLOT_STYLES, WIDGET_STYLES } from '../base/styles';
import { unsafeCSS } from '@lit/reactive-element';
import STYLES from './styles.css?inline';
import { ALBEDO_VIEW } from './albedo-view';
import { AVERAGE_VIEW } from './average-view';
import { EnergyCurves } from './curves';
import { legendItems } from './legend';
import { EnergyPanel } from './panel';
import { curveReadouts, headlineHtml, type EnergyReadout, type PanelId } from './readout';
import { ENERGY_TEMPLATE } from './template';
import { setHtml } from '../base/html';
import { combinedSvg, rasterizeSvg, plotSvgs, type WidgetExports } from '../base/exports';
import { toCsv } from '../../plots/csv';
import { energyCsv } from './csv';

export type { CursorReadout, EnergyCurveReadout, EnergyReadout } from './readout';
export { curveName } from './readout';
export { ALBEDO_NODES } from './albedo-view';
export { AVERAGE_NODES } from './average-view';

/** The control panel: one group with every parameter. */
const CONTROL_GROUPS = { plot: Object.keys(ENERGY_SCHEMA) as EnergyParamName[] } as const;
const GROUP_LABELS = { plot: 'Energy plot' } as const;
/** Prefix of the ids inside the shadow root (unique there; each element has its own root). */
const ID_PREFIX = 'energy';

export class PbrEnergy extends PbrElement<EnergySchema> {
  static override schema = ENERGY_SCHEMA;
  /** `compact`: the plots alone, no panel (plots.css hides it). */
  static override commonAttributes = ['compact', 'controls'] as const;
  static override template = ENERGY_TEMPLATE;
  /** The shared rules, then the plot widgets' plots.css (the order the pixels were made with), then its own. */
  static override styles = [WIDGET_STYLES, PLOT_STYLES, unsafeCSS(STYLES)];

  private readonly els: { headline: HTMLElement; busy: HTMLElement };
  private readonly panels: Record<PanelId, EnergyPanel>;
  private readonly controlsShown = new Map<EnergyParamName, Control>();
  private readonly curves = new EnergyCurves();
  /** the current computation; a newer one (or leaving the page) cancels it */
  private job = 0;
  private readyPromise: Promise<void> = Promise.resolve();
  private scheduled = false;

  constructor() {
    super();
    const q = <T extends HTMLElement>(sel: string) => this.root.querySelector(sel) as T;
    this.els = { headline: q('.headline'), busy: q('.busy') };
    const host = q('.panels');
    this.panels = {
      albedo: new EnergyPanel(host, `${ID_PREFIX}-albedo`, ALBEDO_VIEW),
      average: new EnergyPanel(host, `${ID_PREFIX}-average`, AVERAGE_VIEW),
    };
    this.buildControls();
    q('.legend').replaceChildren(...legendItems());
  }

  override connectedCallback(): void {
    super.connectedCallback();
    this.schedule();
  }

  override disconnectedCallback(): void {
    super.disconnectedCallback();
    this.job++; // cancels a running computation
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

  /** Both plots (SVG, or a PNG of them at twice the resolution) and their curves' numbers. */
  override get exports(): WidgetExports {
    const svg = () => combinedSvg(plotSvgs(this.root.querySelector('.panels')!));
    return {
      image: async () => {
        const doc = svg();
        return doc ? rasterizeSvg(doc) : null;
      },
      svg,
      csv: () => ({ name: `pbr-energy-roughness${this.store.values.roughness}.csv`, text: toCsv(energyCsv(this.readout)) }),
    };
  }

  get readout(): EnergyReadout {
    const p = this.store.values;
    const head = this.curves.headline(p.roughness, p.geometry);
    return {
      roughness: p.roughness,
      geometry: p.geometry,
      multiScatter: p.multiScatter,
      view: p.view,
      single: head.single,
      compensated: head.compensated,
      oneMinusLn2: 1 - Math.LN2,
      albedo: curveReadouts(this.curves.albedoAt(p.roughness)),
      average: curveReadouts(this.curves.averageCurves()),
      cursor: { albedo: this.panels.albedo.cursorReadout(), average: this.panels.average.cursorReadout() },
      complete: this.curves.isComplete(p),
      messages: this.messages,
    };
  }

  protected override updated(changed: PropertyValues<this>): void {
    super.updated(changed);
    if (changed.has('controls')) this.buildControls();
  }

  /** The panel: what `controls` chooses (all of it without the attribute), the rest behind "More controls". */
  private buildControls(): void {
    const selection = selectControls(this.getAttribute('controls'), CONTROL_GROUPS, ENERGY_SCHEMA, Object.keys(CONTROL_GROUPS));
    this.setMessage('controls', selection.message);
    const panel = buildPanelWithMore(this.store, CONTROL_GROUPS, GROUP_LABELS, selection.names, this.controlsShown, ID_PREFIX);
    this.root.querySelector('.controls')!.replaceChildren(...panel);
  }

  protected paramChanged({ name }: ParamChange): void {
    this.controlsShown.get(name as EnergyParamName)?.sync();
    this.schedule();
  }

  /** (Re)start the computation in a microtask, once for any number of changes. */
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
    this.render();
    this.readyPromise = this.curves.compute(this.store.values, {
      cancelled: () => job !== this.job,
      drawn: () => this.render(),
      busy: (text) => this.setBusy(text),
    });
  }

  private setBusy(text: string): void {
    if (this.els.busy.textContent !== text) this.els.busy.textContent = text;
  }

  private render(): void {
    const p: EnergyValues = this.store.values;
    const highlight = { geometry: p.geometry, multiScatter: p.multiScatter };
    this.panels.albedo.setHidden(p.view === 'average');
    this.panels.average.setHidden(p.view === 'albedo');
    this.panels.albedo.render(this.curves.albedoDrawn(), highlight, p.roughness);
    this.panels.average.render(this.curves.averageCurves(), highlight, p.roughness);
    const { single, compensated } = this.curves.headline(p.roughness, p.geometry);
    setHtml(this.els.headline, headlineHtml(single, compensated, p.view));
  }
}

export interface PbrEnergy extends EnergyValues {}

defineWidget('pbr-energy', PbrEnergy);

declare global {
  interface HTMLElementTagNameMap {
    'pbr-energy': PbrEnergy;
  }
}
