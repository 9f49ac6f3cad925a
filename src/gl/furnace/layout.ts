/**
 * Geometry of <pbr-furnace>, shared by its shaders (as defines and uniforms), its readout and
 * its DOM labels. Pure: no DOM, no three.js.
 *
 * Float targets: one square cell of `cell` x `cell` pixels per sphere (cell odd, so the centre
 * pixel sits on the sphere's centre, n.v = 1), column k = roughness k, row j = metallic j with
 * row 0 at the top of the image (the highest rows of the target, GL's origin being bottom-left).
 * The sphere is seen by an orthographic camera along -z: at a pixel centre, n = (x, y, z) with
 * (x, y) the offset from the centre in sphere radii, and v = +z, so n.v = z
 * (twin of shaders/furnace/sphere.glsl, furnacePixel).
 *
 * Canvas: two panels (ground truth, fast path) of cells, side by side when each cell can be at
 * least MIN_SIDE_BY_SIDE_CELL_PX wide, else stacked; lengths are in cell widths ("units").
 */
import type { Vec3 } from '../../brdf/index';
import { REC709_LUMINANCE } from '../../color/luminance';

/** Most roughness values (columns) and metallic values (rows) one furnace shows. */
export const FURNACE_MAX_COLUMNS = 8;
export const FURNACE_MAX_ROWS = 4;
/** Pixels of environment between each sphere and its cell's edge (the display filters across it). */
export const FURNACE_SPHERE_MARGIN = 1;

/** The odd cell size for a requested sphere resolution (pixels across a sphere's cell). */
export function cellSize(resolution: number): number {
  const r = Math.max(3, Math.round(resolution));
  return r % 2 === 1 ? r : r + 1;
}

/** Sphere radius in target pixels. */
export function sphereRadius(cell: number): number {
  return cell / 2 - FURNACE_SPHERE_MARGIN;
}

export interface SpherePixel {
  /** Pixel column within the cell, 0 = left. */
  x: number;
  /** Pixel row within the cell, 0 = bottom (GL order). */
  y: number;
  n: Vec3;
  NdotV: number;
}

/** The normal at pixel (x, y) of a cell, or null where the pixel centre misses the sphere. */
export function spherePixelNormal(x: number, y: number, cell: number): SpherePixel | null {
  const radius = sphereRadius(cell);
  const dx = (x + 0.5 - cell / 2) / radius;
  const dy = (y + 0.5 - cell / 2) / radius;
  const rho2 = dx * dx + dy * dy;
  if (!(rho2 < 1)) return null;
  const z = Math.sqrt(1 - rho2);
  return { x, y, n: [dx, dy, z], NdotV: z };
}

const pixelCache = new Map<number, readonly SpherePixel[]>();

/** Every pixel of a cell whose centre lies on the sphere (row-major from the bottom). */
export function spherePixels(cell: number): readonly SpherePixel[] {
  let list = pixelCache.get(cell);
  if (!list) {
    const out: SpherePixel[] = [];
    for (let y = 0; y < cell; y++)
      for (let x = 0; x < cell; x++) {
        const p = spherePixelNormal(x, y, cell);
        if (p) out.push(p);
      }
    list = Object.freeze(out);
    pixelCache.set(cell, list);
  }
  return list;
}

/** Index of the centre pixel on both axes (its n.v is exactly 1). */
export function centrePixel(cell: number): number {
  return (cell - 1) / 2;
}

export interface TargetSize {
  columns: number;
  rows: number;
  cell: number;
  width: number;
  height: number;
}

export function targetSize(columns: number, rows: number, cell: number): TargetSize {
  return { columns, rows, cell, width: columns * cell, height: rows * cell };
}

/** Index of the first float (of 4) of a cell's pixel in a readPixels buffer (bottom row first). */
export function texelOffset(t: TargetSize, column: number, row: number, x: number, y: number): number {
  const gx = column * t.cell + x;
  const gy = (t.rows - 1 - row) * t.cell + y;
  return (gy * t.width + gx) * 4;
}

/** Y of linear RGB with the Rec. 709 weights (src/color/luminance.ts). */
export function luminanceAt(data: ArrayLike<number>, offset: number, scale: number): number {
  return (REC709_LUMINANCE[0] * data[offset]! + REC709_LUMINANCE[1] * data[offset + 1]! + REC709_LUMINANCE[2] * data[offset + 2]!) * scale;
}

