/**
 * Keys and pointer on <pbr-furnace>'s canvas. Keys on the focused canvas: the arrows select a
 * sphere (its numbers are announced; Down and Up move by a row), H switches the heat map, M
 * switches multiple-scattering compensation, Escape clears the selection. A click selects the
 * sphere under the pointer and reports that pixel.
 */
import type { FurnaceScalars } from '../../state/furnace';
import type { ChangeSource } from '../../state/schema';

export interface InteractionTarget {
  /** The selected sphere (-1: none), row-major. */
  selected(): number;
  /** Spheres per row (the roughness values). */
  columns(): number;
  values(): Pick<FurnaceScalars, 'view' | 'multiScatter'>;
  select(index: number, announce: boolean): void;
  clearSelection(): void;
  setParam(name: 'view' | 'multiScatter', value: unknown, source: ChangeSource): void;
  announce(text: string): void;
  /** Select and report the point under a client (CSS pixel) position. */
  pickAt(clientX: number, clientY: number): void;
}

/** The sphere an arrow key moves to from `selected` (-1: none yet, so the first one). */
function arrowTarget(key: string, selected: number, columns: number): number | null {
  const steps: Partial<Record<string, number>> = { ArrowRight: 1, ArrowLeft: -1, ArrowDown: columns, ArrowUp: -columns };
  const step = steps[key];
  if (step === undefined) return null;
  return selected < 0 ? 0 : selected + step;
}

export function installKeyboard(canvas: HTMLCanvasElement, target: InteractionTarget): void {
  canvas.addEventListener('keydown', (e) => {
    const next = arrowTarget(e.key, target.selected(), target.columns());
    let handled = true;
    if (next !== null) target.select(next, true);
    else if (e.key === 'h' || e.key === 'H') toggleHeatMap(target);
    else if (e.key === 'm' || e.key === 'M') toggleCompensation(target);
    else if (e.key === 'Escape') target.clearSelection();
    else handled = false;
    if (handled) e.preventDefault();
  });
}

function toggleHeatMap(target: InteractionTarget): void {
  target.setParam('view', target.values().view === 'heat-map' ? 'image' : 'heat-map', 'keyboard');
  target.announce(target.values().view === 'heat-map' ? 'Heat map of |1 − L| shown.' : 'Image shown.');
}

function toggleCompensation(target: InteractionTarget): void {
  target.setParam('multiScatter', !target.values().multiScatter, 'keyboard');
  target.announce(`Multiple-scattering compensation ${target.values().multiScatter ? 'on' : 'off'}.`);
}

export function installPointer(canvas: HTMLCanvasElement, target: InteractionTarget): void {
  canvas.addEventListener('click', (e) => target.pickAt(e.clientX, e.clientY));
}
