/**
 * The reference BRDF against exact values: closed forms, an independent path tracer's GGX, the
 * exact Fresnel equations, high-precision split-sum integrals, samplers, tables.
 */
import { describe, expect, test } from 'vitest';
import type { Vec3 } from '../../../src/brdf/index';
import {
  GEOMETRY_MODELS,
  evaluateBrdf,
  F_Dielectric,
  F_Schlick,
  splitSum,
  splitSumMonteCarlo,
  alphaFromRoughness,
  Lambda_GGX,
  energyTable,
  lookupEnergy,
  lookupEnergyLost,
  directionalAlbedo,
  specularF0,
  sampleUniformHemisphere,
  pdfUniformHemisphere,
  sampleCosineHemisphere,
  pdfCosineHemisphere,
  sampleGGX_NDF,
  pdfGGX_NDF,
  sampleGGX_VNDF,
  pdfGGX_VNDF,
  hammersley,
  splitSumTable,
  tableNdotV,
  tableRoughness,
  MIN_ROUGHNESS,
  shininessFromRoughness,
  BlinnPhong,
  energyMu,
  splitSumClipped,
  dominantDirectionMix,
  dfgLookup,
} from '../../../src/brdf/index';
import { visibleRayEnd } from '../../../src/brdf/integrate/splitSum';
import { SPLIT_SUM_HORIZON_STEPS } from '../../../src/brdf/constants';
import { N, WHITE_METAL, dir, integrateCC, pathTracerGGX, randomUpper, relErr, seeded, albedoByHalfVectors } from './oracle';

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
      const v = randomUpper(rand, 1e-3),
        l = randomUpper(rand, 1e-3);
      const h = normalize3([v[0] + l[0], v[1] + l[1], v[2] + l[2]]);
      const f = evaluateBrdf({ ...WHITE_METAL, roughness: r }, N, v, l, { geometry }).specular[0];
      const expected = (textbookD(h[2], alpha) * closedG[geometry]!(v[2], l[2], alpha)) / (4 * v[2] * l[2]);
      expect(relErr(f, expected)).toBeLessThan(1e-7);
    }
  });

  test('smith-separable matches an independent path tracer GGX to 1e-5 relative, grazing included', () => {
    for (let i = 0; i < 5000; i++) {
      const r = Math.max(0.01, rand());
      const v = randomUpper(rand, 1e-5),
        l = randomUpper(rand, 1e-5);
      const f = evaluateBrdf({ ...WHITE_METAL, roughness: r }, N, v, l, { geometry: 'smith-separable' }).specular[0];
      expect(relErr(f, pathTracerGGX(v, l, alphaFromRoughness(r)))).toBeLessThan(1e-5);
    }
  });

  test('Lambda from cosines equals Lambda from tan^2 (Heitz 2014 eq. 72)', () => {
    for (let i = 0; i < 1000; i++) {
      const mu = 1e-4 + rand() * (1 - 1e-4),
        a = alphaFromRoughness(rand());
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
  test('exact: F_Dielectric(1, 1.5) = 0.04, grazing = 1', () => {
    expect(F_Dielectric(1, 1.5)).toBeCloseTo(0.04, 15);
    expect(F_Dielectric(0, 1.5)).toBe(1);
  });
  test('exact Fresnel within 1e-6 of the angle form of the Fresnel equations (Born and Wolf 1.5.2)', () => {
    // R_s = (sin(ti - tt) / sin(ti + tt))^2, R_p = (tan(ti - tt) / tan(ti + tt))^2, averaged.
    for (const eta of [1.33, 1.5, 2.4, 0.67])
      for (let i = 1; i < 200; i++) {
        const ti = (i / 200) * (Math.PI / 2);
        const st = Math.sin(ti) / eta;
        const expected =
          st >= 1
            ? 1
            : (() => {
                const tt = Math.asin(st);
                const rs = (Math.sin(ti - tt) / Math.sin(ti + tt)) ** 2;
                const rp = (Math.tan(ti - tt) / Math.tan(ti + tt)) ** 2;
                return (rs + rp) / 2;
              })();
        expect(Math.abs(F_Dielectric(Math.cos(ti), eta) - expected)).toBeLessThan(1e-6);
      }
  });
  test('Schlick vs exact for eta = 1.5: within the known bound (about +0.036 near 85 deg)', () => {
    let worst = 0,
      at = 0;
    for (let i = 0; i <= 9000; i++) {
      const t = (i / 9000) * (Math.PI / 2);
      const d = F_Schlick(Math.cos(t), 0.04) - F_Dielectric(Math.cos(t), 1.5);
      if (Math.abs(d) > Math.abs(worst)) {
        worst = d;
        at = (t * 180) / Math.PI;
      }
    }
    expect(worst).toBeGreaterThan(0.03);
    expect(worst).toBeLessThan(0.04);
    expect(at).toBeGreaterThan(80);
    expect(at).toBeLessThan(89);
  });
});

describe('split-sum against high-precision integration', () => {
  test.each(GEOMETRY_MODELS)('%s: within 1e-4 of a brute-force integral of the BRDF', (geometry) => {
    // The brute-force integrator (albedoByHalfVectors, tests/unit/brdf/oracle.ts: half vectors, the
    // horizon in closed form, 128 phi x clustered Clenshaw-Curtis) agrees with src's
    // directionalReflectance at 4x its resolution to ~1e-8 on these points, so 1e-4 tests
    // splitSum, not the integrator.
    for (const r of [0.01, 0.1, 0.4, 1])
      for (const mu of [0.01, 0.1, 0.5, 1]) {
        const alpha = alphaFromRoughness(r);
        const v = dir(mu, 0);
        const F0 = 0.5; // scale + bias recovered from two F0 values: F0 = 1 and F0 = 0
        const withF = (f0: number) =>
          albedoByHalfVectors(
            (vv, l) => {
              const h = normalize3([vv[0] + l[0], vv[1] + l[1], vv[2] + l[2]]);
              const white = evaluateBrdf({ ...WHITE_METAL, roughness: r }, N, vv, l, { geometry }).specular[0];
              return white * F_Schlick(vv[0] * h[0] + vv[1] * h[1] + vv[2] * h[2], f0);
            },
            v,
            alpha,
            128,
          );
        const bias = withF(0),
          total = withF(1);
        const s = splitSum(mu, r, { geometry });
        expect(Math.abs(s.bias - bias)).toBeLessThan(1e-4);
        expect(Math.abs(s.scale - (total - bias))).toBeLessThan(1e-4);
        expect(Math.abs(s.scale * F0 + s.bias - withF(F0))).toBeLessThan(1e-4);
      }
  });

  test('VNDF Monte Carlo beats NDF Monte Carlo at equal samples (Heitz 2018)', () => {
    let ndf = 0,
      vndf = 0;
    for (const r of [0.2, 0.5, 0.8])
      for (const mu of [0.05, 0.3, 0.8]) {
        const exact = splitSum(mu, r);
        const a = splitSumMonteCarlo(mu, r, 256, 'ndf'),
          b = splitSumMonteCarlo(mu, r, 256, 'vndf');
        ndf = Math.max(ndf, Math.abs(a.scale - exact.scale) + Math.abs(a.bias - exact.bias));
        vndf = Math.max(vndf, Math.abs(b.scale - exact.scale) + Math.abs(b.bias - exact.bias));
      }
    expect(vndf).toBeLessThan(ndf);
  });

  // The clipped rule's premise: along a ray u2 = const of the visible-normal disk, n.l > 0 on one
  // interval [0, u1max). Checked on 24 rays x 200 points at n.v and roughness across the table
  // (grazing and mirror-like included), for the sampler the rule uses.
  test('each ray of the VNDF disk reflects v above the horizon on one interval starting at u1 = 0', () => {
    const nl = (v: Vec3, u1: number, u2: number, alpha: number) => {
      const h = sampleGGX_VNDF(v, [u1, u2], alpha);
      return 2 * (v[0] * h[0] + v[2] * h[2]) * h[2] - v[2];
    };
    let rays = 0;
    for (const mu of [1e-4, 0.01, 0.1, 0.3, 0.5, 0.8, 0.97, 1])
      for (const r of [0.01, 0.05, 0.2, 0.5, 0.8, 1]) {
        const v: Vec3 = [Math.sqrt(1 - mu * mu), 0, mu];
        const alpha = alphaFromRoughness(r);
        for (let j = 0; j < 24; j++) {
          const u2 = (j + 0.5) / 24;
          expect(nl(v, 0, u2, alpha)).toBeGreaterThan(0);
          let crossings = 0;
          for (let k = 1; k <= 200; k++) if (nl(v, (k - 1) / 200, u2, alpha) > 0 !== nl(v, k / 200, u2, alpha) > 0) crossings++;
          expect(crossings, `n.v ${mu}, r ${r}, u2 ${u2}`).toBeLessThanOrEqual(1);
          const end = visibleRayEnd(v, u2, alpha);
          // Bisection: the end is within one step (2^-SPLIT_SUM_HORIZON_STEPS) of the crossing.
          if (end < 1) expect(nl(v, Math.max(0, end - 2 ** -SPLIT_SUM_HORIZON_STEPS), u2, alpha)).toBeGreaterThan(0);
          if (end < 1) expect(nl(v, Math.min(1, end + 2 ** -SPLIT_SUM_HORIZON_STEPS), u2, alpha)).toBeLessThanOrEqual(0);
          rays++;
        }
      }
    expect(rays).toBe(8 * 6 * 24);
  });

  // The bar for the LUT generator (MAX_ERROR at MAX_ERROR_AT in tests/gpu/lut.spec.ts, which
  // holds the GPU twin to it on the 32^2 table), in float64: 2e-3 at 256 evaluations, better at
  // more. On a 12 x 12 grid of (n.v, roughness) from grazing to 1.
  test.each(GEOMETRY_MODELS)('%s: the clipped VNDF product rule is within 2e-3 of the quadrature at 256 points, and converges', (geometry) => {
    const worst = (samples: number) => {
      let max = 0;
      for (let i = 0; i < 12; i++)
        for (let j = 0; j < 12; j++) {
          const mu = tableNdotV(i, 12),
            r = tableRoughness(j, 12);
          const exact = splitSum(mu, r, { geometry });
          const c = splitSumClipped(mu, r, samples, { geometry });
          max = Math.max(max, Math.abs(c.scale - exact.scale), Math.abs(c.bias - exact.bias));
        }
      return max;
    };
    const [e64, e256, e1024] = [worst(64), worst(256), worst(1024)];
    expect(e256).toBeLessThanOrEqual(2e-3);
    expect(e1024).toBeLessThan(e256);
    expect(e256).toBeLessThan(e64);
    // ... and beats Hammersley VNDF at the same cost.
    let hammersleyWorst = 0;
    for (let i = 0; i < 12; i++)
      for (let j = 0; j < 12; j++) {
        const mu = tableNdotV(i, 12),
          r = tableRoughness(j, 12);
        const exact = splitSum(mu, r, { geometry });
        const m = splitSumMonteCarlo(mu, r, 256, 'vndf', { geometry });
        hammersleyWorst = Math.max(hammersleyWorst, Math.abs(m.scale - exact.scale), Math.abs(m.bias - exact.bias));
      }
    expect(e256).toBeLessThan(hammersleyWorst);
  });

  // The fitted dominant direction, judged independently of the sampled correlation it maximises:
  // the L2 distance between the normalised true lobe w = f (n.l) (F = 1) and the prefilter's
  // head-on kernel K_d ~ D(h) (d.l)+ around d = normalize(mix(R, n, t)), by a midpoint rule on a
  // 0.75-degree grid of the whole sphere (both lobes are >= 5 degrees wide for r >= 0.3).
  test("the fitted dominant direction is the L2-closest kernel direction, and beats Filament's alpha^2", () => {
    const NT = 240,
      NP = 480;
    const grid: [number, number, number, number][] = [];
    for (let i = 0; i < NT; i++)
      for (let j = 0; j < NP; j++) {
        const th = ((i + 0.5) / NT) * Math.PI,
          ph = ((j + 0.5) / NP) * 2 * Math.PI;
        grid.push([Math.sin(th) * Math.cos(ph), Math.sin(th) * Math.sin(ph), Math.cos(th), Math.sin(th) * (Math.PI / NT) * ((2 * Math.PI) / NP)]);
      }
    const normalised = (f: (l: Vec3) => number) => {
      const values = grid.map(([x, y, z]) => f([x, y, z]));
      const total = values.reduce((acc, x, k) => acc + x * grid[k]![3], 0);
      return values.map((x) => x / total);
    };
    const distance = (a: number[], b: number[]) => Math.sqrt(a.reduce((acc, x, k) => acc + (x - b[k]!) ** 2 * grid[k]![3], 0));
    for (const [mu, r] of [
      [0.05, 0.6],
      [0.2, 0.45],
      [0.4, 0.8],
      [0.1, 0.3],
    ] as const) {
      const alpha = alphaFromRoughness(r);
      const v: Vec3 = [Math.sqrt(1 - mu * mu), 0, mu];
      const w = normalised((l) => (l[2] > 0 ? evaluateBrdf({ ...WHITE_METAL, roughness: r }, N, v, l).specular[0]! * l[2] : 0));
      const at = (t: number) => {
        const m: Vec3 = [-v[0] * (1 - t), 0, mu * (1 - t) + t];
        const len = Math.hypot(m[0], m[2]);
        const d: Vec3 = [m[0] / len, 0, m[2] / len];
        return distance(
          w,
          normalised((l) => {
            const dl = d[0] * l[0] + d[2] * l[2];
            const sin2 = ((d[0] - l[0]) ** 2 + l[1] ** 2 + (d[2] - l[2]) ** 2) / 4;
            return dl > 0 ? textbookD(Math.sqrt(1 - sin2), alpha) * dl : 0;
          }),
        );
      };
      const fit = dominantDirectionMix(mu, r);
      const scan = Array.from({ length: 21 }, (_, k) => at(k / 20));
      const eFit = at(fit);
      // Within 1% of the best of 21 values of t (the fit's C is estimated with 64 points).
      expect(eFit, `n.v ${mu}, r ${r}, t ${fit}`).toBeLessThanOrEqual(1.01 * Math.min(...scan));
      expect(eFit).toBeLessThan(at(alpha * alpha)); // Filament / three.js
      expect(eFit).toBeLessThan(scan[0]!); // the mirror direction R
    }
  });

  test('the dominant-direction mix: in [0, 1], ~0 for a mirror, growing as the view grazes', () => {
    for (const mu of [1e-4, 0.1, 0.5, 1]) expect(dominantDirectionMix(mu, 0.01)).toBeLessThan(0.01);
    for (const r of [0.3, 0.45, 0.6]) {
      const ts = [0.9, 0.7, 0.4, 0.2, 0.05].map((mu) => dominantDirectionMix(mu, r));
      for (let k = 1; k < ts.length; k++) expect(ts[k]!, `r ${r}`).toBeGreaterThan(ts[k - 1]!);
    }
    for (const mu of [1e-4, 0.3, 0.7, 1])
      for (const r of [0.2, 0.5, 0.8, 1]) {
        const t = dominantDirectionMix(mu, r);
        expect(t).toBeGreaterThanOrEqual(0);
        expect(t).toBeLessThanOrEqual(1);
      }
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

  test('dfgLookup reads the nodes at the nodes (edges included) and interpolates bilinearly between them', () => {
    const t = splitSumTable(4, { strategy: 'quadrature' });
    const node = (i: number, j: number) => [t[(j * 4 + i) * 2]!, t[(j * 4 + i) * 2 + 1]!];
    expect(dfgLookup(t, 4, 1, 1)).toEqual(node(3, 3));
    expect(dfgLookup(t, 4, 0, 0)).toEqual(node(0, 0));
    expect(dfgLookup(t, 4, -1, 2)).toEqual(node(0, 3)); // clamped to the edges
    expect(dfgLookup(t, 4, 1 / 3, 2 / 3)).toEqual(node(1, 2));
    // Halfway between four nodes: their mean (a bilinear filter's weights 1/4 each).
    const mid = dfgLookup(t, 4, 0.5, 0.5);
    for (let c = 0; c < 2; c++) {
      const mean = (node(1, 1)[c]! + node(2, 1)[c]! + node(1, 2)[c]! + node(2, 2)[c]!) / 4;
      expect(Math.abs(mid[c]! - mean)).toBeLessThan(1e-15);
    }
  });
});

describe('energy table (multi-scatter compensation)', () => {
  test.each(GEOMETRY_MODELS)('%s: E_table within 1e-3 of the exact albedo for n.v >= 0.01', (geometry) => {
    const table = energyTable(geometry);
    for (const r of [0.01, 0.03, 0.1, 0.27, 0.5, 0.77, 1])
      for (const mu of [0.01, 0.013, 0.03, 0.1, 0.33, 0.6, 0.95, 1]) {
        expect(Math.abs(lookupEnergy(table, mu, r) - directionalAlbedo(mu, r, { geometry }))).toBeLessThan(1e-3);
      }
  });
  test('1 - E_avg is the exact integral of the interpolated table', () => {
    const table = energyTable('smith-height-correlated');
    for (const r of [0.01, 0.2, 0.55, 1]) {
      const alpha = alphaFromRoughness(r);
      // Clenshaw-Curtis panels between the table's nodes (where the interpolant has kinks): each
      // panel's integrand is smooth, so 33 points converge to ~1e-12.
      const edges = Array.from({ length: table.size }, (_, i) => energyMu(i / (table.size - 1), alpha));
      let numeric = 0;
      for (let k = 0; k + 1 < edges.length; k++) numeric += integrateCC((mu) => 2 * (1 - lookupEnergy(table, mu, r)) * mu, edges[k]!, edges[k + 1]!);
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
  const MU_BINS = 16,
    PHI_BINS = 8;
  /** pdf integrated over one (cos theta, phi) bin by 9 x 9 Clenshaw-Curtis. */
  function binProbability(pdf: (w: Vec3) => number, i: number, j: number): number {
    return integrateCC(
      (mu) => integrateCC((phi) => pdf(dir(mu, phi)), (2 * Math.PI * j) / PHI_BINS, (2 * Math.PI * (j + 1)) / PHI_BINS, 8),
      i / MU_BINS,
      (i + 1) / MU_BINS,
      8,
    );
  }
  test.each(cases)('%s', (_, sample, pdf) => {
    let total = 0;
    const expected: number[] = [];
    for (let i = 0; i < MU_BINS; i++)
      for (let j = 0; j < PHI_BINS; j++) {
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
    let chi2 = 0,
      dof = -1;
    expected.forEach((p, b) => {
      const e = p * n;
      if (e >= 5) {
        chi2 += (counts[b] - e) ** 2 / e;
        dof++;
      }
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
    const albedo = albedoByHalfVectors(
      (vv, l) => {
        const h = normalize3([vv[0] + l[0], vv[1] + l[1], vv[2] + l[2]]);
        return BlinnPhong(h[2], h[0] * h[0] + h[1] * h[1], s);
      },
      [0, 0, 1],
      0.5,
      64,
    );
    expect(albedo).toBeGreaterThan(1);
    expect(shininessFromRoughness(1)).toBe(0);
  });
});

function normalize3(a: Vec3): Vec3 {
  const l = Math.hypot(a[0], a[1], a[2]);
  return [a[0] / l, a[1] / l, a[2] / l];
}
