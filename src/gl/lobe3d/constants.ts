/**
 * What the 3D lobe view shares with the widget before three.js is loaded (the camera a link
 * compares against): no three.js here, so a 2D-only <pbr-lobe> loads none. The arrows' and the
 * surface's colours are the canvas theme's (src/gl/core/canvasTheme.ts), as is the key's.
 */
/** The camera when nothing turned it: azimuth and elevation, degrees. */
export const DEFAULT_CAMERA: readonly [number, number] = [-30, 25];
