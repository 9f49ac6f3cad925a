/**
 * The reference BRDF against exact values: closed forms, an independent path tracer's GGX, the
 * exact Fresnel equations, high-precision split-sum integrals, samplers, tables.
 */
import { describe, expect, test } from 'vitest';
import type { Vec3 } from '../../src/brdf/index';
import {
  GEOMETRY_MODELS, evaluateBrdf, fresnelDielectric, F_Schlick, splitSum, splitSumMonteCarlo, alphaFromRoughness,
  Lambda_GGX, energyTable, lookupEnergy, lookupEnergyLost, directionalAlbedo, integrate1D, specularF0,
  sampleUniformHemisphere, pdfUniformHemisphere, sampleCosineHemisphere, pdfCosineHemisphere, sampleGGX_NDF, pdfGGX_NDF,
  sampleGGX_VNDF, pdfGGX_VNDF, hammersley, splitSumTable, tableNdotV, tableRoughness, MIN_ROUGHNESS,
  shininessFromRoughness, BlinnPhong, energyMu,
} from '../../src/brdf/index';
import { N, WHITE_METAL, dir, pathTracerGGX, randomUpper, relErr, seeded, albedoByHalfVectors } from './helpers';

const rand = seeded(2024);

/** Independent closed forms of G (Heitz 2014 eq. 98, 99; Karis 2013 eq. 4) via Lambda from tan^2. */
function lambdaTan(mu: number, alpha: number): number {
  const t2 = (1 - mu * mu) / (mu * mu);
  return (Math.sqrt(1 + alpha * alpha * t2) - 1) / 2;
}
const closedG: Record<string, (mv: number, ml: number, a: number) => number> = {
  'schlick-ggx': (mv, ml, a) => (mv / (mv * (1 - a / 2) + a / 2)) * (ml / (ml * (1 - a / 2) + a / 2)),
  'smith-separable': (mv, ml, a) => (1 / (1 + lambdaTan(mv, a))) * (1 / (1 + lambdaTan(ml, a))),
  'smith-height-correlated': (mv, ml, a) => 1 / (1 + lambdaTan(mv, a) + lambdaTan(ml, a)),
};
function textbookD(NdotH: number, a: number): number {
  const d = NdotH * NdotH * (a * a - 1) + 1;
  return (a * a) / (Math.PI * d * d);
}

describe('closed forms', () => {
  test.each(GEOMETRY_MODELS)('%s: specular = D G F / (4 n.l n.v) to 1e-7 relative', (geometry) => {
    // float64 throughout; the textbook D and tan-form Lambda lose ~1e-9 relative at worst here.
    for (let i = 0; i < 3000; i++) {
      const r = Math.max(0.01, rand());
      const alpha = alphaFromRoughness(r);
      const v = randomUpper(rand, 1e-3), l = randomUpper(rand, 1e-3);
      const h = normalize3([v[0] + l[0], v[1] + l[1], v[2] + l[2]]);
      const f = evaluateBrdf({ ...WHITE_METAL, roughness: r }, N, v, l, { geometry }).specular[0];
      const expected = (textbookD(h[2], alpha) * closedG[geometry]!(v[2], l[2], alpha)) / (4 * v[2] * l[2]);
      expect(relErr(f, expected)).toBeLessThan(1e-7);
    }
  });

  test('smith-separable matches an independent path tracer GGX to 1e-5 relative, grazing included', () => {
    for (let i = 0; i < 5000; i++) {
      const r = Math.max(0.01, rand());
      const v = randomUpper(rand, 1e-5), l = randomUpper(rand, 1e-5);
      const f = evaluateBrdf({ ...WHITE_METAL, roughness: r }, N, v, l, { geometry: 'smith-separable' }).specular[0];
      expect(relErr(f, pathTracerGGX(v, l, alphaFromRoughness(r)))).toBeLessThan(1e-5);
    }
  });

  test('Lambda from cosines equals Lambda from tan^2 (Heitz 2014 eq. 72)', () => {
    for (let i = 0; i < 1000; i++) {
      const mu = 1e-4 + rand() * (1 - 1e-4), a = alphaFromRoughness(rand());
      expect(relErr(Lambda_GGX(mu, a) + 1, lambdaTan(mu, a) + 1)).toBeLessThan(1e-12);
    }
  });

  test('metallic = 1, albedo = 1 gives F = 1 exactly; dielectric F0 = 0.04', () => {
    expect(specularF0({ albedo: [1, 1, 1], metallic: 1, roughness: 0.5 })).toEqual([1, 1, 1]);
    expect(specularF0({ albedo: [0.3, 0.2, 0.1], metallic: 0, roughness: 0.5 })).toEqual([0.04, 0.04, 0.04]);
  });
});

