/**
 * <pbr-ibl>: image-based lighting by the split-sum approximation (Karis 2013), every
 * intermediate on show, measured against a brute-force ground truth and against three.js's own
 * path (MeshStandardMaterial + PMREMGenerator) on the same environment, material and pixels.
 *
 * Views (each its own canvas, drawn by the page's one renderer on demand: ./views.ts):
 *   - the split view (split sum | ground truth, or any pair; drag or arrow keys move the line),
 *     the heat map of |split sum − ground truth| (or three.js's), one shared scale, and the
 *     three images side by side (./compare-view.ts);
 *   - the pipeline: the environment and the diffuse irradiance (SH, convolution, their
 *     difference: ./environment-view.ts), each prefiltered mip with its roughness
 *     (./mips-view.ts), the DFG LUT with a hover read-out and the current pixel's lookup marked
 *     (./lut-view.ts).
 * The error table holds RMSE and max over the surface, and the precomputation time, per method;
 * `readout.modes` has the same numbers (./readout.ts). Clicking a comparison view picks a pixel
 * (./pick.ts); pointer and keys: ./interaction.ts.
 *
 * Every parameter of IBL_SCHEMA (src/state/ibl.ts) is an attribute (kebab-case) and a property
 * (camelCase), through the base element (../base/element.ts), which also fires `change`, shows
 * messages and checks for unknown attributes. Common attributes: `compact` (the split view and
 * the numbers only) and `label` (names the widget).
 *
 * Nothing of the IBL pipeline loads or compiles until the element is on the page: the engine is
 * imported dynamically (./modules.ts), the environment decoded, then precomputed once per page
 * and shared.
 */
import type { PropertyValues } from '@lit/reactive-element';
import type { ChangeScope } from '../../gl/ibl/engine';
import { PRESENT_INTERVAL_MS } from '../../gl/core/gpuSteps';
import { IBL_CONTROL_GROUPS, IBL_SCHEMA, type IblParamName, type IblParams, type IblSchema } from '../../state/ibl';
import type { ParamChange } from '../../state/schema';
import { PbrElement, defineWidget } from '../base/element';
import { selectControls, type Control } from '../base/controls';
import { widgetStyles } from '../base/styles';
import { copyCanvas, type WidgetExports } from '../base/exports';
import { toCsv } from '../../plots/csv';
import { iblCsv } from './csv';
import { CompareView } from './compare-view';
import { EnvironmentView } from './environment-view';
import { installIrradianceToggle, installLutCursor, installPicking, installSplitLine } from './interaction';
import { LutView } from './lut-view';
import { MipsView } from './mips-view';
import { foldWhenNarrow } from './narrow';
import { loadModules } from './modules';
import { buildIblPanel } from './panel';
import { PickPanel, type Pixel } from './pick';
import { comparisonImages, iblReadout, statusText, type ComparisonImages, type IblReadout } from './readout';
import { IBL_TEMPLATE } from './template';
import { IblViews, type IblContext, type ViewKind } from './views';
import STYLES from './styles.css?inline';

export type { ComparisonImages, IblReadout, LutCursorReadout, PixelReadout } from './readout';

/** Parameters that change only how the images are shown, and the views each redraws (all: every one). */
const DISPLAY_ONLY: Readonly<Partial<Record<IblParamName, readonly ViewKind[] | undefined>>> = {
  exposure: undefined,
  toneMapping: undefined,
  compare: ['split'],
  split: ['split'],
  difference: ['heat'],
};

export class PbrIbl extends PbrElement<IblSchema> {
  static override schema = IBL_SCHEMA;
  static override commonAttributes = ['compact', 'controls', 'label'] as const;
  static override template = IBL_TEMPLATE;
  static override styles = widgetStyles(STYLES);

  private readonly ctx: IblContext;
  private readonly views: IblViews;
  private readonly compareView: CompareView;
  private readonly environmentView: EnvironmentView;
  private readonly lutView: LutView;
  private readonly mipsView: MipsView;
  private readonly pickPanel: PickPanel;
  private readonly controlsShown = new Map<IblParamName, Control>();
  private readonly frame: HTMLElement;
  private readonly status: HTMLElement;
  private invalidationQueued: ChangeScope | null = null;
  /** When the read-outs were last rebuilt, and the rebuild waiting for its turn (renderReadouts). */
  private readoutsAt = 0;
  private readoutsTimer: ReturnType<typeof setTimeout> | 0 = 0;
  private readyWaiters: (() => void)[] = [];

  constructor() {
    super();
    this.frame = this.root.querySelector<HTMLElement>('.frame')!;
    this.status = this.root.querySelector<HTMLElement>('.status')!;
    this.ctx = { params: this.store.values, engine: null, mods: null };
    this.views = new IblViews(
      this,
      this.renderId,
      this.ctx,
      () => this.ctx.engine?.contextRestored(),
      () => {
        // Off the page for good: its own images go (and the page's shared precomputation with the last one).
        this.ctx.engine?.dispose();
        this.ctx.engine = null;
      },
    );
    // In the template's order: the renderer draws (and the engine works) in registration order.
    this.compareView = new CompareView(this.root, this.views, this.ctx);
    this.environmentView = new EnvironmentView(this.root, this.views, this.ctx);
    this.lutView = new LutView(this.root, this.views, this.ctx);
    this.mipsView = new MipsView(this.root, this.views, this.ctx);
    this.pickPanel = new PickPanel(this.root, this.ctx);
    this.buildControls();
    const store = this.store;
    installSplitLine(this.views.canvas('split'), {
      get value() {
        return store.values.split;
      },
      set: (v, source) => store.set('split', v, source),
    });
    installPicking(
      (['heat', 'split-sum', 'ground-truth', 'three'] as const).map((k) => this.views.canvas(k)),
      (px) => this.pickPixel(px),
    );
    installLutCursor(this.lutView.canvas, this.lutView);
    installIrradianceToggle(this.root, this.environmentView.irradianceView, (view) => this.environmentView.showIrradiance(view));
    foldWhenNarrow(this, this.root.querySelector<HTMLDetailsElement>('details.pipeline')!);
    this.renderAll();
  }

