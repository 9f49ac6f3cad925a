import type { Exercise } from './types';

/** Lesson 3: GGX, D = alpha^2 / (pi ((n.h)^2 (alpha^2 - 1) + 1)^2) (Walter et al. 2007, eq. 33). */
export const ggxNormalisation: Exercise = {
  id: 'ggx-normalisation',
  lesson: '03-microfacets-and-d',
  title: 'Fix the normalisation of GGX',
  task:
    'This D_GGX has the right shape but the wrong size: its microfacets, projected onto the surface, ' +
    'cover more than the surface itself, so the white furnace reflects more light than arrives. ' +
    'Fix it so that D (n.h) integrates to 1 over the hemisphere at every roughness.',
  starter: `// GGX (Trowbridge-Reitz): D = alpha^2 / (pi ((n.h)^2 (alpha^2 - 1) + 1)^2).
// NxH2 = |n x h|^2 = 1 - (n.h)^2 (you may use it, or NdotH alone).
float D_GGX(float NdotH, float NxH2, float alpha) {
  float a2 = alpha * alpha;
  float d = NdotH * NdotH * (a2 - 1.0) + 1.0;
  return a2 / (d * d);
}
`,
  solution: `// GGX (Trowbridge-Reitz): D = alpha^2 / (pi ((n.h)^2 (alpha^2 - 1) + 1)^2).
// NxH2 = |n x h|^2 = 1 - (n.h)^2 (you may use it, or NdotH alone).
float D_GGX(float NdotH, float NxH2, float alpha) {
  float a2 = alpha * alpha;
  float d = NdotH * NdotH * (a2 - 1.0) + 1.0;
  return a2 / (PI * d * d);
}
`,
  hints: [
    'The check says by how much the integral is off. A factor of about 3.14 is a famous constant.',
    'The formula has a pi in the denominator: PI is defined for you.',
  ],
  checks: [
    { kind: 'ndf-normalisation', hint: 'Divide by PI: integral D (n.h) dω = 1 needs the 1/π of the formula.' },
    { kind: 'weak-furnace' },
    { kind: 'furnace', lobes: ['specular'] },
    { kind: 'reference', target: 'D_GGX' },
    { kind: 'finite', target: 'D_GGX' },
  ],
  starterFails: ['NDF normalisation', 'Weak white furnace (= 1)', 'White furnace', 'Matches the reference D_GGX'],
};
