/**
 * The 3D lobe mesh (src/plots/lobe3d.ts): its vertices are the TS reference BRDF at their
 * directions, placed at the 2D plot's radius along them; the mesh is closed and consistent; its
 * peak vertex lies where the 2D readout puts the peak, within the grid's resolution.
 */
import { describe, expect, test } from 'vitest';
import { DEG, params, plastic } from './lobeFixtures';
import { evaluateBrdf, type Vec3 } from '../../../src/brdf';
import { lobeModel, type LobeParams } from '../../../src/plots/lobe';
import { buildLobeMesh, gridIndices, signedIncidenceAngle, LOBE3D_ROWS, LOBE3D_COLS } from '../../../src/plots/lobe3d';
import { buildLobePlot, lobeReadout } from '../../../src/plots/lobe-plot';
import { radialAxis } from '../../../src/plots/polar';

// Rec. 709 luminance of linear RGB (ITU-R BT.709-6), the lobe's default channel, written out here
// so the test does not borrow the module's own helper.
const Y = (c: Vec3) => 0.2126 * c[0] + 0.7152 * c[1] + 0.0722 * c[2];

/** The test's own grid direction (row i, column j) and reference value there. */
function expected(p: LobeParams, i: number, j: number, rows: number, cols: number) {
  const theta = (Math.PI / 2) * (i / (rows - 1));
  const phi = (2 * Math.PI * j) / cols;
  const l: Vec3 = [Math.sin(theta) * Math.cos(phi), Math.sin(theta) * Math.sin(phi), Math.cos(theta)];
  const v: Vec3 = [-Math.sin(p.thetaV), 0, Math.cos(p.thetaV)];
  const f = evaluateBrdf(p.material, [0, 0, 1], v, l, p.lobe.model);
  const w = p.quantity === 'fr-cos' ? Math.max(0, l[2]) : 1;
  return { l, total: (Y(f.diffuse) + Y(f.specular)) * w };
}

describe('mesh vertices are the reference lobe', () => {
  const cases: [string, LobeParams, 'linear' | 'log'][] = [
    ['gold, f_r cos, linear', params(), 'linear'],
    ['plastic, f_r, exact Fresnel, log', params({ material: plastic, quantity: 'fr', lobe: lobeModel({ fresnel: 'exact' }) }), 'log'],
    ['gold, multi-scatter, grazing', params({ thetaV: 80 * DEG, lobe: lobeModel({ multiScatter: true }) }), 'linear'],
  ];
  for (const [name, p, scale] of cases) {
    test(name, () => {
      const m = buildLobeMesh(p, scale);
      expect(m.rows * m.cols).toBe(LOBE3D_ROWS * LOBE3D_COLS);
      let max = 0;
      for (let i = 0; i < m.rows; i++) for (let j = 0; j < m.cols; j++) max = Math.max(max, expected(p, i, j, m.rows, m.cols).total);
      // The radius is the 2D plot's axis (radius 1) at the largest vertex value.
      const axis = radialAxis(scale, max, 1);
      expect(m.axisMax).toBe(axis.domain[1]);
      for (let i = 0; i < m.rows; i++) {
        for (let j = 0; j < m.cols; j++) {
          const k = i * m.cols + j;
          const e = expected(p, i, j, m.rows, m.cols);
          // Same float64 operations on the same inputs up to the order of the diffuse + specular
          // sum: 1e-12 relative is the last few bits and nothing else.
          expect(Math.abs(m.values[k]!.total - e.total)).toBeLessThanOrEqual(1e-12 * Math.max(1, e.total));
          // Positions are stored as float32: 2^-24 relative of a radius <= 1, so 1e-6 absolute.
          const r = axis.toRadius(e.total);
          for (let c = 0; c < 3; c++) expect(Math.abs(m.positions[3 * k + c]! - r * e.l[c]!)).toBeLessThan(1e-6);
          expect(Math.abs(m.levels[k]! - r)).toBeLessThan(1e-6);
        }
      }
    });
  }

  test('the lobe is not a sphere: radius varies and reaches 1 only at the peak', () => {
    // Guards against a mesh that ignores the values (e.g. the unit hemisphere).
    const m = buildLobeMesh(params());
    const radii = Array.from({ length: m.rows * m.cols }, (_, k) => Math.hypot(m.positions[3 * k]!, m.positions[3 * k + 1]!, m.positions[3 * k + 2]!));
    const top = Math.max(...radii);
    expect(top).toBeLessThanOrEqual(1 + 1e-6);
    expect(radii[m.peak.index]).toBe(top);
    expect(Math.min(...radii)).toBeLessThan(0.5 * top);
  });
});

