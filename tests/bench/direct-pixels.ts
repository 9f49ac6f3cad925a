/**
 * Where each pixel of the direct-lighting benchmark looks (tests/bench/direct-bench.ts): the
 * camera ray through it, its hit on the analytic unit sphere (raySphere, the widget's pick code)
 * and whether it lies wholly inside the silhouette. Pure, but imports src/gl/material/view.ts
 * (Vite's shader glob), so only the page and Vitest load it.
 */
import type { Vec3 } from '../../src/brdf/index';
import { cross, normalize, scale } from '../../src/brdf/vec3';
import { raySphere, type SurfaceHit } from '../../src/gl/material/view';
import { SILHOUETTE_MARGIN } from './direct-metrics';

/** A perspective camera looking at the origin (MaterialView.setCamera's), y up. */
export interface LookAtCamera {
  position: Vec3;
  fovDeg: number;
  aspect: number;
}

/** Unit direction of the camera ray through normalised device coordinates (x, y in [-1, 1], y up). */
export function cameraRay(camera: LookAtCamera, ndcX: number, ndcY: number): Vec3 {
  const forward = normalize(scale(camera.position, -1))!;
  const right = normalize(cross(forward, [0, 1, 0]))!;
  const up = cross(right, forward);
  const t = Math.tan((camera.fovDeg * Math.PI) / 360);
  const sx = ndcX * t * camera.aspect;
  const sy = ndcY * t;
  return normalize([forward[0] + sx * right[0] + sy * up[0], forward[1] + sx * right[1] + sy * up[1], forward[2] + sx * right[2] + sy * up[2]])!;
}

/** NDC of a point of a width x height image given in pixels from its bottom-left corner (readPixels order). */
export function pixelNdc(x: number, y: number, width: number, height: number): [number, number] {
  return [(2 * x) / width - 1, (2 * y) / height - 1];
}

/** Hit of o + t d with the sphere of radius r at the origin (raySphere of the unit sphere, scaled). */
function hitsSphere(o: Vec3, d: Vec3, radius: number): boolean {
  return raySphere(scale(o, 1 / radius), d) !== null;
}

/** The surface under pixel (i, j)'s centre (row j from the bottom), or null off the sphere. */
export function pixelHit(camera: LookAtCamera, i: number, j: number, width: number, height: number): SurfaceHit | null {
  const [x, y] = pixelNdc(i + 0.5, j + 0.5, width, height);
  return raySphere(camera.position, cameraRay(camera, x, y));
}

/** Whether all four corners of pixel (i, j) see the sphere shrunk by SILHOUETTE_MARGIN (no partial coverage). */
export function pixelFullyInside(camera: LookAtCamera, i: number, j: number, width: number, height: number): boolean {
  for (const [di, dj] of [
    [0, 0],
    [1, 0],
    [0, 1],
    [1, 1],
  ] as const) {
    const [x, y] = pixelNdc(i + di, j + dj, width, height);
    if (!hitsSphere(camera.position, cameraRay(camera, x, y), 1 - SILHOUETTE_MARGIN)) return false;
  }
  return true;
}

/** Each counted pixel's index (j * width + i) and its n and v: the pixels wholly inside the silhouette. */
export interface SpherePixels {
  index: Int32Array;
  hits: SurfaceHit[];
}

export function spherePixels(camera: LookAtCamera, width: number, height: number): SpherePixels {
  const index: number[] = [];
  const hits: SurfaceHit[] = [];
  for (let j = 0; j < height; j++)
    for (let i = 0; i < width; i++) {
      if (!pixelFullyInside(camera, i, j, width, height)) continue;
      const hit = pixelHit(camera, i, j, width, height);
      if (!hit) continue;
      index.push(j * width + i);
      hits.push(hit);
    }
  return { index: Int32Array.from(index), hits };
}
