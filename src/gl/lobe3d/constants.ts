/**
 * What the 3D lobe view shares with the widget before three.js is loaded (the key's colours, the
 * camera a link compares against): no three.js here, so a 2D-only <pbr-lobe> loads none.
 */
import { VIRIDIS } from '../../color/colorMaps';

/** The arrows' colours (the 3D view's key shows the same). */
export const ARROW_COLOURS = { normal: 0xffffff, view: 0x56b4e9, mirror: 0xe69f00 } as const;
/** The surface's colour map, low to high BRDF value. */
export const SURFACE_COLOR_MAP = VIRIDIS;
/** The camera when nothing turned it: azimuth and elevation, degrees. */
export const DEFAULT_CAMERA: readonly [number, number] = [-30, 25];
