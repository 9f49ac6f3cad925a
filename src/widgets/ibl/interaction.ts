/**
 * Pointer and keys on <pbr-ibl>. The split view: press or drag moves the line to the pointer,
 * the arrow keys move it by SPLIT_KEY_STEP percent. The heat map and the three images: a click
 * picks that pixel. The LUT: pointing reads it, and on the focused LUT the arrow keys move the
 * cursor by one step of 1 / LUT_KEY_STEPS. The irradiance radio buttons pick what it shows.
 */
import { clamp } from '../../brdf/vec3';
import { COMPARE_SIZE } from '../../gl/ibl/constants';
import type { IrradianceView } from '../../gl/ibl/display';
import type { ChangeSource } from '../../state/schema';
import type { LutPoint } from './lut-view';
import type { Pixel } from './pick';

/** Arrow keys move the split line by this many percent. */
const SPLIT_KEY_STEP = 2;
/** Arrow keys move the LUT cursor by one node in 1 / LUT_KEY_STEPS of the axis. */
const LUT_KEY_STEPS = 32;

/** The split line's position in percent: read it, and set it (the store validates). */
export interface SplitLine {
  readonly value: number;
  set(percent: number, source: ChangeSource): void;
}

/** Drag (or press) on the split view and the left and right arrow keys move its line. */
export function installSplitLine(canvas: HTMLCanvasElement, line: SplitLine): void {
  let dragging: number | null = null;
  const moveTo = (clientX: number) => {
    const r = canvas.getBoundingClientRect();
    line.set(Math.round(clamp((clientX - r.left) / (r.width || 1), 0, 1) * 100), 'pointer');
  };
  canvas.addEventListener('pointerdown', (e) => {
    dragging = e.pointerId;
    canvas.setPointerCapture?.(e.pointerId);
    moveTo(e.clientX);
  });
  canvas.addEventListener('pointermove', (e) => {
    if (dragging === e.pointerId) moveTo(e.clientX);
  });
  const end = (e: PointerEvent) => {
    if (dragging === e.pointerId) dragging = null;
  };
  canvas.addEventListener('pointerup', end);
  canvas.addEventListener('pointercancel', end);
  canvas.addEventListener('keydown', (e) => {
    const step = e.key === 'ArrowLeft' ? -SPLIT_KEY_STEP : e.key === 'ArrowRight' ? SPLIT_KEY_STEP : 0;
    if (!step) return;
    e.preventDefault();
    line.set(clamp(line.value + step, 0, 100), 'keyboard');
  });
}

/** The pixel of the comparison images under a client position (y up from the bottom row). */
export function pixelAt(canvas: HTMLCanvasElement, clientX: number, clientY: number): Pixel {
  const r = canvas.getBoundingClientRect();
  const u = Math.min(0.999999, Math.max(0, (clientX - r.left) / (r.width || 1)));
  const v = Math.min(0.999999, Math.max(0, (clientY - r.top) / (r.height || 1)));
  return { x: Math.floor(u * COMPARE_SIZE), y: Math.floor((1 - v) * COMPARE_SIZE) };
}

/** A click on any of `canvases` picks the pixel under it. */
export function installPicking(canvases: readonly HTMLCanvasElement[], pick: (px: Pixel) => void): void {
  for (const canvas of canvases) {
    canvas.addEventListener('click', (e) => pick(pixelAt(canvas, e.clientX, e.clientY)));
  }
}

/** The LUT's cursor: where it is, and a way to move it (null: gone). */
export interface LutCursor {
  readonly cursor: LutPoint | null;
  setCursor(point: LutPoint | null): void;
}

/** Pointing at the LUT reads it; focus shows the cursor, and the arrow keys move it. */
export function installLutCursor(canvas: HTMLCanvasElement, target: LutCursor): void {
  const set = (NdotV: number, roughness: number) => target.setCursor({ NdotV: clamp(NdotV, 0, 1), roughness: clamp(roughness, 0, 1) });
  canvas.addEventListener('pointermove', (e) => {
    const r = canvas.getBoundingClientRect();
    set((e.clientX - r.left) / (r.width || 1), 1 - (e.clientY - r.top) / (r.height || 1));
  });
  canvas.addEventListener('pointerleave', () => target.setCursor(null));
  canvas.addEventListener('keydown', (e) => {
    const c = target.cursor ?? { NdotV: 0.5, roughness: 0.5 };
    const d = 1 / LUT_KEY_STEPS;
    const moves: Record<string, [number, number]> = { ArrowLeft: [-d, 0], ArrowRight: [d, 0], ArrowUp: [0, d], ArrowDown: [0, -d] };
    const mv = moves[e.key];
    if (!mv) return;
    e.preventDefault();
    set(c.NdotV + mv[0], c.roughness + mv[1]);
  });
  canvas.addEventListener('focus', () => set(target.cursor?.NdotV ?? 0.5, target.cursor?.roughness ?? 0.5));
}

/** The SH | convolution | difference radio buttons of the irradiance view. */
export function installIrradianceToggle(root: ShadowRoot, current: IrradianceView, onChange: (view: IrradianceView) => void): void {
  for (const input of root.querySelectorAll<HTMLInputElement>('.irr-toggle input')) {
    input.name = 'irr';
    input.id = `irr-${input.value}`;
    (input.nextElementSibling as HTMLLabelElement).htmlFor = input.id;
    input.checked = input.value === current;
    input.addEventListener('change', () => {
      if (input.checked) onChange(input.value as IrradianceView);
    });
  }
}
