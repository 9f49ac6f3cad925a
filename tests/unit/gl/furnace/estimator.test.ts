/**
 * The furnace's ground-truth estimator (src/gl/furnace/estimator.ts, the TS twin of
 * shaders/furnace/truth.frag) against the quadrature reference of src/brdf: the point set is
 * stratified as claimed, the frame is orthonormal, and at the widget's default sample count the
 * estimate of a white metal is the model's directional albedo at every n.v the sphere shows,
 * with and without multiple scattering; a black dielectric gives F0 scale + bias.
 */
import { describe, expect, it } from 'vitest';
import type { Model, Vec3 } from '../../../../src/brdf/index';
import { DIELECTRIC_F0, directionalAlbedo, mulberry32, splitSum } from '../../../../src/brdf/index';
import { orthonormalBasis } from '../../../../src/brdf/integrate/basis';
import { estimatePixel, furnacePoint, furnaceScrambleKeys } from '../../../../src/gl/furnace/estimator';
import { cellSize, centrePixel, spherePixels, type SpherePixel } from '../../../../src/gl/furnace/layout';
import { FURNACE_SCHEMA } from '../../../../src/state/furnace';

const SAMPLES = FURNACE_SCHEMA.samples.default;
const CELL = cellSize(FURNACE_SCHEMA.resolution.default);
const ROUGHNESS = FURNACE_SCHEMA.roughness.default;
const COLUMNS = ROUGHNESS.length;

/** About 45 pixels spread over the sphere, plus its centre and the pixel of smallest n.v. */
function testPixels(): SpherePixel[] {
  const all = spherePixels(CELL);
  const picked = all.filter((_, k) => k % 41 === 0);
  const c = centrePixel(CELL);
  picked.push(all.find((p) => p.x === c && p.y === c)!);
  picked.push(all.reduce((a, b) => (b.NdotV < a.NdotV ? b : a)));
  return picked;
}

function estimate(column: number, p: SpherePixel, material: { albedo: Vec3; metallic: number; roughness: number }, model: Model): number {
  const keys = furnaceScrambleKeys(column * CELL + p.x, p.y, COLUMNS * CELL);
  return estimatePixel(material, p.n, [0, 0, 1], keys, 0, SAMPLES, model).sum[0]! / SAMPLES;
}

describe('points', () => {
  // A (0, m, 2)-net: each of the 2^m elementary intervals [a/2^i, (a+1)/2^i) x [b/2^j, (b+1)/2^j),
  // i + j = m, holds exactly one of the first 2^m points (Sobol' 1967; Kollig and Keller 2002:
  // digit scrambling keeps the property). Checked for every shape up to 2^10 points.
  it.each([[[0, 0]], [[0x9e3779b9, 0x7f4a7c15]], [furnaceScrambleKeys(17, 23, 245)]] as [[number, number]][])(
    'every prefix of 2^m points is a (0, m, 2)-net (keys %j)',
    (keys) => {
      for (let m = 1; m <= 10; m++) {
        const n = 1 << m;
        const points = Array.from({ length: n }, (_, i) => furnacePoint(i, keys));
        for (let i = 0; i <= m; i++) {
          const seen = new Set<string>();
          for (const [u, v] of points) seen.add(`${Math.floor(u * (1 << i))},${Math.floor(v * (1 << (m - i)))}`);
          expect(seen.size, `m=${m}, intervals 2^-${i} x 2^-${m - i}`).toBe(n);
        }
      }
    },
  );

  it('points lie in [0, 1)^2 and neighbouring pixels get different scrambles', () => {
    const a = furnaceScrambleKeys(10, 10, 245);
    const b = furnaceScrambleKeys(11, 10, 245);
    expect(a[0]).not.toBe(b[0]);
    expect(a[1]).not.toBe(b[1]);
    for (let i = 0; i < 4096; i++) {
      const [u, v] = furnacePoint(i, a);
      expect(u >= 0 && u < 1 && v >= 0 && v < 1).toBe(true);
    }
  });
});

