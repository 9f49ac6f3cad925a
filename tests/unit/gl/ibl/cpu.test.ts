/**
 * The CPU half of the IBL pipeline against exact answers: the equirect's texel solid angles and
 * sampling tables, nine-coefficient SH irradiance (Ramamoorthi and Hanrahan 2001), the diffuse
 * Fresnel table, the analytic environments, and the roughness <-> mip mapping.
 */
import { describe, expect, it } from 'vitest';
import { mulberry32, type Vec3 } from '../../../../src/brdf/index';
import { PREFILTER_LEVELS, levelRoughness, prefilterSamplesAt, roughnessToLod, PREFILTER_MAX_SAMPLES } from '../../../../src/gl/ibl/constants';
import { diffuseFresnel, diffuseFresnelTable, lookupDiffuseFresnel } from '../../../../src/gl/ibl/diffuseFresnel';
import { BRIGHT_TEXEL, SUN, brightTexelDirection, furnaceImage, loadEnvironment, singleTexelImage, sunSkyImage } from '../../../../src/gl/ibl/environments';
import {
  buildSamplingTables,
  equirectDirection,
  equirectUv,
  luminance,
  radianceAt,
  radiantSum,
  texelSolidAngle,
  type EquirectImage,
} from '../../../../src/gl/ibl/equirect';
import { irradianceCoefficients, projectSH9, shIrradiance } from '../../../../src/gl/ibl/sh9';
import { directionFromAngles } from '../../../../src/gl/material/view';

const W = 512;
const H = 256;

function image(f: (d: Vec3) => number): EquirectImage {
  const data = new Float32Array(W * H * 4);
  for (let j = 0; j < H; j++)
    for (let i = 0; i < W; i++) {
      const v = f(equirectDirection((i + 0.5) / W, (j + 0.5) / H));
      data.set([v, v, v, 1], 4 * (j * W + i));
    }
  return { width: W, height: H, data };
}

describe('equirect', () => {
  it('texel solid angles sum to 4 pi (each row a band of latitude)', () => {
    let sum = 0;
    for (let j = 0; j < H; j++) sum += W * texelSolidAngle(j, W, H);
    // Telescoping sum of sines: exact up to float64 rounding.
    expect(sum).toBeCloseTo(4 * Math.PI, 12);
  });

  it('equirectUv inverts equirectDirection (three.js layout: v = 0 at the bottom)', () => {
    for (const [u, v] of [
      [0.1, 0.2],
      [0.5, 0.5],
      [0.9, 0.77],
      [0.25, 0.01],
    ] as const) {
      const [u2, v2] = equirectUv(equirectDirection(u, v));
      expect(u2).toBeCloseTo(u, 12);
      expect(v2).toBeCloseTo(v, 12);
    }
    expect(equirectDirection(0.5, 1)[1]).toBeCloseTo(1, 12); // top row is up
  });

  it('the sampling tables are CDFs ending at 1 and normalise luminance x solid angle', () => {
    const img = sunSkyImage();
    const t = buildSamplingTables(img);
    for (let j = 1; j < H; j++) expect(t.marginal[j]!).toBeGreaterThanOrEqual(t.marginal[j - 1]!);
    expect(t.marginal[H - 1]).toBe(1);
    for (let j = 0; j < H; j++) expect(t.conditional[j * W + W - 1]).toBe(1);
    const [r, g, b] = radiantSum(img);
    // Z is the radiant sum's luminance (luminance is linear).
    expect(t.norm).toBeCloseTo(luminance(r, g, b), 6);
    expect(buildSamplingTables(furnaceImage()).norm).toBeCloseTo(4 * Math.PI, 5);
  });
});

describe('SH9 irradiance (Ramamoorthi and Hanrahan 2001)', () => {
  it('a uniform environment of radiance 1 gives E = pi in every direction', () => {
    const E = irradianceCoefficients(projectSH9(furnaceImage()));
    for (const n of [
      [0, 0, 1],
      [0, 1, 0],
      [1, 0, 0],
      [0.6, -0.8, 0],
    ] as Vec3[]) {
      // Band 0 is A0 L00 Y00 = pi exactly (the solid angles sum to 4 pi); band 2's z^2 terms
      // vanish only up to the midpoint rule over 0.7-degree texels, O(h^2): measured 4e-6.
      expect(Math.abs(shIrradiance(E, n)[0] - Math.PI) / Math.PI).toBeLessThan(1e-4);
    }
  });

  it('is exact for radiance linear in the direction: E(n) = pi + (2 pi / 3) c (n.d)', () => {
    const d: Vec3 = [0.48, 0.6, 0.64];
    const c = 0.7;
    const E = irradianceCoefficients(projectSH9(image((w) => 1 + c * (w[0] * d[0] + w[1] * d[1] + w[2] * d[2]))));
    for (const n of [
      [0, 0, 1],
      [0, 1, 0],
      [0.48, 0.6, 0.64],
      [-1, 0, 0],
    ] as Vec3[]) {
      const exact = Math.PI + ((2 * Math.PI) / 3) * c * (n[0] * d[0] + n[1] * d[1] + n[2] * d[2]);
      // A linear radiance lives in bands 0 and 1, which nine coefficients hold exactly; what is
      // left is the midpoint rule over 0.7-degree texels, O(h^2) ~ 2e-4 relative.
      expect(Math.abs(shIrradiance(E, n)[0] - exact) / exact).toBeLessThan(1e-3);
    }
  });

  it('truncates a directional light exactly as the band sums say: 17/16 facing it, 1/16 facing away', () => {
    // A light of irradiance E from l has L_lm = E Y_lm(l), so nine coefficients give
    // E sum_l A_l (2 l + 1) / (4 pi) P_l(n.l) = E (1/4 + P_1 / 2 + 5 P_2 / 16) (addition theorem):
    // 17/16 E at n = l, 1/16 E at n = -l, 3/32 E at right angles, where the truth is E, 0, 0.
    const E = irradianceCoefficients(projectSH9(singleTexelImage()));
    const l = brightTexelDirection();
    const k = BRIGHT_TEXEL.irradiance;
    const h = Math.hypot(l[0], l[1]);
    const perpendicular: Vec3 = [l[1] / h, -l[0] / h, 0];
    // The one texel is evaluated at its centre, as l is: only float32 storage of L is left.
    expect(shIrradiance(E, l)[0] / k).toBeCloseTo(17 / 16, 6);
    expect(shIrradiance(E, [-l[0], -l[1], -l[2]])[0] / k).toBeCloseTo(1 / 16, 6);
    expect(shIrradiance(E, perpendicular)[0] / k).toBeCloseTo(3 / 32, 6);
  });
});

