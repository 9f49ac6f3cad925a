/**
 * The reference's stress grid on the GPU: roughness {0, 1e-4, 0.01, 0.045, 0.089, 0.5, 1} x
 * n.v, n.l in {-0.3, 0, 1e-7, 1e-4, 0.5, 1} (three azimuths of l), plus l = -v and v = l = n,
 * metallic 0 and 1, every model, highp and mediump: every output finite and >= 0, and exactly
 * zero wherever the BRDF is zero by definition (n.v <= 0, n.l <= 0, l = -v). Two frames: n = +z,
 * where a cosine of 0 is exactly 0 in fp32, and a tilted normal with no component 0 or 1, where
 * the fp32 rounding of a direction built at n.l = 0 leaves it +-1e-8 off the horizon (there only
 * finite and >= 0 is asserted: which side it lands on is the rounding's choice).
 */
import { expect, test } from '@playwright/test';
import type { Material, Vec3 } from '../../src/brdf/index';
// The reference runs in the page (brdfProbe.referenceTerms); Node imports only the model list.
import { allModels } from '../../src/brdf/models';
import type { ProbeInput } from './probe';
import { modelLabel } from './inputs';
import { useSerialProbePage } from './compare';

const ROUGHNESS = [0, 1e-4, 0.01, 0.045, 0.089, 0.5, 1];
const COSINES = [-0.3, 0, 1e-7, 1e-4, 0.5, 1];
const AZIMUTHS = [0, Math.PI / 2, Math.PI];

const f = Math.fround;
const unit = (a: Vec3): Vec3 => {
  const k = 1 / Math.hypot(a[0], a[1], a[2]);
  return [a[0] * k, a[1] * k, a[2] * k];
};
interface Frame {
  name: string;
  t: Vec3;
  b: Vec3;
  n: Vec3;
  /** a cosine of exactly 0 stays exactly 0 after rounding to fp32 */
  exactHorizon: boolean;
}
const tilted = unit([0.3, -0.2, 0.93]);
const tiltedT = unit([tilted[2], 0, -tilted[0]]);
const FRAMES: Frame[] = [
  { name: 'n=+z', t: [1, 0, 0], b: [0, 1, 0], n: [0, 0, 1], exactHorizon: true },
  {
    name: 'tilted',
    t: tiltedT,
    b: [tilted[1] * tiltedT[2] - tilted[2] * tiltedT[1], tilted[2] * tiltedT[0] - tilted[0] * tiltedT[2], tilted[0] * tiltedT[1] - tilted[1] * tiltedT[0]],
    n: tilted,
    exactHorizon: false,
  },
];
function direction(frame: Frame, cosTheta: number, phi: number): Vec3 {
  const s = Math.sqrt(Math.max(0, 1 - cosTheta * cosTheta));
  const local: Vec3 = [s * Math.cos(phi), s * Math.sin(phi), cosTheta];
  return [0, 1, 2].map((i) => f(local[0] * frame.t[i]! + local[1] * frame.b[i]! + local[2] * frame.n[i]!)) as unknown as Vec3;
}

interface GridInput extends ProbeInput {
  /** zero by definition (from the construction, not from the reference) */
  zero: boolean;
  what: string;
}

function grid(): GridInput[] {
  const out: GridInput[] = [];
  for (const frame of FRAMES) {
    const n = frame.n.map(f) as unknown as Vec3;
    const below = (c: number) => c < 0 || (c === 0 && frame.exactHorizon);
    for (const roughness of ROUGHNESS)
      for (const metallic of [0, 1]) {
        const material: Material = { albedo: [f(0.9), f(0.6), f(0.3)], metallic, roughness: f(roughness) };
        const tag = `${frame.name} r=${roughness} m=${metallic}`;
        for (const NdotV of COSINES) {
          const v = direction(frame, NdotV, 0);
          for (const NdotL of COSINES)
            for (const phi of AZIMUTHS)
              out.push({
                material,
                n,
                v,
                l: direction(frame, NdotL, phi),
                zero: below(NdotV) || below(NdotL),
                what: `${tag} n.v=${NdotV} n.l=${NdotL} phi=${phi.toFixed(2)}`,
              });
          out.push({ material, n, v, l: v.map((x) => -x) as unknown as Vec3, zero: true, what: `${tag} l=-v n.v=${NdotV}` });
        }
        out.push({ material, n, v: n, l: n, zero: false, what: `${tag} v=l=n` });
      }
  }
  return out;
}

const page = useSerialProbePage();

for (const precision of ['highp', 'mediump'] as const)
  for (const model of allModels())
    test(`stress grid: ${modelLabel(model)} ${precision}`, async () => {
      const inputs = grid();
      const strip = inputs.map(({ material, n, v, l }) => ({ material, n, v, l }));
      const gpu = await page().evaluate(([i, m, p]) => window.brdfProbe.evaluate(i, m, p), [strip, model, precision] as const);
      const reference = await page().evaluate(([i, m]) => window.brdfProbe.referenceTerms(i, m), [strip, model] as const);
      const problems: string[] = [];
      inputs.forEach((input, k) => {
        const values = [...gpu[k]!.diffuse, ...gpu[k]!.specular];
        if (!values.every(Number.isFinite)) problems.push(`not finite: ${input.what}: ${values}`);
        else if (!values.every((x) => x >= 0)) problems.push(`negative: ${input.what}: ${values}`);
        else if (input.zero && !values.every((x) => x === 0)) problems.push(`not zero below the horizon / at l = -v: ${input.what}: ${values}`);
        // The reference must agree on which inputs are zero by definition.
        if (input.zero && reference[k]!.valid) problems.push(`TS not null: ${input.what}`);
      });
      const nonZero = inputs.filter((input, k) => !input.zero && [...gpu[k]!.diffuse, ...gpu[k]!.specular].some((x) => x > 0)).length;
      expect(problems.slice(0, 10).join('\n'), `${problems.length} problems`).toBe('');
      // Not a vacuous pass: most inputs above the horizon give a positive BRDF.
      expect(nonZero).toBeGreaterThan(inputs.filter((i) => !i.zero).length * 0.5);
    });
