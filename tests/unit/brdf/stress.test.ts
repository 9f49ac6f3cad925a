/**
 * Numerical stability at the edges: the stress grid in float64 and in fp32 / fp16 emulation of
 * the shader formulations, and which D_GGX form survives half precision.
 */
import { describe, expect, test } from 'vitest';
import type { Vec3, Material } from '../../../src/brdf/index';
import { allModels, evaluateBrdf, D_GGX, alphaFromRoughness } from '../../../src/brdf/index';
import { evaluateBrdfEmulated, roundFp16, Arith, D_GGX_textbook, D_GGX_lagrange, type Precision } from '../../../src/brdf/precision';
import { N, dir } from './oracle';

const ROUGHNESS = [0, 1e-4, 0.01, 0.045, 0.089, 0.5, 1];
const COSINES = [-0.3, 0, 1e-7, 1e-4, 0.5, 1];
const PRECISIONS: Precision[] = ['fp64', 'fp32', 'fp16', 'fp16-ftz'];

interface Case {
  m: Material;
  v: Vec3;
  l: Vec3;
  belowHorizon: boolean;
  label: string;
}

function stressCases(): Case[] {
  const cases: Case[] = [];
  for (const roughness of ROUGHNESS)
    for (const metallic of [0, 1]) {
      const m: Material = { albedo: [0.9, 0.6, 0.3], metallic, roughness };
      for (const mv of COSINES)
        for (const ml of COSINES)
          for (const phi of [0, Math.PI / 2, Math.PI]) {
            cases.push({
              m,
              v: dir(mv, 0),
              l: dir(ml, phi),
              belowHorizon: mv <= 0 || ml <= 0,
              label: `r=${roughness} m=${metallic} nv=${mv} nl=${ml} phi=${phi}`,
            });
          }
      const v = dir(0.6, 0.3);
      cases.push({ m, v, l: [-v[0], -v[1], -v[2]], belowHorizon: true, label: `r=${roughness} l=-v` });
      cases.push({ m, v: N, l: N, belowHorizon: false, label: `r=${roughness} v=l=n` });
    }
  return cases;
}

function evaluate(c: Case, model: object, p: Precision) {
  return p === 'fp64' ? evaluateBrdf(c.m, N, c.v, c.l, model) : evaluateBrdfEmulated(c.m, N, c.v, c.l, model, p);
}

describe('stress grid: finite, >= 0, zero below the horizon', () => {
  const cases = stressCases();
  for (const p of PRECISIONS) {
    test.each(allModels().map((m) => [JSON.stringify(m), m] as const))(`${p} %s`, (_, model) => {
      for (const c of cases) {
        const { diffuse, specular } = evaluate(c, model, p);
        for (const x of [...diffuse, ...specular]) {
          if (!Number.isFinite(x) || x < 0) throw new Error(`${p} ${c.label}: ${x}`);
          if (c.belowHorizon && x !== 0) throw new Error(`${p} ${c.label}: ${x} below the horizon`);
        }
      }
    });
  }
});

describe('half precision', () => {
  test('roundFp16 is IEEE binary16 round-to-nearest-even', () => {
    expect(roundFp16(1)).toBe(1);
    expect(roundFp16(1 + 2 ** -11)).toBe(1); // tie -> even
    expect(roundFp16(1 + 3 * 2 ** -11)).toBe(1 + 2 ** -9);
    expect(roundFp16(65504)).toBe(65504);
    expect(roundFp16(65519)).toBe(65504);
    expect(roundFp16(65520)).toBe(Infinity);
    expect(roundFp16(2 ** -24)).toBe(2 ** -24);
    expect(roundFp16(2 ** -26)).toBe(0);
    expect(roundFp16(2 ** -20, true)).toBe(0); // flushed subnormal
    expect(roundFp16(-0.1)).toBe(-roundFp16(0.1));
  });

  test('the textbook D_GGX fails in fp16 near the peak; the |n x h|^2 form does not', () => {
    // r = 0.15, h one degree off n. fp16 rounds n.h = cos(1 deg) = 0.99985 to 1, so
    // 1 - (n.h)^2 vanishes and the textbook form (Walter et al. 2007, eq. 33) returns its peak
    // 1 / (pi a^2), (cos^2 + sin^2 / a^2)^2 = 2.6 times the true D: the bar for "fails" is +100%.
    // |n x h|^2 comes from the components and keeps sin^2 = 3e-4. Bar for "survives": within 1%
    // (about ten roundings of 2^-11 each, IEEE 754 binary16's unit roundoff).
    const alpha = alphaFromRoughness(0.15);
    const t = (1 * Math.PI) / 180;
    const h: Vec3 = [Math.sin(t), 0, Math.cos(t)];
    const exact = D_GGX(h[2], h[0] * h[0], alpha);
    const A = new Arith('fp16');
    const hh = A.vec(h);
    const nxh = A.cross(A.vec(N), hh);
    const textbook = D_GGX_textbook(A, A.dot(A.vec(N), hh), alpha);
    const lagrange = D_GGX_lagrange(A, A.dot(A.vec(N), hh), A.dot(nxh, nxh), A.c(alpha));
    expect(textbook / exact - 1).toBeGreaterThan(1); // more than +100%
    expect(Math.abs(lagrange / exact - 1)).toBeLessThan(0.01);
  });

  test('fp32 emulation tracks float64 to the GPU parity bar (RELATIVE_TOLERANCE, tests/gpu/compare.ts) where the BRDF is not tiny', () => {
    // fp32 rounds to 6e-8 relative; near grazing, 1 - v.h and 1 - F amplify the cosines'
    // rounding (measured worst 1.3e-4). The shaders are held to 1e-3, so the formulation must be.
    const r = (() => {
      let s = 5;
      return () => {
        s = (s * 16807) % 2147483647; // Park and Miller 1988, the minimal standard generator
        return s / 2147483647;
      };
    })();
    for (let i = 0; i < 2000; i++) {
      const m: Material = { albedo: [r(), r(), r()], metallic: r(), roughness: 0.05 + 0.95 * r() };
      const v = dir(0.02 + 0.98 * r(), 0),
        l = dir(0.02 + 0.98 * r(), 2 * Math.PI * r());
      const a = evaluateBrdf(m, N, v, l),
        b = evaluateBrdfEmulated(m, N, v, l, undefined, 'fp32');
      for (let c = 0; c < 3; c++) {
        if (a.specular[c]! > 1e-6) expect(Math.abs(b.specular[c]! / a.specular[c]! - 1)).toBeLessThan(1e-3);
        if (a.diffuse[c]! > 1e-6) expect(Math.abs(b.diffuse[c]! / a.diffuse[c]! - 1)).toBeLessThan(1e-3);
      }
    }
  });
});