export interface EnergyStats {
  /** Reflected energy (luminance of L_out for radiance 1) at the centre pixel, n.v = 1. */
  centre: number;
  /** Its minimum and maximum over the sphere's pixels. */
  min: number;
  max: number;
}

/** Centre, minimum and maximum of one sphere in a float target (scale: 1 / sample count or 1). */
export function sphereStats(data: ArrayLike<number>, t: TargetSize, column: number, row: number, scale: number): EnergyStats {
  let min = Infinity;
  let max = -Infinity;
  for (const p of spherePixels(t.cell)) {
    const y = luminanceAt(data, texelOffset(t, column, row, p.x, p.y), scale);
    if (y < min) min = y;
    if (y > max) max = y;
  }
  const c = centrePixel(t.cell);
  return { centre: luminanceAt(data, texelOffset(t, column, row, c, c), scale), min, max };
}

/** Per-pixel luminance of one sphere, in the order of spherePixels(cell). */
export function sphereValues(data: ArrayLike<number>, t: TargetSize, column: number, row: number, scale: number): number[] {
  return spherePixels(t.cell).map((p) => luminanceAt(data, texelOffset(t, column, row, p.x, p.y), scale));
}

// ---- canvas layout ------------------------------------------------------------------------

export type Arrangement = 'side-by-side' | 'stacked';

/** Lengths in cell widths. */
export const LAYOUT = {
  /** Gap between the cells of a row. */
  columnGap: 0.06,
  /** Label strip under each row of cells (the sphere's numbers). */
  labelStrip: 0.3,
  /** Title strip above each panel. */
  title: 0.34,
  /** Between the two panels. */
  panelGap: 0.2,
  /** Around everything. */
  padding: 0.08,
} as const;

/** Side by side only if each cell then gets at least this many CSS pixels. */
export const MIN_SIDE_BY_SIDE_CELL_PX = 96;

export interface Rect {
  x: number;
  y: number;
  w: number;
  h: number;
}

export interface CanvasLayout {
  arrangement: Arrangement;
  columns: number;
  rows: number;
  /** Whole canvas, in units. */
  width: number;
  height: number;
  /** Per panel (0 = ground truth, 1 = fast path): its title strip and its cell area, y down. */
  panels: readonly { title: Rect; cells: Rect }[];
  /** Distance between the top-left corners of neighbouring cells. */
  pitch: { x: number; y: number };
}

/** The arrangement that fits a widget `cssWidth` pixels wide. */
export function chooseArrangement(columns: number, cssWidth: number): Arrangement {
  const sideBySide = canvasLayout(columns, 1, 'side-by-side');
  return cssWidth / sideBySide.width >= MIN_SIDE_BY_SIDE_CELL_PX ? 'side-by-side' : 'stacked';
}

export function canvasLayout(columns: number, rows: number, arrangement: Arrangement): CanvasLayout {
  const L = LAYOUT;
  const pitch = { x: 1 + L.columnGap, y: 1 + L.labelStrip };
  const cellsW = columns + (columns - 1) * L.columnGap;
  const cellsH = rows * pitch.y;
  const panel = (x: number, y: number) => ({
    title: { x, y, w: cellsW, h: L.title },
    cells: { x, y: y + L.title, w: cellsW, h: cellsH },
  });
  const panelH = L.title + cellsH;
  if (arrangement === 'side-by-side') {
    return {
      arrangement,
      columns,
      rows,
      pitch,
      width: 2 * L.padding + 2 * cellsW + L.panelGap,
      height: 2 * L.padding + panelH,
      panels: [panel(L.padding, L.padding), panel(L.padding + cellsW + L.panelGap, L.padding)],
    };
  }
  return {
    arrangement,
    columns,
    rows,
    pitch,
    width: 2 * L.padding + cellsW,
    height: 2 * L.padding + 2 * panelH + L.panelGap,
    panels: [panel(L.padding, L.padding), panel(L.padding, L.padding + panelH + L.panelGap)],
  };
}

/** Top-left corner of cell (column, row) of a panel, in units. */
export function cellRect(layout: CanvasLayout, panel: number, column: number, row: number): Rect {
  const c = layout.panels[panel]!.cells;
  return { x: c.x + column * layout.pitch.x, y: c.y + row * layout.pitch.y, w: 1, h: 1 };
}