  /**
   * The split view as it is now (its ground truth converges over frames: copied, not drawn
   * again at 2x) and the error table's numbers.
   */
  override get exports(): WidgetExports {
    return {
      image: async () => copyCanvas(this.views.canvas('split')),
      csv: () => ({ name: `pbr-ibl-${this.store.values.environment}.csv`, text: toCsv(iblCsv(this.readout)) }),
    };
  }

  get readout(): IblReadout {
    return iblReadout(this.ctx, { mips: this.mipsView.info(), pick: this.pickPanel.readout(), lutCursor: this.lutView.cursorReadout() });
  }

  /** The DFG LUT's node values (scale, bias interleaved, row = roughness), as read back; for tests. */
  lutNodesForTest(): Float32Array | null {
    return this.ctx.engine?.lutNodes ?? null;
  }

  /** The current images, for tests (null until the split sum has been drawn). */
  comparisonImages(): ComparisonImages | null {
    return comparisonImages(this.ctx.engine);
  }

  /** Resolves when the ground truth has converged and every image is current. */
  whenConverged(): Promise<void> {
    if (this.ctx.engine?.status === 'converged') return Promise.resolve();
    return new Promise((resolve) => this.readyWaiters.push(resolve));
  }

  /** Pick a pixel of the comparison images (x right, y up from the bottom, COMPARE_SIZE^2). */
  pickPixel(px: Pixel | null): void {
    this.pickPanel.pick = px;
    this.pickPanel.render();
    this.lutView.render();
  }

  clearPick(): void {
    this.pickPixel(null);
  }

  override connectedCallback(): void {
    super.connectedCallback();
    void loadModules().then(
      (m) => {
        this.ctx.mods = m;
        if (!this.isConnected) return;
        this.ctx.engine ??= new m.engine.IblEngine({ ...this.store.values }, (scope) => this.onEngineChange(scope));
        this.views.invalidate('all');
      },
      (e: unknown) => {
        this.status.textContent = `The IBL pipeline could not load: ${e instanceof Error ? e.message : String(e)}`;
      },
    );
  }

  /** The panel: what `controls` chooses (all of it without the attribute), the rest behind "More controls". */
  private buildControls(): void {
    const selection = selectControls(this.getAttribute('controls'), IBL_CONTROL_GROUPS, IBL_SCHEMA, Object.keys(IBL_CONTROL_GROUPS));
    this.setMessage('controls', selection.message);
    this.root.querySelector('.controls')!.replaceChildren(...buildIblPanel(this.store, this.controlsShown, 'ibl', selection.names));
  }

  protected override updated(changed: PropertyValues<this>): void {
    super.updated(changed);
    if (changed.has('controls')) this.buildControls();
    if (changed.has('label')) this.compareView.describe(this.getAttribute('label'));
  }

  protected paramChanged({ name }: ParamChange): void {
    const param = name as IblParamName;
    this.controlsShown.get(param)?.sync();
    if (Object.hasOwn(DISPLAY_ONLY, param)) {
      this.views.invalidate('all', DISPLAY_ONLY[param]);
    } else {
      if (param === 'environment' || param === 'scene') this.clearPick();
      this.ctx.engine?.setParams({ ...this.store.values });
    }
    this.renderAll();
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
      this.views.invalidate(s);
      const converged = this.ctx.engine?.status === 'converged';
      this.renderReadouts(s === 'all' || converged);
      if (converged) this.resolveWaiters();
    });
  }

  private resolveWaiters(): void {
    const waiters = this.readyWaiters;
    this.readyWaiters = [];
    for (const w of waiters) w();
  }

  /**
   * The read-outs follow the engine's progress at most every PRESENT_INTERVAL_MS, as the pictures
   * do (each rebuild of the tables costs the page a style and layout pass); `now` for a new stage
   * or the converged result.
   */
  private renderReadouts(now: boolean): void {
    const wait = PRESENT_INTERVAL_MS - (performance.now() - this.readoutsAt);
    if (now || wait <= 0) {
      clearTimeout(this.readoutsTimer);
      this.readoutsTimer = 0;
      this.readoutsAt = performance.now();
      this.renderAll();
    } else if (!this.readoutsTimer) {
      this.readoutsTimer = setTimeout(() => this.renderReadouts(true), wait);
    }
  }

  private renderAll(): void {
    this.renderStatus();
    this.compareView.renderErrors();
    this.compareView.describe(this.getAttribute('label'));
    this.environmentView.describe();
    this.lutView.describe();
    this.pickPanel.render();
    this.lutView.render();
    this.mipsView.render();
  }

  private renderStatus(): void {
    const e = this.ctx.engine;
    const text = statusText(e, this.store.values);
    if (this.status.textContent !== text) this.status.textContent = text;
    this.frame.setAttribute('aria-busy', String(!e || e.status === 'loading' || e.status === 'precomputing'));
    this.frame.classList.toggle('error', e?.status === 'error');
  }
}

export interface PbrIbl extends IblParams {}

defineWidget('pbr-ibl', PbrIbl);

declare global {
  interface HTMLElementTagNameMap {
    'pbr-ibl': PbrIbl;
  }
}
