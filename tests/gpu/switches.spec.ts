/**
 * The lessons' switches do what the lessons say, on the GPU: each term switched off becomes its
 * neutral factor (D, G, F -> 1, diffuse / specular -> 0) and each mistake computes the formula
 * it names. Expected values are built from the TS reference's own terms (evaluateTerms in the
 * page), so this holds the GLSL switches to the same tolerance as the parity tests.
 */
import { expect, test } from '@playwright/test';
import type { Vec3 } from '../../src/brdf/index';
import { INV_PI, MIN_ROUGHNESS } from '../../src/brdf/constants';
import { F_Schlick } from '../../src/brdf/F_Schlick';
import type { ProbeInput, ProbeTerms, ReferenceTerms } from './probe';
import type { ProbeSwitches } from './probePrograms';
import { generateInputs } from './inputs';
import { useSerialProbePage, WorstTracker } from './compare';

const page = useSerialProbePage();

const map3 = (f: (c: number) => number): Vec3 => [f(0), f(1), f(2)];
const lambert = (input: ProbeInput, F: Vec3): Vec3 => map3((c) => (1 - F[c]!) * input.material.albedo[c]! * INV_PI * (1 - input.material.metallic));

type Expect = (t: ReferenceTerms, input: ProbeInput) => { diffuse: Vec3; specular: Vec3 };
const CASES: [string, ProbeSwitches, Expect][] = [
  ['D off: specular = V F', { termD: false }, (t) => ({ diffuse: t.diffuse, specular: map3((c) => t.V * t.F[c]!) })],
  ['G off: V = 1 / (4 n.v n.l)', { termG: false }, (t) => ({ diffuse: t.diffuse, specular: map3((c) => (t.D * t.F[c]!) / (4 * t.NdotV * t.NdotL)) })],
  ['F off: specular = D V, diffuse without (1 - F)', { termF: false }, (t, i) => ({ diffuse: lambert(i, [0, 0, 0]), specular: map3(() => t.D * t.V) })],
  ['diffuse off', { termDiffuse: false }, (t) => ({ diffuse: [0, 0, 0], specular: t.specular })],
  ['specular off', { termSpecular: false }, (t) => ({ diffuse: t.diffuse, specular: [0, 0, 0] })],
  ['mistake noFresnel: F = F0', { mistakeNoFresnel: true }, (t, i) => ({ diffuse: lambert(i, t.F0), specular: map3((c) => t.D * t.V * t.F0[c]!) })],
  [
    'mistake zeroF0: F0 = albedo metallic',
    { mistakeZeroF0: true },
    (t, i) => {
      const F = map3((c) => F_Schlick(t.VdotH, i.material.albedo[c]! * i.material.metallic, 1));
      return { diffuse: lambert(i, F), specular: map3((c) => t.D * t.V * F[c]!) };
    },
  ],
];

async function run(inputs: ProbeInput[], switches: ProbeSwitches): Promise<ProbeTerms[]> {
  return page().evaluate(([i, s]) => window.brdfProbe.evaluateTerms(i, {}, 'highp', s), [inputs, switches] as const);
}

const inputs = () =>
  generateInputs(7100, 1024)
    .filter((x) => x.category !== 'near-peak')
    .map(({ material, n, v, l }) => ({ material, n, v, l }));

for (const [name, switches, expected] of CASES)
  test(name, async () => {
    const xs = inputs();
    const gpu = await run(xs, switches);
    const ref = await page().evaluate((i) => window.brdfProbe.referenceTerms(i, {}), xs);
    const worst = new WorstTracker<ProbeInput>();
    xs.forEach((input, k) => {
      if (!ref[k]!.valid) return;
      const want = expected(ref[k]!, input);
      for (let c = 0; c < 3; c++) {
        worst.note('diffuse', `diffuse[${c}]`, gpu[k]!.diffuse[c]!, want.diffuse[c]!, input);
        worst.note('specular', `specular[${c}]`, gpu[k]!.specular[c]!, want.specular[c]!, input);
      }
    });
    const w = worst.worst();
    expect(w.ratio, `${w.what}: gpu ${w.gpu} expected ${w.ref} at ${JSON.stringify(w.item)}`).toBeLessThanOrEqual(1);
  });

test('mistake linearRoughness: alpha = roughness, i.e. the reference at sqrt(roughness)', async () => {
  const xs = inputs();
  const gpu = await run(xs, { mistakeLinearRoughness: true });
  const shifted = xs.map((x) => ({ ...x, material: { ...x.material, roughness: Math.sqrt(Math.max(x.material.roughness, MIN_ROUGHNESS)) } }));
  const ref = await page().evaluate((i) => window.brdfProbe.referenceTerms(i, {}), shifted);
  const worst = new WorstTracker<ProbeInput>();
  xs.forEach((input, k) => {
    for (let c = 0; c < 3; c++) worst.note('specular', `specular[${c}]`, gpu[k]!.specular[c]!, ref[k]!.specular[c]!, input);
  });
  const w = worst.worst();
  expect(w.ratio, `${w.what}: gpu ${w.gpu} expected ${w.ref} at ${JSON.stringify(w.item)}`).toBeLessThanOrEqual(1);
  // And it is a different picture: the mistake makes low roughness much rougher.
  const plain = await page().evaluate((i) => window.brdfProbe.referenceTerms(i, {}), xs);
  expect(xs.some((_, k) => Math.abs(plain[k]!.specular[0] - ref[k]!.specular[0]) > 0.1 * Math.abs(plain[k]!.specular[0]) + 1e-3)).toBe(true);
});
