/**
 * The pure parts of the direct-lighting benchmark (tests/bench/direct-metrics.ts, direct-pixels.ts):
 * the variants it enumerates, each pixel's ray and hit, the silhouette mask, the reference
 * radiance, the error metrics and the Pareto front.
 */
import * as THREE from 'three';
import { describe, expect, it } from 'vitest';
import { Fd_Lambert } from '../../../src/brdf/index';
import { DEFAULT_VARIANT, rowValues, variantKey } from '../../../src/gl/material/variants';
import { CAMERA_DISTANCE, FOV_DEG, MaterialView } from '../../../src/gl/material/view';
import { VARIANT_TABLE } from '../../../src/state/material';
import { BENCH_ROWS, benchVariants, errorStats, lambertBrdf, median, paretoFront, radiance, SILHOUETTE_MARGIN } from '../../../tests/bench/direct-metrics';
import { timeErrorSvg } from '../../../tests/bench/direct-plot';
import { cameraRay, type LookAtCamera, pixelFullyInside, pixelHit, spherePixels } from '../../../tests/bench/direct-pixels';

const SIZE = 64;
const front: LookAtCamera = { position: [0, 0, CAMERA_DISTANCE], fovDeg: FOV_DEG, aspect: 1 };

describe('benchVariants', () => {
  it('is every combination of the rows, each once, the default first', () => {
    const variants = benchVariants();
    const expected = BENCH_ROWS.reduce((n, name) => n * rowValues(VARIANT_TABLE[name]).length, 1);
    expect(variants).toHaveLength(expected);
    expect(new Set(variants.map(variantKey)).size).toBe(expected);
    expect(variantKey(variants[0]!)).toBe(variantKey(DEFAULT_VARIANT));
  });
});

describe('pixel rays', () => {
  it('match three.js unprojection and MaterialView.pick to 1e-12 (directions) and 1e-9 (hits)', () => {
    const view = new MaterialView();
    view.setCamera(25, -10);
    const p = view.camera.position;
    const camera: LookAtCamera = { position: [p.x, p.y, p.z], fovDeg: FOV_DEG, aspect: 1 };
    for (const [x, y] of [
      [0, 0],
      [0.3, -0.2],
      [-0.5, 0.4],
      [0.9, 0.9],
    ] as const) {
      const d = new THREE.Vector3(x, y, 0.5).unproject(view.camera).sub(view.camera.position).normalize();
      const ours = cameraRay(camera, x, y);
      expect(Math.hypot(ours[0] - d.x, ours[1] - d.y, ours[2] - d.z)).toBeLessThan(1e-12);
      const hit = view.pick(x, y, 1);
      const [i, j] = [((x + 1) / 2) * SIZE - 0.5, ((y + 1) / 2) * SIZE - 0.5];
      const mine = pixelHit(camera, i, j, SIZE, SIZE);
      expect(mine === null).toBe(hit === null);
      if (hit && mine) for (let c = 0; c < 3; c++) expect(Math.abs(mine.n[c]! - hit.n[c]!)).toBeLessThan(1e-9);
    }
  });

  it('the centre pixel looks straight at the sphere: n = v = +z', () => {
    const hit = pixelHit(front, SIZE / 2 - 0.5, SIZE / 2 - 0.5, SIZE, SIZE)!;
    expect(hit.n[2]).toBeCloseTo(1, 12);
    expect(hit.v[2]).toBeCloseTo(1, 12);
  });
});

describe('silhouette mask', () => {
  // The silhouette of the unit sphere seen from distance d is a circle of angular radius
  // asin(1 / d): radius tan(asin(1 / d)) / tan(fov / 2) in NDC, times SIZE / 2 in pixels.
  const radiusPx = (r: number) => (Math.tan(Math.asin(r / CAMERA_DISTANCE)) / Math.tan((FOV_DEG * Math.PI) / 360)) * (SIZE / 2);
  const centreDistance = (i: number, j: number) => Math.hypot(i + 0.5 - SIZE / 2, j + 0.5 - SIZE / 2);

  it('keeps every pixel more than a half diagonal inside the shrunk silhouette, and none that reaches past it', () => {
    const inner = radiusPx(1 - SILHOUETTE_MARGIN);
    for (let j = 0; j < SIZE; j++)
      for (let i = 0; i < SIZE; i++) {
        const d = centreDistance(i, j);
        const inside = pixelFullyInside(front, i, j, SIZE, SIZE);
        if (d < inner - Math.SQRT1_2 - 1e-6) expect(inside).toBe(true);
        if (d > inner) expect(inside).toBe(false);
      }
  });

  it('counts about the disc area less a one-pixel band (within 2%)', () => {
    const inner = radiusPx(1 - SILHOUETTE_MARGIN);
    const { index, hits } = spherePixels(front, SIZE, SIZE);
    expect(hits).toHaveLength(index.length);
    const estimate = Math.PI * (inner - 0.5) ** 2;
    expect(Math.abs(index.length - estimate) / estimate).toBeLessThan(0.02);
  });
});

