/**
 * The reference BRDF against the physics: normalisation, bounds, reciprocity, energy.
 * Tolerances are stated where used; quadrature tolerances are ~100x the integrator's own
 * convergence (checked by doubling its resolution while writing these tests).
 */
import { describe, expect, test } from 'vitest';
import type { Vec3, GeometryModel } from '../../../src/brdf/index';
import {
  D_GGX,
  G_BY_MODEL,
  GEOMETRY_MODELS,
  allModels,
  directionalAlbedo,
  evaluateBrdf,
  evaluateTerms,
  G_SchlickGGX,
  G_SmithSeparable,
  splitSum,
  alphaFromRoughness,
  MIN_ROUGHNESS,
} from '../../../src/brdf/index';
import { N, WHITE_METAL, albedoByHalfVectors, dir, integrateCC, integrateHalfVectors, randomUpper, relErr, seeded } from './oracle';

const ROUGHNESSES = [0.01, 0.02, 0.05, 0.1, 0.25, 0.5, 0.75, 1];

describe('D: GGX is a normalised distribution of normals', () => {
  // integral D(h) (n.h) dω_h = 1 (Walter et al. 2007, eq. 4). Clenshaw-Curtis panels on the GGX width
  // converge to ~1e-10 here; 1e-7 leaves room without hiding a wrong constant (pi is 1e0 off).
  test.each(ROUGHNESSES)('roughness %f', (r) => {
    const alpha = alphaFromRoughness(r);
    const total = integrateHalfVectors((h) => D_GGX(h[2], h[0] * h[0] + h[1] * h[1], alpha) * h[2], alpha, 8);
    expect(Math.abs(total - 1)).toBeLessThan(1e-7);
  });

  test('roughness below the minimum is clamped to MIN_ROUGHNESS, not passed on', () => {
    const m0 = { ...WHITE_METAL, roughness: 0 };
    const mMin = { ...WHITE_METAL, roughness: MIN_ROUGHNESS };
    const v = dir(0.7, 0),
      l = dir(0.7, Math.PI);
    expect(evaluateBrdf(m0, N, v, l).specular).toEqual(evaluateBrdf(mMin, N, v, l).specular);
    const slightlyAbove = evaluateBrdf({ ...WHITE_METAL, roughness: 0.0101 }, N, v, l).specular[0];
    expect(slightlyAbove).not.toEqual(evaluateBrdf(mMin, N, v, l).specular[0]);
  });
});

describe('G: masking-shadowing bounds and limits', () => {
  const rand = seeded(7);
  test('G is in [0, 1] for every model', () => {
    for (let i = 0; i < 2000; i++) {
      const mv = 1e-6 + rand(),
        ml = 1e-6 + rand();
      const alpha = alphaFromRoughness(rand());
      for (const g of GEOMETRY_MODELS) {
        const G = G_BY_MODEL[g](Math.min(1, mv), Math.min(1, ml), alpha);
        expect(G).toBeGreaterThanOrEqual(0);
        expect(G).toBeLessThanOrEqual(1);
      }
    }
  });
  test('G -> 1 as alpha -> 0 away from grazing', () => {
    // At alpha = 1e-8 the deviation is O(alpha / mu) for Schlick-GGX (k = alpha/2) and
    // O(alpha^2 / mu^2) for Smith; 1e-6 covers mu >= 0.05.
    for (const g of GEOMETRY_MODELS) for (const mu of [0.05, 0.3, 1]) expect(1 - G_BY_MODEL[g](mu, mu, 1e-8)).toBeLessThan(1e-6);
  });
  test('Schlick-GGX with k = alpha/2 equals separable Smith at alpha = 1', () => {
    for (let i = 0; i <= 50; i++)
      for (let j = 0; j <= 50; j++) {
        const mv = Math.max(i / 50, 1e-6),
          ml = Math.max(j / 50, 1e-6);
        expect(relErr(G_SchlickGGX(mv, ml, 1), G_SmithSeparable(mv, ml, 1))).toBeLessThan(1e-14);
      }
  });
  test('height-correlated <= separable (correlation only removes double counting)', () => {
    for (let i = 0; i < 500; i++) {
      const mv = 1e-4 + rand() * 0.9999,
        ml = 1e-4 + rand() * 0.9999,
        alpha = alphaFromRoughness(rand());
      expect(G_BY_MODEL['smith-height-correlated'](mv, ml, alpha)).toBeGreaterThanOrEqual(G_BY_MODEL['smith-separable'](mv, ml, alpha) - 1e-15);
    }
  });
});