describe('diffuse Fresnel c(mu) = (1/pi) integral (1 - v.h)^5 (n.l) dl', () => {
  it('matches an independent Monte Carlo estimate (seeded) at several n.v', () => {
    const rand = mulberry32(20240611);
    for (const mu of [0.05, 0.3, 0.7, 1]) {
      const sinV = Math.sqrt(1 - mu * mu);
      let sum = 0;
      const N = 200_000;
      for (let k = 0; k < N; k++) {
        // Cosine-distributed l (pdf cos / pi): the estimator of c is the mean of Fc.
        const r = Math.sqrt(rand());
        const phi = 2 * Math.PI * rand();
        const l: Vec3 = [r * Math.cos(phi), r * Math.sin(phi), Math.sqrt(Math.max(0, 1 - r * r))];
        const VdotH = Math.sqrt(Math.max(0, (1 + sinV * l[0] + mu * l[2]) / 2));
        sum += (1 - VdotH) ** 5;
      }
      const mc = sum / N;
      // Fc <= 1 with a variance below 0.01 here, so 200 000 samples give a standard error under
      // 2.3e-4; 1e-3 is over four of them.
      expect(Math.abs(diffuseFresnel(mu) - mc)).toBeLessThan(1e-3);
    }
  });

  it('falls from grazing to normal incidence, and the table interpolates its own nodes', () => {
    const t = diffuseFresnelTable();
    for (let i = 1; i < t.length; i++) expect(t[i]!).toBeLessThan(t[i - 1]!);
    expect(lookupDiffuseFresnel(0.5)).toBeCloseTo(diffuseFresnel(0.5), 4);
    expect(lookupDiffuseFresnel(1)).toBe(t[t.length - 1]);
  });
});

describe('the EXR environments', () => {
  for (const id of ['studio', 'sky', 'night'] as const)
    it(`${id}.exr decodes to a 512 x 256 map of finite, non-negative radiance`, async () => {
      const img = await loadEnvironment(id);
      expect([img.width, img.height]).toEqual([512, 256]);
      let max = 0;
      let bad = 0;
      for (let i = 0; i < img.data.length; i++) {
        const v = img.data[i]!;
        if (!(Number.isFinite(v) && v >= 0)) bad++;
        max = Math.max(max, v);
      }
      expect(bad).toBe(0);
      // A photograph of real light: far brighter than display white somewhere.
      expect(max).toBeGreaterThan(10);
    });
});

describe('analytic environments', () => {
  it('the furnace holds 4 pi of radiance; the single texel exactly its irradiance', () => {
    expect(radiantSum(furnaceImage())[1]).toBeCloseTo(4 * Math.PI, 5);
    // L is set to E / Omega of its texel: the float32 texel rounds to ~1e-7 relative.
    expect(radiantSum(singleTexelImage())[0]).toBeCloseTo(BRIGHT_TEXEL.irradiance, 4);
  });

  it('the sun of sun-sky is where it is said to be', () => {
    const img = sunSkyImage();
    expect(radianceAt(img, directionFromAngles(SUN.azimuthDeg, SUN.elevationDeg))).toEqual(SUN.radiance.map(Math.fround));
    expect(radianceAt(img, directionFromAngles(SUN.azimuthDeg + 10, SUN.elevationDeg))[0]).toBeLessThan(2);
  });
});

describe('the prefiltered chain', () => {
  it('roughnessToLod inverts levelRoughness at every mip (lod = L r (2 - r))', () => {
    for (let m = 0; m < PREFILTER_LEVELS; m++) expect(roughnessToLod(levelRoughness(m))).toBeCloseTo(m, 12);
    expect(levelRoughness(0)).toBe(0);
    expect(levelRoughness(PREFILTER_LEVELS - 1)).toBe(1);
  });

  it('gives each rougher mip more samples, so each mip costs about the same', () => {
    expect(prefilterSamplesAt(0, 128)).toBe(1);
    expect(prefilterSamplesAt(1, 128)).toBe(128);
    expect(prefilterSamplesAt(2, 128)).toBe(512);
    expect(prefilterSamplesAt(5, 128)).toBe(PREFILTER_MAX_SAMPLES);
  });
});