describe('reference radiance', () => {
  it('Lambert alone: albedo / pi E (n.l), zero facing away (to 1e-15)', () => {
    const albedo = [0.5, 0.25, 1] as const;
    const light = { direction: [0, 0, 2] as const, color: [1, 0.5, 1] as const, intensity: Math.PI };
    const hits = [
      { point: [0, 0, 1] as const, n: [0, 0, 1] as const, v: [0, 0, 1] as const },
      { point: [0, 0, -1] as const, n: [0, 0, -1] as const, v: [0, 0, -1] as const },
    ];
    const L = radiance(hits, [light], lambertBrdf(albedo));
    const expected = [albedo[0] * Fd_Lambert() * Math.PI, albedo[1] * Fd_Lambert() * Math.PI * 0.5, albedo[2] * Fd_Lambert() * Math.PI];
    for (let c = 0; c < 3; c++) expect(Math.abs(L[c]! - expected[c]!)).toBeLessThan(1e-15);
    expect([...L.slice(3)]).toEqual([0, 0, 0]);
  });
});

describe('errorStats', () => {
  it('RMSE, max and relative RMSE of a known difference (to 1e-12), through the decode', () => {
    // Two counted pixels (indices 0 and 2 of three), reference 1 everywhere; errors 0.1 on one
    // channel and -0.2 on another: RMSE = sqrt((0.01 + 0.04) / 6), max 0.2, mean 1.
    const image = Float32Array.from([2.2, 2, 2, 9, 9, 9, 9, 9, 2, 2, 1.6, 9]);
    const reference = [1, 1, 1, 1, 1, 1];
    const s = errorStats(image, reference, [0, 2], (x) => x / 2);
    expect(s.pixels).toBe(2);
    expect(Math.abs(s.rmse - Math.sqrt(0.05 / 6))).toBeLessThan(1e-7);
    expect(Math.abs(s.max - 0.2)).toBeLessThan(1e-7);
    expect(Math.abs(s.relativeRmse - s.rmse)).toBeLessThan(1e-12);
  });

  it('median of odd and even counts', () => {
    expect(median([3, 1, 2])).toBe(2);
    expect(median([4, 1, 3, 2])).toBe(2.5);
  });
});

describe('paretoFront', () => {
  it('keeps the points nothing beats in both, by increasing time', () => {
    const points = [
      { time: 1, error: 5 }, // front
      { time: 2, error: 3 }, // front
      { time: 2.5, error: 4 }, // dominated by (2, 3)
      { time: 3, error: 1 }, // front
      { time: 3, error: 1 }, // equal: kept
      { time: 0.5, error: 9 }, // front (fastest)
      { time: 4, error: 1 }, // dominated by (3, 1): slower, no better
    ];
    expect(paretoFront(points)).toEqual([5, 0, 1, 3, 4]);
  });
});

describe('timeErrorSvg', () => {
  it('draws one mark per point, numbers the front and the peers by time with a key, and escapes labels', () => {
    const points = [
      { label: 'a & b', ratio: 1, rmse: 1e-3, peer: false },
      { label: 'slow, worse', ratio: 2, rmse: 2e-3, peer: false },
      { label: 'slow, better', ratio: 1.5, rmse: 1e-4, peer: false },
      { label: 'three.js', ratio: 0.8, rmse: 5e-3, peer: true },
    ];
    const svg = timeErrorSvg([{ title: '1 light', points }], 'caption');
    expect(svg.startsWith('<svg')).toBe(true);
    expect(svg.match(/<circle /g)?.length).toBe(3 + 2); // three variants, two legend marks
    expect(svg.match(/<rect x=/g)?.length).toBe(1 + 1); // one peer, one legend mark
    expect(svg).toContain('>1  three.js: 0.80x, RMSE 5.00e-3</text>');
    expect(svg).toContain('>2  a &amp; b: 1.00x, RMSE 1.00e-3</text>');
    expect(svg).toContain('>3  slow, better: 1.50x, RMSE 1.00e-4</text>');
    expect(svg).not.toMatch(/>\d+ {2}slow, worse/); // in a tooltip only
  });
});
