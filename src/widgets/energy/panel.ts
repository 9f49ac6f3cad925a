/**
 * One x-y plot of <pbr-energy> (./albedo-view.ts or ./average-view.ts says which): the curves,
 * the shaded loss 1 - E of the highlighted model, a snapping read-out cursor (./interaction.ts)
 * and its value table. Geometry comes from src/plots (pure), the words from ./readout.ts.
 */
import { energyKeys, nearestNode, ENERGY_GEOMETRIES, type EnergyCurveKey, type EnergyPoint } from '../../plots/energy';
import { ENERGY_FRAME, bandPath, linePath, xyScales, type XYScales } from '../../plots/cartesian';
import { setAttrs, svgEl, svgText, svgTextSize } from '../base/svg';
import { installCursor, type CursorMove } from './interaction';
import { curveClass } from './legend';
import { coincidentNote, cursorDescription, cursorValuesText, curveName, keyId, valueTableHtml, type CursorReadout, type PanelId } from './readout';
import { setHtml } from '../base/html';
import { placeLostLabel, type Polyline } from './lost-label';

/** What differs between the two plots. */
export interface PanelView {
  readonly kind: PanelId;
  /** the x and y quantities, as the read-out names them */
  readonly xName: string;
  readonly yName: string;
  /** the axis titles */
  readonly xTitle: string;
  readonly yTitle: string;
  /** the cursor slider's accessible name */
  readonly cursorLabel: string;
  /** the cursor slider's aria-valuenow before a curve is drawn */
  readonly initialX: number;
  /** the plot's accessible title at the widget's roughness */
  title(roughness: number): string;
  /** the node the cursor rests on until it is moved */
  restingNode(curve: readonly EnergyPoint[], roughness: number): number;
  /** x of the "current roughness" marker line, or null for none */
  marker(roughness: number): number | null;
}

/** The shaded band's label. */
const LOST_LABEL = 'lost: 1 − E';
/** Top of the y axis (a little above E = 1, so the full line shows). */
const Y_MAX = 1.05;

interface Layers {
  grid: SVGGElement;
  lost: SVGGElement;
  curves: SVGGElement;
  marks: SVGGElement;
  cursor: SVGGElement;
}

export class EnergyPanel {
  private readonly figure: HTMLElement;
  private readonly overlay: SVGSVGElement;
  private readonly title: SVGTitleElement;
  private readonly desc: SVGDescElement;
  private readonly layers: Layers;
  private readonly target: SVGRectElement;
  private readonly table: HTMLTableElement;
  private readonly note: HTMLElement;
  /** what the cursor reads, said by a screen reader when a person moves it (not while curves compute) */
  private readonly live: HTMLElement;
  private readonly scales: XYScales = xyScales(ENERGY_FRAME, [0, 1], [0, Y_MAX]);
  private curves: ReadonlyMap<string, EnergyPoint[]> = new Map();
  private cursorIndex: number | null = null;
  private roughness = 1;

  /** Append the panel to `host`; `id` prefixes the ids of its title and description. */
  constructor(
    host: HTMLElement,
    id: string,
    private readonly view: PanelView,
  ) {
    const F = ENERGY_FRAME;
    this.figure = document.createElement('figure');
    this.figure.className = `panel ${view.kind}`;
    const wrap = document.createElement('div');
    wrap.className = 'plot-wrap';
    this.figure.append(wrap);
    host.append(this.figure);
    const viewBox = `0 0 ${F.width} ${F.height}`;
    const svg = svgEl('svg', { class: 'plot', viewBox, role: 'img', 'aria-labelledby': `${id}-title`, 'aria-describedby': `${id}-desc` }, wrap);
    this.title = svgEl('title', { id: `${id}-title` }, svg);
    this.desc = svgEl('desc', { id: `${id}-desc` }, svg);
    this.layers = {
      grid: svgEl('g', { class: 'grid' }, svg),
      lost: svgEl('g', {}, svg),
      curves: svgEl('g', { class: 'curves' }, svg),
      marks: svgEl('g', {}, svg),
      cursor: svgEl('g', { class: 'cursor' }, svg),
    };
    this.drawAxes();
    this.overlay = svgEl('svg', { class: 'overlay', viewBox }, wrap);
    this.target = this.cursorTarget();
    this.table = document.createElement('table');
    this.table.className = 'values';
    const caption = document.createElement('figcaption');
    this.note = document.createElement('p');
    this.note.className = 'note';
    this.live = document.createElement('p');
    this.live.className = 'sr-only cursor-live';
    this.live.setAttribute('aria-live', 'polite');
    caption.append(this.note, this.table, this.live);
    this.figure.append(caption);
    installCursor(this.target, this.overlay, this);
  }

