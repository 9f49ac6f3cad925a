/**
 * The checks' quadrature rules (src/gl/playground/check-quadrature.ts) against exact values:
 * a GGX D integrates to 1 (projected area), Smith's G1 with it to 1 (weak white furnace), a
 * Lambertian 1/pi to 1, and the reference's specular lobe with F = 1 to the TS splitSum (an
 * independent quadrature, accurate to ~1e-9). These measured errors are the bound the checks'
 * tolerances state (ALBEDO_QUADRATURE_ERROR_BOUND).
 */
import { describe, expect, test } from 'vitest';
import { D_GGX, G1_Smith, alphaFromRoughness, evaluateBrdf, splitSum, INV_PI } from '../../../src/brdf/index';
import {
  albedoRule,
  ndfNormalisationWeights,
  ndfRule,
  ALBEDO_QUADRATURE_ERROR_BOUND,
  NDF_QUADRATURE_ERROR_BOUND,
  sinSquared,
  viewDirection,
  weakFurnaceRule,
  weightedSum,
} from '../../../src/gl/playground/check-quadrature';

const ROUGHNESS = [0.1, 0.2, 0.35, 0.5, 0.75, 1];
const NDOTV = [0.1, 0.2, 0.4, 0.6, 0.8, 1];
const N = [0, 0, 1] as const;

describe('NDF rules', () => {
  test.each(ROUGHNESS)('GGX at roughness %f integrates to 1 within the NDF bound', (r) => {
    const alpha = alphaFromRoughness(r);
    const rule = ndfRule();
    const d = rule.map(({ x }) => D_GGX(x, sinSquared(x), alpha));
    expect(Math.abs(weightedSum(d, ndfNormalisationWeights(rule)) - 1)).toBeLessThan(NDF_QUADRATURE_ERROR_BOUND);
  });

  test('a D off by pi integrates to pi (the rule measures, it does not assume)', () => {
    const alpha = alphaFromRoughness(0.5);
    const rule = ndfRule();
    const d = rule.map(({ x }) => Math.PI * D_GGX(x, sinSquared(x), alpha));
    expect(weightedSum(d, ndfNormalisationWeights(rule))).toBeCloseTo(Math.PI, 8);
  });

  test.each(NDOTV)('weak white furnace of GGX with Smith G1 is 1 within the NDF bound at n.v = %f', (mu) => {
    for (const r of ROUGHNESS) {
      const alpha = alphaFromRoughness(r);
      const { rule, weights } = weakFurnaceRule(mu);
      const d = rule.map(({ x }) => D_GGX(x, sinSquared(x), alpha));
      const furnace = (weightedSum(d, weights) * G1_Smith(mu, alpha)) / mu;
      expect(Math.abs(furnace - 1), `roughness ${r}`).toBeLessThan(NDF_QUADRATURE_ERROR_BOUND);
    }
  });
});

describe('albedo rule', () => {
  test('the rule is small enough for one GPU batch (n.v 0.1, roughness 0.2: under 8192 nodes)', () => {
    expect(albedoRule(0.1, alphaFromRoughness(0.2)).length).toBeLessThan(8192);
  });

  test.each(NDOTV)('Lambertian 1/pi integrates to 1 at n.v = %f', (mu) => {
    for (const r of ROUGHNESS) {
      const rule = albedoRule(mu, alphaFromRoughness(r));
      const sum = rule.reduce((s, { w }) => s + w * INV_PI, 0);
      expect(Math.abs(sum - 1)).toBeLessThan(ALBEDO_QUADRATURE_ERROR_BOUND);
    }
  });

  test.each(NDOTV)('specular lobe with F = 1 matches splitSum at n.v = %f', (mu) => {
    const v = viewDirection(mu);
    let worst = 0;
    for (const r of ROUGHNESS.filter((x) => x >= 0.2)) {
      const rule = albedoRule(mu, alphaFromRoughness(r));
      const white = { albedo: [1, 1, 1] as [number, number, number], metallic: 1, roughness: r };
      const sum = rule.reduce((s, { l, w }) => s + w * evaluateBrdf(white, [...N], v, l).specular[0], 0);
      const ref = splitSum(mu, r);
      worst = Math.max(worst, Math.abs(sum - (ref.scale + ref.bias)));
    }
    expect(worst).toBeLessThan(ALBEDO_QUADRATURE_ERROR_BOUND);
  });
});