describe('Fresnel', () => {
  test('Schlick: F(0) = F0, F(90 deg) = 1', () => {
    for (const f0 of [0, 0.04, 0.5, 1]) {
      expect(F_Schlick(1, f0)).toBe(f0);
      expect(F_Schlick(0, f0)).toBe(1);
    }
  });
  test('exact: fresnelDielectric(1, 1.5) = 0.04, grazing = 1', () => {
    expect(fresnelDielectric(1, 1.5)).toBeCloseTo(0.04, 15);
    expect(fresnelDielectric(0, 1.5)).toBe(1);
  });
  test('exact Fresnel within 1e-6 of the angle form of the Fresnel equations (Born and Wolf 1.5.2)', () => {
    // R_s = (sin(ti - tt) / sin(ti + tt))^2, R_p = (tan(ti - tt) / tan(ti + tt))^2, averaged.
    for (const eta of [1.33, 1.5, 2.4, 0.67]) for (let i = 1; i < 200; i++) {
      const ti = (i / 200) * (Math.PI / 2);
      const st = Math.sin(ti) / eta;
      const expected = st >= 1 ? 1 : (() => {
        const tt = Math.asin(st);
        const rs = (Math.sin(ti - tt) / Math.sin(ti + tt)) ** 2;
        const rp = (Math.tan(ti - tt) / Math.tan(ti + tt)) ** 2;
        return (rs + rp) / 2;
      })();
      expect(Math.abs(fresnelDielectric(Math.cos(ti), eta) - expected)).toBeLessThan(1e-6);
    }
  });
  test('Schlick vs exact for eta = 1.5: within the known bound (about +0.036 near 85 deg)', () => {
    let worst = 0, at = 0;
    for (let i = 0; i <= 9000; i++) {
      const t = (i / 9000) * (Math.PI / 2);
      const d = F_Schlick(Math.cos(t), 0.04) - fresnelDielectric(Math.cos(t), 1.5);
      if (Math.abs(d) > Math.abs(worst)) { worst = d; at = (t * 180) / Math.PI; }
    }
    expect(worst).toBeGreaterThan(0.03);
    expect(worst).toBeLessThan(0.04);
    expect(at).toBeGreaterThan(80);
    expect(at).toBeLessThan(89);
  });
});

