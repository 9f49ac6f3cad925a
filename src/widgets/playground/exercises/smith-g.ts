import type { Exercise } from './types';

/** Lesson 4: Schlick-GGX, G1 = x / (x (1 - k) + k), k = alpha / 2 (Karis 2013, eq. 4). */
export const smithG: Exercise = {
  id: 'smith-g',
  lesson: '04-geometry-term-g',
  title: 'Write the Schlick-GGX geometry term',
  task:
    'G_SchlickGGX returns 1: no facet is ever hidden, and toward grazing angles the sphere reflects more ' +
    'light than arrives. Write G = G1(n.v) G1(n.l) with G1(x) = x / (x (1 - k) + k) and k = alpha / 2. ' +
    'Then, for a look only: add #include "brdf/V_SmithGGXCorrelated.glsl" at the top, return ' +
    'V_SmithGGXCorrelated(NdotV, NdotL, alpha) from V_SchlickGGX, and watch the grazing rim.',
  starter: `// Schlick-GGX: G1(x) = x / (x (1 - k) + k) with k = alpha / 2; G = G1(n.v) G1(n.l).
float G_SchlickGGX(float NdotV, float NdotL, float alpha) {
  // TODO: masking (n.v) and shadowing (n.l).
  return 1.0;
}

// V = G / (4 (n.v)(n.l)): what the material shader multiplies D and F by.
float V_SchlickGGX(float NdotV, float NdotL, float alpha) {
  return G_SchlickGGX(NdotV, NdotL, alpha) / (4.0 * NdotV * NdotL);
}
`,
  solution: `// Schlick-GGX: G1(x) = x / (x (1 - k) + k) with k = alpha / 2; G = G1(n.v) G1(n.l).
float G1(float x, float k) {
  return x / (x * (1.0 - k) + k);
}

float G_SchlickGGX(float NdotV, float NdotL, float alpha) {
  float k = alpha * 0.5;
  return G1(NdotV, k) * G1(NdotL, k);
}

// V = G / (4 (n.v)(n.l)): what the material shader multiplies D and F by.
float V_SchlickGGX(float NdotV, float NdotL, float alpha) {
  return G_SchlickGGX(NdotV, NdotL, alpha) / (4.0 * NdotV * NdotL);
}
`,
  hints: [
    'Write a small helper float G1(float x, float k) first, then multiply G1(NdotV, k) by G1(NdotL, k).',
    'k is alpha / 2, not roughness / 2: alpha is already roughness squared.',
    'G must not change when n.v and n.l swap: use the same k and the same G1 for both.',
  ],
  checks: [
    { kind: 'reference', target: 'G_SchlickGGX', hint: 'At n.v = n.l = 1 G is 1; at n.v -> 0 it goes to 0. Check k = alpha * 0.5.' },
    { kind: 'reciprocity', target: 'G_SchlickGGX' },
    { kind: 'furnace', lobes: ['specular'], hint: 'Without masking, V = 1 / (4 n.v n.l) grows without bound at grazing: G must go to 0 there.' },
    { kind: 'finite', target: 'G_SchlickGGX' },
  ],
  starterFails: ['Matches the reference G_SchlickGGX', 'White furnace'],
};
