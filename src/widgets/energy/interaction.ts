/**
 * The read-out cursor of a <pbr-energy> plot: hovering or pressing snaps it to the nearest
 * plotted node; on the focused plot (a slider), arrows move it one node, Page Up and Page Down
 * five, Home and End to the ends.
 */
import { svgPoint } from '../base/svg';

/** A cursor move: from node `i` of `n` to another (clamped by the panel). */
export type CursorMove = (i: number, n: number) => number;

/** Nodes per Page Up or Page Down. */
const PAGE_STEP = 5;

const KEY_MOVES: Readonly<Record<string, CursorMove>> = {
  ArrowRight: (i) => i + 1,
  ArrowUp: (i) => i + 1,
  ArrowLeft: (i) => i - 1,
  ArrowDown: (i) => i - 1,
  PageUp: (i) => i + PAGE_STEP,
  PageDown: (i) => i - PAGE_STEP,
  Home: () => 0,
  End: (_i, n) => n - 1,
};

/** What the cursor moves: a panel. */
export interface CursorTarget {
  /** The node nearest to x (in the plot's viewBox units), or null while no curve is drawn. */
  nodeAt(x: number): number | null;
  moveCursor(to: CursorMove): void;
}

/** Pointer and keys on the plot's cursor target (`target`, inside the `overlay` SVG). */
export function installCursor(target: SVGRectElement, overlay: SVGSVGElement, panel: CursorTarget): void {
  const fromPointer = (e: PointerEvent) => {
    const p = svgPoint(overlay, e.clientX, e.clientY);
    const node = p ? panel.nodeAt(p.x) : null;
    if (node !== null) panel.moveCursor(() => node);
  };
  target.addEventListener('pointermove', fromPointer);
  target.addEventListener('pointerdown', fromPointer);
  target.addEventListener('keydown', (e) => {
    if (!Object.hasOwn(KEY_MOVES, e.key)) return;
    e.preventDefault();
    panel.moveCursor(KEY_MOVES[e.key]!);
  });
}
