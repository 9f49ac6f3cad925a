/**
 * The picture of <pbr-furnace>: the canvas (its aspect follows the grid and the arrangement,
 * side by side or stacked), the DOM labels over it (each panel's title, each sphere's centre
 * value) and the selected sphere's outline. Positions come from the canvas layout
 * (src/gl/furnace/layout.ts), in percent, so they follow the canvas's CSS size.
 */
import type { ReactiveControllerHost } from '@lit/reactive-element';
import { canvasLayout, cellRect, chooseArrangement, type Arrangement, type CanvasLayout, type Rect } from '../../gl/furnace/layout';
import { followCanvasTheme } from '../base/canvas-theme';
import { energy, fmtList, forEachSphere, type CellHit, type FurnaceReadout } from './readout';

export interface CanvasElements {
  stage: HTMLElement;
  canvas: HTMLCanvasElement;
  overlay: HTMLElement;
  selection: HTMLElement;
}

const pct = (x: number, total: number) => `${((100 * x) / total).toFixed(3)}%`;

export class FurnaceCanvas {
  arrangement: Arrangement = 'stacked';
  layout: CanvasLayout;

  constructor(
    private readonly els: CanvasElements,
    columns: number,
    rows: number,
    host: ReactiveControllerHost,
  ) {
    // The canvas theme's background until the first picture (the picture's own is the same), and its label colour.
    followCanvasTheme(host, (theme) => {
      els.canvas.style.background = theme.background;
      els.overlay.style.color = theme.label;
    });
    this.layout = canvasLayout(columns, rows, this.arrangement);
  }

  /**
   * Follow the stage's width (`fallbackWidth` while the stage has none): the arrangement, and
   * the labels' size. Returns true when the arrangement changed (laid out again: redraw).
   */
  resize(columns: number, rows: number, fallbackWidth: number): boolean {
    const width = this.els.stage.getBoundingClientRect().width || fallbackWidth;
    const arrangement = chooseArrangement(columns, width);
    const changed = arrangement !== this.arrangement;
    if (changed) {
      this.arrangement = arrangement;
      this.relayout(columns, rows);
    }
    this.setCellPx(width);
    return changed;
  }

  /** Canvas aspect and the DOM labels for a grid of columns x rows in the current arrangement. */
  relayout(columns: number, rows: number): void {
    const layout = canvasLayout(columns, rows, this.arrangement);
    this.layout = layout;
    this.els.canvas.style.aspectRatio = `${layout.width} / ${layout.height}`;
    const nodes: HTMLElement[] = [];
    layout.panels.forEach((panel, k) => {
      nodes.push(this.label(`title panel-${k}`, panel.title));
      forEachSphere(columns, rows, (column, row, index) => {
        const cell = cellRect(layout, k, column, row);
        const value = this.label(`value panel-${k}`, { x: cell.x, y: cell.y + 1, w: 1, h: layout.pitch.y - 1 });
        value.dataset.index = String(index);
        nodes.push(value);
      });
    });
    this.els.overlay.replaceChildren(...nodes);
    const width = this.els.stage.getBoundingClientRect().width;
    if (width > 0) this.setCellPx(width);
  }

  /** Outline sphere `index` (-1: none) of a grid `columns` wide with `count` spheres. */
  placeSelection(index: number, columns: number, count: number): void {
    const box = this.els.selection;
    if (index < 0 || index >= count) {
      box.hidden = true;
      return;
    }
    const a = cellRect(this.layout, 0, index % columns, Math.floor(index / columns));
    // One outline per panel would need two boxes; the first panel's cell carries it, the text names both.
    this.place(box, { x: a.x, y: a.y, w: 1, h: 1 });
    box.hidden = false;
  }

  /** The panel titles and each sphere's centre value. */
  showText(r: FurnaceReadout, rows: number): void {
    const [truthTitle, fastTitle] = this.els.overlay.querySelectorAll<HTMLElement>('.title');
    if (truthTitle) truthTitle.textContent = `Ground truth: Monte Carlo, ${r.samples} of ${r.targetSamples} samples`;
    if (fastTitle) fastTitle.textContent = `Fast path: split-sum LUT${r.multiScatter ? ' + Kulla-Conty' : ', single scattering'}`;
    for (const el of this.els.overlay.querySelectorAll<HTMLElement>('.value')) {
      const s = r.spheres[Number(el.dataset.index)];
      if (!s) continue;
      const stats = el.classList.contains('panel-0') ? s.truth : s.fast;
      el.textContent = `r ${fmtList(s.roughness)}${rows > 1 ? ` m ${fmtList(s.metallic)}` : ''}: ${energy(stats.centre)}`;
    }
  }

  /** The sphere cell under a client (CSS pixel) point, or null. */
  cellAt(clientX: number, clientY: number): CellHit | null {
    const rect = this.els.canvas.getBoundingClientRect();
    if (!rect.width || !rect.height) return null;
    const layout = this.layout;
    const ux = ((clientX - rect.left) / rect.width) * layout.width;
    const uy = ((clientY - rect.top) / rect.height) * layout.height;
    for (const { cells } of layout.panels) {
      const column = Math.floor((ux - cells.x) / layout.pitch.x);
      const row = Math.floor((uy - cells.y) / layout.pitch.y);
      if (column < 0 || row < 0 || column >= layout.columns || row >= layout.rows) continue;
      const fx = ux - cells.x - column * layout.pitch.x;
      const fy = uy - cells.y - row * layout.pitch.y;
      if (fx > 1 || fy > 1) continue;
      return { index: row * layout.columns + column, column, row, fx, fy };
    }
    return null;
  }

  /** The labels' font follows the size of a cell in CSS pixels. */
  private setCellPx(stageWidth: number): void {
    this.els.stage.style.setProperty('--cell-px', `${(stageWidth / this.layout.width).toFixed(1)}px`);
  }

  private label(className: string, r: Rect): HTMLElement {
    const el = document.createElement('div');
    el.className = className;
    this.place(el, r);
    return el;
  }

  private place(el: HTMLElement, r: Rect): void {
    el.style.left = pct(r.x, this.layout.width);
    el.style.top = pct(r.y, this.layout.height);
    el.style.width = pct(r.w, this.layout.width);
    el.style.height = pct(r.h, this.layout.height);
  }
}
