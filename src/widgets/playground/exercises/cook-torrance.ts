import type { Exercise } from './types';

/**
 * Lesson 6: Cook-Torrance, f = D G F / (4 (n.l)(n.v)) + (1 - F)(1 - metallic) albedo / pi
 * (Cook and Torrance 1982; the denominator as in Walter et al. 2007, eq. 20; glTF 2.0 appendix B).
 */
export const cookTorrance: Exercise = {
  id: 'cook-torrance',
  lesson: '06-cook-torrance',
  title: 'Assemble Cook-Torrance',
  task:
    'The terms are ready in t (t.D, t.G, t.F and the cosines t.NdotV, t.NdotL); put them together. ' +
    'The specular lobe is D G F over 4 (n.l)(n.v). The diffuse lobe is Lambert, albedo / pi, weighted ' +
    'by (1 - F), the light the facets did not reflect, and by (1 - metallic): metals have no diffuse.',
  starter: `// Cook-Torrance: f = D G F / (4 (n.l)(n.v)) + (1 - F)(1 - metallic) albedo / pi.
// t holds this light's terms: t.D, t.G, t.F (vec3), t.NdotV, t.NdotL, t.VdotH, ...
// diffuseF is the F the diffuse weight uses; m is the material (m.albedo, m.metallic).
void brdfLobes(inout BrdfTerms t, Material m, vec3 diffuseF, float roughness) {
  t.specular = t.D * t.G * t.F;          // TODO: the denominator
  t.diffuse = m.albedo * Fd_Lambert();   // TODO: the two weights
}
`,
  solution: `// Cook-Torrance: f = D G F / (4 (n.l)(n.v)) + (1 - F)(1 - metallic) albedo / pi.
// t holds this light's terms: t.D, t.G, t.F (vec3), t.NdotV, t.NdotL, t.VdotH, ...
// diffuseF is the F the diffuse weight uses; m is the material (m.albedo, m.metallic).
void brdfLobes(inout BrdfTerms t, Material m, vec3 diffuseF, float roughness) {
  t.specular = t.D * t.G * t.F / (4.0 * t.NdotL * t.NdotV);
  t.diffuse = (1.0 - diffuseF) * (1.0 - m.metallic) * m.albedo * Fd_Lambert();
}
`,
  hints: [
    'The specular lobe: divide by 4.0 * t.NdotL * t.NdotV (lesson 6, "Why the 4").',
    'The diffuse lobe: multiply by (1.0 - diffuseF), what Fresnel did not reflect, and by (1.0 - m.metallic).',
  ],
  checks: [
    { kind: 'reference', target: 'brdf', hint: 'Check each lobe against the formula above the function, factor by factor.' },
    { kind: 'reciprocity', target: 'brdf' },
    { kind: 'furnace', lobes: ['diffuse', 'specular'] },
    { kind: 'finite', target: 'brdf' },
  ],
  starterFails: ['Matches the reference BRDF', 'White furnace'],
};