describe('split-sum against high-precision integration', () => {
  test.each(GEOMETRY_MODELS)('%s: within 1e-4 of a brute-force integral of the BRDF', (geometry) => {
    // The brute-force integrator (half vectors, horizon by bisection, 256 phi x clustered Gauss)
    // converges to ~1e-6 on these points, so 1e-4 tests splitSum, not the integrator.
    for (const r of [0.01, 0.1, 0.4, 1]) for (const mu of [0.01, 0.1, 0.5, 1]) {
      const alpha = alphaFromRoughness(r);
      const v = dir(mu, 0);
      const F0 = 0.5; // scale + bias recovered from two F0 values: F0 = 1 and F0 = 0
      const withF = (f0: number) => albedoByHalfVectors((vv, l) => {
        const h = normalize3([vv[0] + l[0], vv[1] + l[1], vv[2] + l[2]]);
        const white = evaluateBrdf({ ...WHITE_METAL, roughness: r }, N, vv, l, { geometry }).specular[0];
        return white * F_Schlick(vv[0] * h[0] + vv[1] * h[1] + vv[2] * h[2], f0);
      }, v, alpha, 128);
      const bias = withF(0), total = withF(1);
      const s = splitSum(mu, r, { geometry });
      expect(Math.abs(s.bias - bias)).toBeLessThan(1e-4);
      expect(Math.abs(s.scale - (total - bias))).toBeLessThan(1e-4);
      expect(Math.abs(s.scale * F0 + s.bias - withF(F0))).toBeLessThan(1e-4);
    }
  });

  test('VNDF Monte Carlo beats NDF Monte Carlo at equal samples (Heitz 2018)', () => {
    let ndf = 0, vndf = 0;
    for (const r of [0.2, 0.5, 0.8]) for (const mu of [0.05, 0.3, 0.8]) {
      const exact = splitSum(mu, r);
      const a = splitSumMonteCarlo(mu, r, 256, 'ndf'), b = splitSumMonteCarlo(mu, r, 256, 'vndf');
      ndf = Math.max(ndf, Math.abs(a.scale - exact.scale) + Math.abs(a.bias - exact.bias));
      vndf = Math.max(vndf, Math.abs(b.scale - exact.scale) + Math.abs(b.bias - exact.bias));
    }
    expect(vndf).toBeLessThan(ndf);
  });

  test('tables are generated at the edges: node 0 is n.v = 0 (floored) and the last node is 1', () => {
    expect(tableNdotV(15, 16)).toBe(1);
    expect(tableRoughness(15, 16)).toBe(1);
    expect(tableRoughness(0, 16)).toBe(MIN_ROUGHNESS);
    const t = splitSumTable(4, { strategy: 'quadrature' });
    const s = splitSum(1, 1);
    expect(t[(3 * 4 + 3) * 2]).toBe(s.scale);
    expect(t[(3 * 4 + 3) * 2 + 1]).toBe(s.bias);
  });
});

describe('energy table (multi-scatter compensation)', () => {
  test.each(GEOMETRY_MODELS)('%s: E_table within 1e-3 of the exact albedo for n.v >= 0.01', (geometry) => {
    const table = energyTable(geometry);
    for (const r of [0.01, 0.03, 0.1, 0.27, 0.5, 0.77, 1]) for (const mu of [0.01, 0.013, 0.03, 0.1, 0.33, 0.6, 0.95, 1]) {
      expect(Math.abs(lookupEnergy(table, mu, r) - directionalAlbedo(mu, r, { geometry }))).toBeLessThan(1e-3);
    }
  });
  test('1 - E_avg is the exact integral of the interpolated table', () => {
    const table = energyTable('smith-height-correlated');
    for (const r of [0.01, 0.2, 0.55, 1]) {
      const alpha = alphaFromRoughness(r);
      // Gauss panels between the table's nodes (where the interpolant has kinks): each panel's
      // integrand is smooth, so 32 nodes converge to ~1e-12.
      const edges = Array.from({ length: table.size }, (_, i) => energyMu(i / (table.size - 1), alpha));
      let numeric = 0;
      for (let k = 0; k + 1 < edges.length; k++) numeric += integrate1D((mu) => 2 * (1 - lookupEnergy(table, mu, r)) * mu, edges[k]!, edges[k + 1]!, 32);
      // 1e-6 relative, or 1e-10 absolute where 1 - E_avg is ~1e-6 (r = 0.01) and both sides
      // carry float64 cancellation of 1 - E with E = 1 - 1e-6.
      expect(Math.abs(lookupEnergyLost(table, r) - numeric)).toBeLessThan(Math.max(1e-10, 1e-6 * numeric));
    }
  });
});