describe('Helmholtz reciprocity: f(v, l) = f(l, v)', () => {
  test.each(allModels().map((m) => [JSON.stringify(m), m] as const))('%s', (_, model) => {
    const rand = seeded(11);
    for (let i = 0; i < 300; i++) {
      const m = { albedo: [rand(), rand(), rand()] as Vec3, metallic: [0, 0.5, 1][i % 3]!, roughness: rand() };
      const v = randomUpper(rand),
        l = randomUpper(rand);
      const a = evaluateBrdf(m, N, v, l, model),
        b = evaluateBrdf(m, N, l, v, model);
      // float64 evaluation of the same symmetric expression in another order: 1e-12 relative.
      for (let c = 0; c < 3; c++) {
        expect(relErr(a.specular[c]!, b.specular[c]!)).toBeLessThan(1e-12);
        expect(relErr(a.diffuse[c]!, b.diffuse[c]!)).toBeLessThan(1e-12);
      }
    }
  });
});

describe('energy: the specular albedo with F = 1', () => {
  const specular =
    (r: number, geometry: GeometryModel, multiScatter = false) =>
    (v: Vec3, l: Vec3) =>
      evaluateBrdf({ ...WHITE_METAL, roughness: r }, N, v, l, { geometry, multiScatter }).specular[0];

  test.each(GEOMETRY_MODELS)('%s: <= 1 at every roughness and angle', (geometry) => {
    for (const r of [0, ...ROUGHNESSES])
      for (const mu of [1e-4, 0.01, 0.05, 0.2, 0.5, 0.8, 1]) {
        expect(directionalAlbedo(mu, r, { geometry })).toBeLessThanOrEqual(1 + 1e-9);
      }
  });

  test.each(GEOMETRY_MODELS)('%s: brute-force integration of evaluateBrdf equals directionalAlbedo', (geometry) => {
    // Independent path: the BRDF itself integrated over half vectors (not the split-sum code).
    // Both integrators are converged to ~1e-5; 1e-4 is the accuracy README.md states for
    // splitSum / directionalAlbedo ("within 1e-4 of brute force").
    for (const r of [0.05, 0.3, 0.7, 1])
      for (const mu of [0.05, 0.3, 0.7, 1]) {
        const brute = albedoByHalfVectors(specular(r, geometry), dir(mu, 0), alphaFromRoughness(r));
        expect(Math.abs(brute - directionalAlbedo(mu, r, { geometry }))).toBeLessThan(1e-4);
        expect(brute).toBeLessThanOrEqual(1 + 1e-4);
      }
  });

  test.each(GEOMETRY_MODELS)('%s: == 1 with multiple-scattering compensation (white furnace)', (geometry) => {
    // The compensated lobe is integrated by brute force: single scattering over half vectors,
    // the smooth multiple-scattering lobe over l. 1e-3 is the bar README.md states for a
    // compensated white metal (n.v >= 0.01); the table's interpolation error is below it.
    for (const r of [0.01, 0.1, 0.3, 0.6, 1])
      for (const mu of [0.01, 0.05, 0.3, 0.7, 1]) {
        const v = dir(mu, 0);
        const alpha = alphaFromRoughness(r);
        const m = { ...WHITE_METAL, roughness: r };
        const model = { geometry, multiScatter: true };
        const single = albedoByHalfVectors(
          (vv, l) => {
            const t = evaluateTerms(m, N, vv, l, model);
            return t ? t.specular[0] - t.multiScatter[0] : 0;
          },
          v,
          alpha,
          128,
        );
        const multi = integrateMultiScatter(m, v, model);
        expect(Math.abs(single + multi - 1)).toBeLessThan(1e-3);
        expect(Math.abs(directionalAlbedo(mu, r, model) - 1)).toBeLessThan(1e-3);
      }
  });
});

function integrateMultiScatter(
  m: { albedo: Vec3; metallic: number; roughness: number },
  v: Vec3,
  model: { geometry: GeometryModel; multiScatter: boolean },
): number {
  // The ms lobe depends on l only through 1 - E(n.l), which varies on the scale n.l ~ alpha:
  // Gauss panels in n.l clustered there; no phi dependence, so 2 pi times the n.l integral.
  const alpha = alphaFromRoughness(m.roughness);
  const edges = [0];
  for (let x = alpha / 16; x < 1; x *= 2) edges.push(x);
  edges.push(1);
  let sum = 0;
  for (let k = 0; k + 1 < edges.length; k++) {
    const a = edges[k]!,
      b = edges[k + 1]!;
    sum += integrateCC(
      (mu) => {
        const l = dir(mu, 2.0); // any azimuth: the lobe is isotropic
        const t = evaluateTerms(m, N, v, l, model);
        return t ? t.multiScatter[0] * mu : 0;
      },
      a,
      b,
      16,
    );
  }
  return 2 * Math.PI * sum;
}