describe('mesh topology', () => {
  test('two triangles per cell, every index in range, the azimuthal seam closed', () => {
    const rows = 5;
    const cols = 8;
    const idx = gridIndices(rows, cols);
    expect(idx.length).toBe((rows - 1) * cols * 6);
    expect(Math.max(...idx)).toBe(rows * cols - 1);
    // The last cell of row 0 joins column cols - 1 to column 0.
    const last = Array.from(idx.slice((cols - 1) * 6, cols * 6));
    expect(last).toEqual([cols - 1, 2 * cols - 1, cols, cols - 1, cols, 0]);
    // Each interior edge is shared by exactly two triangles: a closed band, no holes or overlaps.
    const edges = new Map<string, number>();
    for (let t = 0; t < idx.length; t += 3) {
      for (let e = 0; e < 3; e++) {
        const a = idx[t + e]!;
        const b = idx[t + ((e + 1) % 3)]!;
        const key = a < b ? `${a}-${b}` : `${b}-${a}`;
        edges.set(key, (edges.get(key) ?? 0) + 1);
      }
    }
    for (const [key, n] of edges) {
      const [a, b] = key.split('-').map(Number) as [number, number];
      const boundary = (a < cols && b < cols) || (a >= (rows - 1) * cols && b >= (rows - 1) * cols);
      expect(n, key).toBe(boundary ? 1 : 2);
    }
  });
});

describe('the 3D peak is the 2D readout peak', () => {
  // The total is unimodal along the plane of incidence for these cases, so the best grid vertex
  // lies within one polar step of the true maximum (the maximum is between its neighbours):
  // the tolerance is one step, 90 / (rows - 1) = 2 deg.
  const step = 90 / (LOBE3D_ROWS - 1);
  const cases: [string, LobeParams][] = [
    ['gold, 40 deg', params()],
    ['gold, grazing 80 deg (off-specular peak)', params({ thetaV: 80 * DEG })],
    ['rough plastic, 60 deg', params({ material: { ...plastic, roughness: 0.8 }, thetaV: 60 * DEG })],
    ['gold, f_r, 70 deg', params({ thetaV: 70 * DEG, quantity: 'fr' })],
  ];
  for (const [name, p] of cases) {
    test(name, () => {
      const m = buildLobeMesh(p);
      const plot = buildLobePlot({
        material: p.material,
        lobe: p.lobe,
        compare: null,
        thetaDeg: p.thetaV / DEG,
        phiDeg: 0,
        quantity: p.quantity,
        channel: p.channel,
      });
      const peak2d = lobeReadout(plot).main.peak.angle;
      // The peak vertex is in the plane of incidence (y = 0: column 0 or cols / 2).
      const inPlane = signedIncidenceAngle(m.peak.direction, 1e-12) / DEG;
      expect(Number.isNaN(inPlane)).toBe(false);
      expect(Math.abs(inPlane - peak2d)).toBeLessThanOrEqual(step + 1e-9);
      // And the 2D peak is at least as high as any vertex (it is the refined maximum).
      expect(lobeReadout(plot).main.peak.value).toBeGreaterThanOrEqual(m.peak.value * (1 - 1e-12));
    });
  }
});
