/**
 * What <pbr-furnace> reports: the `readout` property's types, built from the parameters and the
 * float targets as last read back (src/gl/furnace/progressive.ts), the canvas's text
 * alternative, and the sentences the live region and the pick line say.
 */
import type { GeometryModel } from '../../brdf/index';
import type { FurnaceProgress } from '../../gl/furnace/progressive';
import { cellSize, spherePixelNormal, sphereRadius, type Arrangement, type EnergyStats } from '../../gl/furnace/layout';
import type { FurnaceViewMode } from '../../gl/furnace/view';
import { FURNACE_SCHEMA, type FurnaceScalars } from '../../state/furnace';
import { formatValue } from '../../state/schema';

export interface SphereReadout {
  roughness: number;
  metallic: number;
  /** sRGB hex, as the attribute */
  albedo: string;
  /** multiple-scattering compensation on */
  compensated: boolean;
  /** reflected energy of the ground truth (so far, see `samples`) */
  truth: EnergyStats;
  /** reflected energy of the fast path */
  fast: EnergyStats;
}

export interface FurnaceReadout {
  spheres: SphereReadout[];
  geometry: GeometryModel;
  multiScatter: boolean;
  view: FurnaceViewMode;
  /** Sample pairs per pixel in the ground truth so far, and when it stops. */
  samples: number;
  targetSamples: number;
  converged: boolean;
  /** Target pixels per sphere cell (odd). */
  cell: number;
}

export interface SpherePixelValues {
  NdotV: number[];
  truth: number[];
  fast: number[];
}

/** Where a point of the canvas fell: a sphere's cell, and the fraction across it (0..1 each way). */
export interface CellHit {
  index: number;
  column: number;
  row: number;
  fx: number;
  fy: number;
}

export const fmtList = (x: number) => String(Math.round(x * 1000) / 1000);
export const energy = (x: number) => (Number.isFinite(x) ? x.toFixed(3) : '…');
export const range = (s: EnergyStats) => (Number.isFinite(s.min) ? `${s.min.toFixed(3)} to ${s.max.toFixed(3)}` : '…');

/** Every sphere of a grid, row-major (roughness fastest): its column, row and index. */
export function forEachSphere(columns: number, rows: number, fn: (column: number, row: number, index: number) => void): void {
  for (let row = 0; row < rows; row++) for (let column = 0; column < columns; column++) fn(column, row, row * columns + column);
}

/** The numbers shown, from the float targets as last read back. */
export function furnaceReadout(p: FurnaceScalars, progress: FurnaceProgress): FurnaceReadout {
  const spheres: SphereReadout[] = [];
  forEachSphere(p.roughness.length, p.metallic.length, (column, row) => {
    const { truth, fast } = progress.stats(column, row);
    spheres.push({
      roughness: p.roughness[column]!,
      metallic: p.metallic[row]!,
      albedo: p.albedo,
      compensated: p.multiScatter,
      truth,
      fast,
    });
  });
  return {
    spheres,
    geometry: p.geometry,
    multiScatter: p.multiScatter,
    view: p.view,
    samples: progress.samplesRead,
    targetSamples: p.samples,
    converged: progress.converged,
    cell: cellSize(p.resolution),
  };
}

/** The canvas's text alternative: follows every setting and the numbers. */
export function textAlternative(p: FurnaceScalars, r: FurnaceReadout, arrangement: Arrangement): string {
  const geometry = FURNACE_SCHEMA.geometry.options.find((o) => o.value === p.geometry)?.label ?? p.geometry;
  const count = p.roughness.length * p.metallic.length;
  const centres = r.spheres.map(
    (s) => `r ${fmtList(s.roughness)}${p.metallic.length > 1 ? ` m ${fmtList(s.metallic)}` : ''} ${energy(s.truth.centre)}/${energy(s.fast.centre)}`,
  );
  const parts = [
    `White furnace: ${count} sphere${count === 1 ? '' : 's'}, albedo ${p.albedo}, metallic ${p.metallic.map(fmtList).join(', ')}, ` +
      `roughness ${p.roughness.map(fmtList).join(', ')}, in an environment of radiance 1`,
    `${geometry}, multiple-scattering compensation ${p.multiScatter ? 'on' : 'off'}`,
    `${arrangement === 'side-by-side' ? 'left' : 'top'}: ground truth (Monte Carlo, ${r.samples} of ${r.targetSamples} samples per pixel); ` +
      `${arrangement === 'side-by-side' ? 'right' : 'bottom'}: fast path (split-sum LUT${p.multiScatter ? ' and Kulla-Conty compensation' : ''})`,
    `${formatValue(FURNACE_SCHEMA.view, p.view)} view`,
    `reflected energy at the sphere centres, ground truth/fast path: ${centres.join(', ')}`,
  ];
  return `${parts.join('; ')}.`;
}

/** The progress line under the picture. */
export function progressText(r: FurnaceReadout): string {
  return r.converged ? `Ground truth: ${r.samples} samples per pixel (complete).` : `Ground truth: ${r.samples} of ${r.targetSamples} samples per pixel…`;
}

/** A selected sphere's numbers, as the live region says them. */
export function sphereSentence(s: SphereReadout | undefined): string {
  if (!s) return '';
  return (
    `Roughness ${fmtList(s.roughness)}, metallic ${fmtList(s.metallic)}: ground truth ${energy(s.truth.centre)} at the centre ` +
    `(${range(s.truth)} over the sphere), fast path ${energy(s.fast.centre)} (${range(s.fast)}).`
  );
}

/** The pixel under a click: its n.v and both images' values, or why it is not on the sphere. */
export function pointSentence(s: SphereReadout, hit: CellHit, progress: FurnaceProgress): string {
  const size = progress.size;
  if (!size) return sphereSentence(s);
  const x = Math.min(size.cell - 1, Math.floor(hit.fx * size.cell));
  const y = Math.min(size.cell - 1, Math.floor((1 - hit.fy) * size.cell));
  const px = spherePixelNormal(x, y, size.cell);
  const values = px ? progress.texel(hit.column, hit.row, x, y) : null;
  const name = `Roughness ${fmtList(s.roughness)}, metallic ${fmtList(s.metallic)}`;
  if (!px || !values) {
    return `${name}: that point is the environment (radiance 1), not the sphere (radius ${sphereRadius(size.cell).toFixed(1)} px).`;
  }
  return (
    `${name}, pixel at n·v ${px.NdotV.toFixed(3)}: ` +
    `ground truth ${energy(values.truth)}, fast path ${energy(values.fast)} (difference ${(values.fast - values.truth).toFixed(4)}).`
  );
}