  setHidden(hidden: boolean): void {
    this.figure.hidden = hidden;
  }

  /** Draw `curves` (by keyId), the highlighted one with its shaded loss, at the widget's roughness. */
  render(curves: ReadonlyMap<string, EnergyPoint[]>, highlight: EnergyCurveKey, roughness: number): void {
    this.curves = curves;
    this.roughness = roughness;
    this.layers.curves.replaceChildren();
    this.layers.lost.replaceChildren();
    this.layers.marks.replaceChildren();
    let lost: EnergyPoint[] | null = null;
    for (const k of energyKeys()) {
      const pts = curves.get(keyId(k));
      if (!pts) continue;
      const isHl = k.geometry === highlight.geometry && k.multiScatter === highlight.multiScatter;
      svgEl('path', { d: linePath(pts, this.scales), class: curveClass(k, isHl), 'data-curve': keyId(k) }, this.layers.curves);
      if (isHl) {
        svgEl('path', { d: bandPath(pts, 1, this.scales), class: 'lost', 'data-curve': keyId(k) }, this.layers.lost);
        lost = pts;
      }
    }
    const marker = this.view.marker(roughness);
    if (marker !== null) {
      const x = this.scales.x(marker);
      svgEl('line', { class: 'current-line', x1: x, x2: x, y1: this.scales.y(Y_MAX), y2: this.scales.y(0) }, this.layers.marks);
    }
    if (lost) this.labelLost(lost, marker);
    this.note.textContent = coincidentNote(curves);
    this.title.textContent = this.view.title(roughness);
    this.renderCursor();
  }

  /** The values of every drawn curve at the cursor, or null while none is drawn. */
  cursorReadout(): CursorReadout | null {
    const curve = this.anyCurve();
    if (!curve) return null;
    const i = Math.min(curve.length - 1, this.cursorIndex ?? this.view.restingNode(curve, this.roughness));
    return {
      x: curve[i]!.x,
      values: energyKeys()
        .filter((k) => this.curves.has(keyId(k)))
        .map((k) => ({ ...k, name: curveName(k), y: this.curves.get(keyId(k))![i]!.y })),
    };
  }

  /** CursorTarget: the node nearest to x (viewBox units). */
  nodeAt(x: number): number | null {
    const curve = this.anyCurve();
    return curve ? nearestNode(curve, this.scales.x.invert(x)) : null;
  }

  /** CursorTarget: move the cursor to another node (clamped to the curve). */
  moveCursor(to: CursorMove): void {
    const curve = this.anyCurve();
    if (!curve) return;
    const i = this.cursorIndex ?? this.view.restingNode(curve, this.roughness);
    this.cursorIndex = Math.min(curve.length - 1, Math.max(0, to(i, curve.length)));
    this.renderCursor();
    this.announce();
  }

  /** CursorTarget: pin the cursor where it is (drawn heavier), or send it back to its resting node. */
  setPinned(pinned: boolean): void {
    this.figure.classList.toggle('pinned', pinned);
    if (pinned) return;
    const moved = this.cursorIndex !== null;
    this.cursorIndex = null;
    this.renderCursor();
    if (moved) this.announce();
  }

  private announce(): void {
    const r = this.cursorReadout();
    if (r) this.live.textContent = `${this.view.xName} ${r.x.toFixed(3)}: ${cursorValuesText(r)}`;
  }

  private anyCurve(): EnergyPoint[] | null {
    for (const c of this.curves.values()) return c;
    return null;
  }