describe('split-sum limits (Karis 2013)', () => {
  test('roughness -> 0: scale = 1 - (1 - mu)^5, bias = (1 - mu)^5', () => {
    for (const mu of [0.05, 0.2, 0.5, 0.9, 1]) {
      const c = (1 - mu) ** 5;
      // Smith: G deviates from 1 by O(alpha^2 / mu^2) = 4e-6 at alpha = 1e-4, mu = 0.05.
      for (const geometry of ['smith-separable', 'smith-height-correlated'] as const) {
        const s = splitSum(mu, MIN_ROUGHNESS, { geometry });
        expect(Math.abs(s.scale - (1 - c))).toBeLessThan(1e-5);
        expect(Math.abs(s.bias - c)).toBeLessThan(1e-5);
      }
      // Schlick-GGX: G = 1 - 2k (1 - mu) / mu + ..., k = alpha / 2 = 5e-5: 1.9e-3 at mu = 0.05,
      // so both halves are within 2.5e-3 relative of the limit.
      const s = splitSum(mu, MIN_ROUGHNESS);
      expect(Math.abs(s.scale / (1 - c) - 1)).toBeLessThan(2.5e-3);
      if (c > 0) expect(Math.abs(s.bias / c - 1)).toBeLessThan(2.5e-3);
    }
  });
  test.each(GEOMETRY_MODELS)('%s: n.v = 1, alpha = 1 gives 1 - ln 2', (geometry) => {
    // Closed form: at alpha = 1 GGX is D = 1 / pi (Walter et al. 2007, eq. 33), and at n.v = 1
    // every G here reduces to G1(l) = 2 mu / (1 + mu) (Heitz 2014, eq. 98 and 99 with
    // Lambda(v) = 0; Karis 2013, eq. 4 with k = 1/2), so E = integral D G / (4 n.v) dl
    // = integral_0^1 mu / (1 + mu) dmu = 1 - ln 2. 1e-7 is the quadrature's noise x10.
    expect(Math.abs(directionalAlbedo(1, 1, { geometry }) - (1 - Math.LN2))).toBeLessThan(1e-7);
  });
  test('the conventions differ at grazing: about 0.92 (height-correlated) vs 0.60 (separable) at mu = 0.02', () => {
    expect(directionalAlbedo(0.02, 1, { geometry: 'smith-height-correlated' })).toBeCloseTo(0.92, 2);
    expect(directionalAlbedo(0.02, 1, { geometry: 'smith-separable' })).toBeCloseTo(0.6, 2);
  });
  test('zero where the BRDF is zero', () => {
    expect(splitSum(0, 0.5)).toEqual({ scale: 0, bias: 0 });
    expect(splitSum(-0.5, 0.5)).toEqual({ scale: 0, bias: 0 });
    expect(directionalAlbedo(Number.NaN, 0.5)).toBe(0);
  });
});

import { directionalReflectance, evaluateBlinnPhong, averageAlbedo as averageAlbedoOf } from '../../../src/brdf/index';
describe('directional reflectance R(v) of a whole material', () => {
  test('white Lambert reflects exactly everything; a white metal reflects its specular albedo', () => {
    const lambert = directionalReflectance(() => [1 / Math.PI, 1 / Math.PI, 1 / Math.PI], N, dir(0.6, 0.4), 0.5);
    expect(Math.abs(lambert[0] - 1)).toBeLessThan(1e-6);
    for (const r of [0.05, 0.5, 1])
      for (const mu of [0.1, 0.7]) {
        const m = { ...WHITE_METAL, roughness: r };
        const R = directionalReflectance((l) => evaluateBrdf(m, N, dir(mu, 0), l).specular, N, dir(mu, 0), alphaFromRoughness(r));
        // The same integral as directionalAlbedo by another method; 1e-4 as README.md states.
        expect(Math.abs(R[0] - directionalAlbedo(mu, r))).toBeLessThan(1e-4);
      }
  });
  test('any normal: the frame is built around n', () => {
    const n: Vec3 = [0.6, 0, 0.8],
      v: Vec3 = [0, 0.6, 0.8];
    const R = directionalReflectance(() => [1 / Math.PI, 0, 0], n, v, 0.3);
    expect(Math.abs(R[0] - 1)).toBeLessThan(1e-6);
    expect(directionalReflectance(() => [1, 1, 1], N, [0, 0, -1], 0.3)).toEqual([0, 0, 0]);
  });
  test('legacy Blinn-Phong on a white dielectric reflects more than it receives (lesson 2)', () => {
    const m = { albedo: [1, 1, 1] as Vec3, metallic: 0, roughness: 0.6 };
    const v: Vec3 = [0, 0, 1];
    const bp = directionalReflectance(
      (l) => {
        const f = evaluateBlinnPhong(m, N, v, l);
        return [f.diffuse[0] + f.specular[0], 0, 0];
      },
      N,
      v,
      alphaFromRoughness(0.6),
    );
    expect(bp[0]).toBeGreaterThan(2);
    const ct = directionalReflectance(
      (l) => {
        const f = evaluateBrdf(m, N, v, l);
        return [f.diffuse[0] + f.specular[0], 0, 0];
      },
      N,
      v,
      alphaFromRoughness(0.6),
    );
    expect(ct[0]).toBeLessThanOrEqual(1);
    expect(averageAlbedoOf(0.6)).toBeLessThan(1);
  });
});