describe('orthonormalBasis (Duff et al. 2017)', () => {
  it('is orthonormal and right-handed around any unit normal, including both poles', () => {
    const rand = mulberry32(5);
    const normals: Vec3[] = [
      [0, 0, 1],
      [0, 0, -1],
      [1, 0, 0],
      [0, -1, 0],
      [1e-8, 0, -1],
    ];
    for (let k = 0; k < 200; k++) {
      const z = rand() * 2 - 1;
      const phi = rand() * 2 * Math.PI;
      const r = Math.sqrt(1 - z * z);
      normals.push([r * Math.cos(phi), r * Math.sin(phi), z]);
    }
    for (const raw of normals) {
      const len = Math.hypot(...raw);
      const n: Vec3 = [raw[0] / len, raw[1] / len, raw[2] / len];
      const [t, b, nn] = orthonormalBasis(n);
      const dot = (a: Vec3, c: Vec3) => a[0] * c[0] + a[1] * c[1] + a[2] * c[2];
      // float64 arithmetic on unit vectors: 1e-12 is a thousand times its rounding.
      for (const [a, c, want] of [
        [t, t, 1],
        [b, b, 1],
        [t, b, 0],
        [t, nn, 0],
        [b, nn, 0],
      ] as [Vec3, Vec3, number][])
        expect(Math.abs(dot(a, c) - want)).toBeLessThan(1e-12);
      const cross: Vec3 = [t[1] * b[2] - t[2] * b[1], t[2] * b[0] - t[0] * b[2], t[0] * b[1] - t[1] * b[0]];
      expect(dot(cross, nn)).toBeCloseTo(1, 12);
    }
  });
});

describe(`white metal at ${SAMPLES} samples, every n.v of a ${CELL}-pixel sphere`, () => {
  const pixels = testPixels();
  const white = (roughness: number) => ({ albedo: [1, 1, 1] as Vec3, metallic: 1, roughness });
  /**
   * Tolerance 0.003: the estimator's own error. Its RMS over the sphere (this twin, 150 pixels)
   * is 3.7e-4 at r = 1 and below that elsewhere; over ~1800 pixels the worst is near 4 RMS, and
   * the bar the widget must meet is COMPENSATED_BAR = 0.005 / UNCOMPENSATED_BAR = 0.01
   * (tests/e2e/furnace-widget.spec.ts). A wrong weight
   * or pdf misses by the lobe's energy (>= 0.05 at r = 1); a wrong sampler frame by more than 0.01.
   */
  const TOLERANCE = 3e-3;
  for (const multiScatter of [false, true]) {
    const model: Model = { multiScatter };
    it(`${multiScatter ? 'with' : 'without'} multiple scattering: estimate = directionalAlbedo(n.v)`, () => {
      let worst = 0;
      let where = '';
      ROUGHNESS.forEach((r, column) => {
        for (const p of pixels) {
          const err = estimate(column, p, white(r), model) - directionalAlbedo(p.NdotV, r, model);
          if (Math.abs(err) > Math.abs(worst)) [worst, where] = [err, `r=${r} n.v=${p.NdotV.toFixed(3)}`];
        }
      });
      console.log(`white metal, multiScatter=${multiScatter}: worst error ${worst.toExponential(2)} at ${where}`);
      expect(Math.abs(worst), where).toBeLessThan(TOLERANCE);
    });
  }

  it('compensated white metal integrates to 1 within the same tolerance (Kulla-Conty adds 1 - E)', () => {
    const model: Model = { multiScatter: true };
    ROUGHNESS.forEach((r, column) => {
      for (const p of pixels.slice(0, 12)) expect(Math.abs(estimate(column, p, white(r), model) - 1)).toBeLessThan(TOLERANCE);
    });
  });

  it('a black dielectric reflects F0 scale + bias (the Schlick split of the same integral)', () => {
    const black = (roughness: number) => ({ albedo: [0, 0, 0] as Vec3, metallic: 0, roughness });
    let worst = 0;
    ROUGHNESS.forEach((r, column) => {
      for (const p of pixels.slice(0, 12)) {
        const { scale, bias } = splitSum(p.NdotV, r);
        worst = Math.max(worst, Math.abs(estimate(column, p, black(r), {}) - (DIELECTRIC_F0 * scale + bias)));
      }
    });
    console.log(`black dielectric: worst error ${worst.toExponential(2)}`);
    // F0 = 0.04: the reflected energy is 0.04 .. 0.2 here and the error scales with it; 1e-3 is
    // several times the worst seen, and below the 4e-3 a Fresnel of F0 = 0 or 1 would miss by.
    expect(worst).toBeLessThan(1e-3);
  });
});
