/**
 * The read-out cursor of a <pbr-energy> plot, by mouse, touch and keys: hovering snaps it to the
 * nearest plotted node; a tap or click pins it there (a second one elsewhere moves it; hovering
 * leaves a pinned cursor alone); a tap outside the plot unpins it, and Escape sends it back to its
 * resting node. On the focused plot (a slider), arrows move it one node, Page Up and Page Down
 * five, Home and End to the ends (hovering moves it on from there). Shared with <pbr-lobe>'s direction read-out
 * (../lobe/point-readout.ts): `installPinnedCursor`.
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
  /** Pin the cursor where it is (true), or send it back to rest (false). */
  /** Pin where it is (true), or back to rest (false). */
  setPinned(pinned: boolean): void;
  /** The mouse left the plot with nothing pinned (a hover read-out may go; the energy cursor stays). */
  left?(): void;
}

/** What a pinned cursor needs from its plot: where a pointer is, a move by keys, and pin or unpin. */
export interface PinnedCursor {
  /** Move to the pointer (client coordinates); false where the pointer is no place on the plot. */
  pointTo(clientX: number, clientY: number): boolean;
  /** A key that moves the cursor; false for any other key. */
  key(key: string): boolean;
  /** Pin where it is (true), or back to rest (false). */
  setPinned(pinned: boolean): void;
  /** The mouse left the plot with nothing pinned (a hover read-out may go; the energy cursor stays). */
  left?(): void;
}

/**
 * Hover, tap, click, keys and Escape on a plot's read-out `target` (focusable). A touch that
 * turns into a scroll (pointercancel) pins nothing. Returns nothing to undo: the listeners live
 * as long as the target; the document listener for a tap outside is added only while pinned.
 */
export function installPinnedCursor(target: Element, cursor: PinnedCursor): void {
  let pinned = false;
  const pin = (on: boolean) => {
    pinned = on;
    cursor.setPinned(on);
    if (on) document.addEventListener('pointerdown', outside, true);
    else document.removeEventListener('pointerdown', outside, true);
  };
  const outside = (e: Event) => {
    if (!e.composedPath().includes(target)) pin(false);
  };
  const touches = new Set<number>();
  target.addEventListener('pointermove', (e) => {
    const p = e as PointerEvent;
    if (p.pointerType === 'mouse' && !pinned) cursor.pointTo(p.clientX, p.clientY);
  });
  target.addEventListener('pointerleave', (e) => {
    if ((e as PointerEvent).pointerType === 'mouse' && !pinned) cursor.left?.();
  });
  target.addEventListener('pointerdown', (e) => {
    const p = e as PointerEvent;
    if (p.pointerType === 'mouse') {
      if (p.button === 0 && cursor.pointTo(p.clientX, p.clientY)) pin(true);
    } else touches.add(p.pointerId);
  });
  // A touch or pen pins where it lifts, if it was a tap and not the start of a scroll.
  target.addEventListener('pointerup', (e) => {
    const p = e as PointerEvent;
    if (touches.delete(p.pointerId) && cursor.pointTo(p.clientX, p.clientY)) pin(true);
  });
  target.addEventListener('pointercancel', (e) => touches.delete((e as PointerEvent).pointerId));
  target.addEventListener('keydown', (e) => {
    const k = e as KeyboardEvent;
    if (k.key === 'Escape') pin(false);
    else if (cursor.key(k.key)) k.preventDefault();
  });
}

/** The energy plot's cursor on its target (`target`, inside the `overlay` SVG). */
export function installCursor(target: SVGRectElement, overlay: SVGSVGElement, panel: CursorTarget): void {
  installPinnedCursor(target, {
    pointTo: (clientX, clientY) => {
      const p = svgPoint(overlay, clientX, clientY);
      const node = p ? panel.nodeAt(p.x) : null;
      if (node === null) return false;
      panel.moveCursor(() => node);
      return true;
    },
    key: (key) => {
      if (!Object.hasOwn(KEY_MOVES, key)) return false;
      panel.moveCursor(KEY_MOVES[key]!);
      return true;
    },
    setPinned: (pinned) => panel.setPinned(pinned),
  });
}
