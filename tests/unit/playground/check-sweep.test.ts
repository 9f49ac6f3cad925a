/**
 * A failed reference check shows where (src/gl/playground/check-sweep.ts): its plot runs the
 * reader's value against the reference's along the swept argument, through the worst input;
 * a passed one carries no such plot.
 */
import { describe, expect, test } from 'vitest';
import type { Vec3 } from '../../../src/brdf/index';
import { F_Schlick } from '../../../src/brdf/index';
import { referenceEvaluator } from '../../../src/gl/playground/check-inputs';
import { runChecksWith } from '../../../src/gl/playground/checks';

describe('the plot of a failed reference check', () => {
  test('a Schlick F with the power 4 instead of 5: yours against the reference over v.h, ringed where it is worst', async () => {
    const power4 = referenceEvaluator({ terms: (x, ref) => ({ ...ref, F_Schlick: x.F0 + (x.F90 - x.F0) * (1 - x.VdotH) ** 4 }) });
    const [r] = await runChecksWith(power4, [{ kind: 'reference', target: 'F_Schlick' }]);
    expect(r!.passed).toBe(false);
    const plot = r!.plot!;
    expect(plot.xLabel).toBe('v.h');
    expect(plot.markX).toBe(r!.where!.VdotH);
    // The reference curve is Schlick's own F at the worst input's F0 and F90, the reader's is the power-4 one.
    const { F0, F90 } = r!.where as { F0: number; F90: number };
    plot.x.forEach((VdotH, i) => {
      expect(plot.reference![i]).toBeCloseTo(F_Schlick(VdotH, F0, F90), 12);
      expect(plot.y[i]).toBeCloseTo(F0 + (F90 - F0) * (1 - VdotH) ** 4, 12);
    });
  });

  test('a BRDF twice too bright: its plot over n.v is twice the reference on the named channel; the reference itself passes with no plot', async () => {
    const twice = referenceEvaluator({ brdf: (_s, ref) => ({ ...ref, specular: ref.specular.map((x) => 2 * x) as unknown as Vec3 }) });
    const [bad] = await runChecksWith(twice, [{ kind: 'reference', target: 'brdf' }]);
    expect(bad!.passed).toBe(false);
    const plot = bad!.plot!;
    expect(plot.xLabel).toBe('n.v');
    expect(plot.yLabel).toMatch(/^BRDF, specular/);
    for (let i = 0; i < plot.x.length; i++) expect(plot.y[i]).toBeCloseTo(2 * plot.reference![i]!, 9);
    const [good] = await runChecksWith(referenceEvaluator(), [{ kind: 'reference', target: 'brdf' }]);
    expect(good!.passed).toBe(true);
    expect(good!.plot).toBeUndefined();
  });
});