  /** The transparent slider over the plot area that takes pointer and keys. */
  private cursorTarget(): SVGRectElement {
    const F = ENERGY_FRAME;
    const { margin } = F;
    return svgEl(
      'rect',
      {
        class: 'cursor-target',
        x: margin.left,
        y: margin.top,
        width: F.width - margin.left - margin.right,
        height: F.height - margin.top - margin.bottom,
        tabindex: 0,
        role: 'slider',
        'aria-label': this.view.cursorLabel,
        'aria-valuemin': 0,
        'aria-valuemax': 1,
        'aria-orientation': 'horizontal',
        'aria-valuenow': this.view.initialX,
        'aria-valuetext': 'computing…',
      },
      this.overlay,
    );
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
    // The first x label starts at the axis and the last ends at the plot's edge: centred, the first
    // ran into the y axis's bottom label (both "0.0" at the corner) and the last past the frame.
    s.xTicks.forEach((t, i) => {
      svgEl('line', { x1: t.pos, x2: t.pos, y1: F.margin.top, y2: bottom }, g);
      const anchor = i === 0 ? 'start' : i === s.xTicks.length - 1 ? 'end' : 'middle';
      svgText(t.label, { x: t.pos, y: bottom + 14, 'text-anchor': anchor }, g);
    });
    const axis = svgEl('g', { class: 'axis' }, g);
    svgEl('line', { x1: F.margin.left, x2: F.width - F.margin.right, y1: bottom, y2: bottom }, axis);
    svgEl('line', { x1: F.margin.left, x2: F.margin.left, y1: F.margin.top, y2: bottom }, axis);
    svgEl('line', { class: 'full-line', x1: F.margin.left, x2: F.width - F.margin.right, y1: s.y(1), y2: s.y(1) }, axis);
    const midY = (F.margin.top + bottom) / 2;
    svgText(this.view.xTitle, { x: (F.margin.left + F.width - F.margin.right) / 2, y: F.height - 8, 'text-anchor': 'middle', class: 'axis-title' }, g);
    svgText(this.view.yTitle, { x: 12, y: midY, 'text-anchor': 'middle', class: 'axis-title', transform: `rotate(-90 12 ${midY})` }, g);
  }

  /**
   * Label the shaded band where the label touches no drawn line (./lost-label.ts); no label
   * where the band is too narrow for it (the legend names the shading all the same).
   */
  private labelLost(band: EnergyPoint[], marker: number | null): void {
    const s = this.scales;
    const F = ENERGY_FRAME;
    const label = svgText(LOST_LABEL, { 'text-anchor': 'middle', 'dominant-baseline': 'middle', class: 'lost-label' }, this.layers.marks);
    const toView = (pts: readonly EnergyPoint[]): Polyline => pts.map((p) => [s.x(p.x), s.y(p.y)] as const);
    const left = F.margin.left;
    const right = F.width - F.margin.right;
    const obstacles: Polyline[] = [...this.curves.values()].map(toView);
    obstacles.push([
      [left, s.y(1)],
      [right, s.y(1)],
    ]);
    if (marker !== null) {
      obstacles.push([
        [s.x(marker), s.y(Y_MAX)],
        [s.x(marker), s.y(0)],
      ]);
    }
    const at = placeLostLabel({
      size: svgTextSize(label),
      band: toView(band),
      top: s.y(1),
      obstacles,
      plot: { left, right, top: F.margin.top, bottom: F.height - F.margin.bottom },
    });
    if (at) setAttrs(label, { x: at[0], y: at[1] });
    else label.remove();
  }

  private renderCursor(): void {
    const s = this.scales;
    const g = this.layers.cursor;
    g.replaceChildren();
    const r = this.cursorReadout();
    if (!r) {
      this.table.replaceChildren();
      this.desc.textContent = 'Computing…';
      return;
    }
    const x = s.x(r.x);
    svgEl('line', { class: 'cursor-line', x1: x, x2: x, y1: s.y(Y_MAX), y2: s.y(0) }, g);
    for (const v of r.values) {
      svgEl('circle', { class: `cursor-dot model-${ENERGY_GEOMETRIES.indexOf(v.geometry)}`, cx: x, cy: s.y(v.y), r: 3.5, 'data-curve': keyId(v) }, g);
    }
    const { xName, yName } = this.view;
    setAttrs(this.target, { 'aria-valuenow': r.x.toFixed(4), 'aria-valuetext': `${xName} ${r.x.toFixed(3)}: ${cursorValuesText(r)}` });
    setHtml(this.table, valueTableHtml(r, xName, yName));
    this.desc.textContent = cursorDescription(r, xName);
  }
}
