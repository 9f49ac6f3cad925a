/**
 * Pointer and keys of <pbr-lobe>: the handle of v on the polar plot (drag, arrows, Page keys,
 * Home and End set the view angle) and the 3D view's orbit (drag or arrows turn the camera).
 * The interaction is kept apart from the state it changes (mafs' MovablePoint): each installer
 * takes the elements and a target to call.
 */
import type { ChangeSource } from '../../state/schema';
import { MAX_VIEW_ANGLE_DEG } from '../../state/lobe';
import { LOBE_FRAME } from '../../plots/polar';
import { RAD_TO_DEG } from '../../plots/lobe-plot';
import { svgPoint } from '../base/svg';

/** What the handle of v changes: the view angle, in degrees. */
export interface ThetaInput {
  setTheta(deg: number, source: ChangeSource): void;
  stepTheta(deltaDeg: number, source: ChangeSource): void;
  thetaTo(deg: number, source: ChangeSource): void;
}

/** Degrees the 3D camera turns per arrow key press, and per pixel of drag. */
export const ORBIT_KEY_STEP_DEG = 10;
export const ORBIT_DRAG_DEG_PER_PX = 0.5;

/** What the 3D view's pointer and keys turn: the camera, by degrees of azimuth and elevation. */
export interface OrbitTarget {
  orbit(dAzimuth: number, dElevation: number, source: ChangeSource): void;
}

/**
 * Drag the handle of v (or its hit line) to the pointer's angle from the normal; the overlay
 * SVG gives the pointer's position in plot units.
 */
export function installThetaPointer(overlay: SVGSVGElement, handle: SVGCircleElement, hit: SVGLineElement, input: ThetaInput): void {
  let dragging: number | null = null;
  const toTheta = (e: PointerEvent) => {
    const p = svgPoint(overlay, e.clientX, e.clientY);
    if (!p) return;
    const x = p.x - LOBE_FRAME.cx;
    const y = p.y - LOBE_FRAME.cy;
    // Signed angle from the normal (up); v is drawn on the left, so either side maps to |t|.
    const t = Math.atan2(x, -y);
    input.setTheta(Math.min(90, Math.abs(t) * RAD_TO_DEG), 'pointer');
  };
  const start = (e: PointerEvent) => {
    if (e.button !== 0) return;
    dragging = e.pointerId;
    (e.target as Element).setPointerCapture?.(e.pointerId);
    handle.focus();
    e.preventDefault();
  };
  const targets: SVGElement[] = [handle, hit];
  for (const el of targets) {
    el.addEventListener('pointerdown', start);
    el.addEventListener('pointermove', (e) => {
      if (dragging === e.pointerId) toTheta(e);
    });
    el.addEventListener('pointerup', (e) => {
      if (dragging === e.pointerId) {
        toTheta(e);
        dragging = null;
      }
    });
    el.addEventListener('pointercancel', () => {
      dragging = null;
    });
  }
}

/** Keys of the handle (a role="slider"): arrows by 1° (0.1° with Shift), Page keys by 10°, Home, End. */
export function installThetaKeys(handle: SVGCircleElement, input: ThetaInput): void {
  handle.addEventListener('keydown', (e) => {
    const step = e.shiftKey ? 0.1 : 1;
    const keys: Record<string, () => void> = {
      ArrowRight: () => input.stepTheta(step, 'keyboard'),
      ArrowUp: () => input.stepTheta(step, 'keyboard'),
      ArrowLeft: () => input.stepTheta(-step, 'keyboard'),
      ArrowDown: () => input.stepTheta(-step, 'keyboard'),
      PageUp: () => input.stepTheta(10, 'keyboard'),
      PageDown: () => input.stepTheta(-10, 'keyboard'),
      Home: () => input.thetaTo(0, 'keyboard'),
      End: () => input.thetaTo(MAX_VIEW_ANGLE_DEG, 'keyboard'),
    };
    const act = keys[e.key];
    if (!act) return;
    e.preventDefault();
    act();
  });
}

/** Drag on the 3D canvas orbits the camera. */
export function installOrbitPointer(canvas: HTMLCanvasElement, target: OrbitTarget): void {
  let drag: { id: number; x: number; y: number } | null = null;
  canvas.addEventListener('pointerdown', (e) => {
    if (e.button !== 0) return;
    drag = { id: e.pointerId, x: e.clientX, y: e.clientY };
    canvas.setPointerCapture?.(e.pointerId);
    canvas.focus();
    e.preventDefault();
  });
  canvas.addEventListener('pointermove', (e) => {
    if (!drag || e.pointerId !== drag.id) return;
    const dx = e.clientX - drag.x;
    const dy = e.clientY - drag.y;
    drag.x = e.clientX;
    drag.y = e.clientY;
    // Dragging right turns the lobe right (the camera moves left); dragging down looks from higher up.
    target.orbit(-dx * ORBIT_DRAG_DEG_PER_PX, dy * ORBIT_DRAG_DEG_PER_PX, 'pointer');
  });
  const end = (e: PointerEvent) => {
    if (drag && e.pointerId === drag.id) drag = null;
  };
  canvas.addEventListener('pointerup', end);
  canvas.addEventListener('pointercancel', end);
}

/** Arrow keys on the 3D canvas orbit the camera (1° steps with Shift). */
export function installOrbitKeys(canvas: HTMLCanvasElement, target: OrbitTarget): void {
  canvas.addEventListener('keydown', (e) => {
    const step = e.shiftKey ? 1 : ORBIT_KEY_STEP_DEG;
    const moves: Record<string, [number, number]> = {
      ArrowLeft: [step, 0],
      ArrowRight: [-step, 0],
      ArrowUp: [0, step],
      ArrowDown: [0, -step],
    };
    const m = moves[e.key];
    if (!m) return;
    e.preventDefault();
    target.orbit(m[0], m[1], 'keyboard');
  });
}
