/**
 * Pointer and keys on <pbr-material>'s canvas. Drag moves the key light, Shift+drag (or the
 * "Dragging the picture moves: the camera" switch, or the right button) orbits the camera, a
 * click picks the point. Keys on the focused canvas: arrows move the light, Shift+arrows orbit
 * the camera, Enter or Space picks the centre, Escape clears the pick.
 */
import type { ChangeSource } from '../../state/schema';

/** Degrees the light or camera moves per arrow key press. */
const KEY_STEP_DEG = 5;
/** Degrees per CSS pixel of drag. */
const DRAG_DEG_PER_PX = 0.5;
/** A press that moves less than this (CSS px) is a click (a pick), not a drag. */
const CLICK_SLOP_PX = 4;

export type DragMode = 'light' | 'camera';

export interface InteractionTarget {
  /** What a plain drag or arrow key moves now. */
  readonly dragMode: DragMode;
  moveBy(mode: DragMode, dAzimuth: number, dElevation: number, source: ChangeSource): void;
  pickAt(x: number, y: number): void;
  clearPick(statusText: string): void;
}

/** An angle in degrees wrapped to [-180, 180), kept to 1e-3 degree. */
export function wrapDegrees(x: number): number {
  const w = ((((x + 180) % 360) + 360) % 360) - 180;
  return Math.round(w * 1000) / 1000;
}

export function installPointer(canvas: HTMLCanvasElement, target: InteractionTarget): void {
  let start: { x: number; y: number; lastX: number; lastY: number; id: number; mode: DragMode; dragging: boolean } | null = null;
  const local = (e: PointerEvent) => {
    const r = canvas.getBoundingClientRect();
    return { x: e.clientX - r.left, y: e.clientY - r.top };
  };
  canvas.addEventListener('pointerdown', (e) => {
    if (e.button !== 0 && e.button !== 2) return;
    const { x, y } = local(e);
    const mode = e.shiftKey || e.button === 2 ? 'camera' : target.dragMode;
    start = { x, y, lastX: x, lastY: y, id: e.pointerId, mode, dragging: false };
    canvas.setPointerCapture?.(e.pointerId);
  });
  canvas.addEventListener('pointermove', (e) => {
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
    target.moveBy(start.mode, sign * dx * DRAG_DEG_PER_PX, sign * -dy * DRAG_DEG_PER_PX, 'pointer');
  });
  const end = (e: PointerEvent, cancelled: boolean) => {
    if (!start || e.pointerId !== start.id) return;
    const wasClick = !start.dragging && !cancelled;
    start = null;
    if (wasClick) {
      const { x, y } = local(e);
      target.pickAt(x, y);
    }
  };
  canvas.addEventListener('pointerup', (e) => end(e, false));
  canvas.addEventListener('pointercancel', (e) => end(e, true));
  canvas.addEventListener('contextmenu', (e) => e.preventDefault());
}

export function installKeyboard(canvas: HTMLCanvasElement, target: InteractionTarget): void {
  canvas.addEventListener('keydown', (e) => {
    const mode = e.shiftKey ? 'camera' : target.dragMode;
    const step = KEY_STEP_DEG * (mode === 'light' ? 1 : -1);
    let handled = true;
    switch (e.key) {
      case 'ArrowLeft':
        target.moveBy(mode, -step, 0, 'keyboard');
        break;
      case 'ArrowRight':
        target.moveBy(mode, step, 0, 'keyboard');
        break;
      case 'ArrowUp':
        target.moveBy(mode, 0, step, 'keyboard');
        break;
      case 'ArrowDown':
        target.moveBy(mode, 0, -step, 'keyboard');
        break;
      case 'Enter':
      case ' ': {
        const r = canvas.getBoundingClientRect();
        target.pickAt(r.width / 2, r.height / 2);
        break;
      }
      case 'Escape':
        target.clearPick('Pick cleared.');
        break;
      default:
        handled = false;
    }
    if (handled) e.preventDefault();
  });
}

/** The "Dragging the picture moves" radio pair; `onChange` gets the chosen mode. */
export function dragModeControl(current: DragMode, onChange: (mode: DragMode) => void): HTMLFieldSetElement {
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
    input.checked = current === mode;
    input.addEventListener('change', () => {
      if (input.checked) onChange(mode);
    });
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