describe('samplers: pdfs integrate to 1 and samples follow them (chi-square)', () => {
  const v = dir(0.4, 0);
  const cases: [string, (u: readonly [number, number]) => Vec3, (w: Vec3) => number][] = [
    ['uniform', sampleUniformHemisphere, () => pdfUniformHemisphere()],
    ['cosine', sampleCosineHemisphere, pdfCosineHemisphere],
    ['GGX NDF (alpha 0.3)', (u) => sampleGGX_NDF(u, 0.3), (h) => pdfGGX_NDF(h, 0.3)],
    ['GGX VNDF (alpha 0.3, v at 66 deg)', (u) => sampleGGX_VNDF(v, u, 0.3), (h) => pdfGGX_VNDF(v, h, 0.3)],
    ['GGX VNDF (alpha 0.8, v = n)', (u) => sampleGGX_VNDF([0, 0, 1], u, 0.8), (h) => pdfGGX_VNDF([0, 0, 1], h, 0.8)],
  ];
  const MU_BINS = 16, PHI_BINS = 8;
  /** pdf integrated over one (cos theta, phi) bin by 8 x 8 Gauss. */
  function binProbability(pdf: (w: Vec3) => number, i: number, j: number): number {
    return integrate1D((mu) => integrate1D((phi) => pdf(dir(mu, phi)), (2 * Math.PI * j) / PHI_BINS, (2 * Math.PI * (j + 1)) / PHI_BINS, 8), i / MU_BINS, (i + 1) / MU_BINS, 8);
  }
  test.each(cases)('%s', (_, sample, pdf) => {
    let total = 0;
    const expected: number[] = [];
    for (let i = 0; i < MU_BINS; i++) for (let j = 0; j < PHI_BINS; j++) {
      const p = binProbability(pdf, i, j);
      expected.push(p);
      total += p;
    }
    // The pdf's integral, by the same bins: 1 to the quadrature's accuracy.
    expect(Math.abs(total - 1)).toBeLessThan(1e-3);
    const n = 40000;
    const counts = new Array(MU_BINS * PHI_BINS).fill(0);
    const r = seeded(99);
    for (let k = 0; k < n; k++) {
      const w = sample([r(), r()]);
      const i = Math.min(MU_BINS - 1, Math.floor(w[2] * MU_BINS));
      let phi = Math.atan2(w[1], w[0]);
      if (phi < 0) phi += 2 * Math.PI;
      const j = Math.min(PHI_BINS - 1, Math.floor((phi / (2 * Math.PI)) * PHI_BINS));
      counts[i * PHI_BINS + j]++;
    }
    // Pearson chi-square over bins with an expected count >= 5, against the 0.999 quantile
    // (Wilson-Hilferty): a correct sampler fails 1 run in 1000, a wrong one fails by orders of magnitude.
    let chi2 = 0, dof = -1;
    expected.forEach((p, b) => {
      const e = p * n;
      if (e >= 5) { chi2 += (counts[b] - e) ** 2 / e; dof++; }
    });
    const z = 3.09;
    const critical = dof * (1 - 2 / (9 * dof) + z * Math.sqrt(2 / (9 * dof))) ** 3;
    expect(chi2).toBeLessThan(critical);
  });
  test('Hammersley: first coordinate i/n, second the base-2 radical inverse', () => {
    expect(hammersley(0, 8)).toEqual([0, 0]);
    expect(hammersley(1, 8)).toEqual([0.125, 0.5]);
    expect(hammersley(3, 8)).toEqual([0.375, 0.75]);
    expect(hammersley(6, 8)).toEqual([0.75, 0.375]);
  });
});

describe('Blinn-Phong (for the energy lesson)', () => {
  test('the unnormalised highlight reflects more than it receives at moderate roughness', () => {
    // Directional albedo of (n.h)^s at normal incidence, over l: > 1 for s < ~17, so lesson 2 can
    // show a highlight brighter than white. Computed here by quadrature, not quoted.
    const s = shininessFromRoughness(0.7);
    const albedo = albedoByHalfVectors((vv, l) => BlinnPhong(normalize3([vv[0] + l[0], vv[1] + l[1], vv[2] + l[2]])[2], s), [0, 0, 1], 0.5, 64);
    expect(albedo).toBeGreaterThan(1);
    expect(shininessFromRoughness(1)).toBe(0);
  });
});

function normalize3(a: Vec3): Vec3 {
  const l = Math.hypot(a[0], a[1], a[2]);
  return [a[0] / l, a[1] / l, a[2] / l];
}
