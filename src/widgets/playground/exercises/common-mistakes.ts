import type { Exercise } from './types';

/** Lesson 11: three of the lesson's mistakes in one prepared BRDF, each with a check that names it. */
export const commonMistakes: Exercise = {
  id: 'common-mistakes',
  lesson: '11-common-mistakes',
  title: 'Find and fix three common mistakes',
  task:
    'This BRDF is a typical first attempt, and it has three of the mistakes of this lesson: one in the ' +
    'roughness, one in F0, one in the Fresnel term. The checks below tell you which is still there. ' +
    'Fix all three so that the sphere matches the reference.',
  starter: `// A whole BRDF as a first attempt often looks: it has three mistakes.
// t holds this light's cosines (t.NdotV, t.NdotL, t.NdotH, t.VdotH, t.NxH2); m is the material.
void brdfLobes(inout BrdfTerms t, Material m, vec3 diffuseF, float roughness) {
  float alpha = roughness;
  vec3 F0 = m.albedo * m.metallic;
  vec3 F = F0;
  float D = D_GGX(t.NdotH, t.NxH2, alpha);
  float V = V_SchlickGGX(t.NdotV, t.NdotL, alpha);
  t.specular = D * V * F;
  t.diffuse = (1.0 - F) * (1.0 - m.metallic) * m.albedo * Fd_Lambert();
}
`,
  solution: `// A whole BRDF as a first attempt often looks: it has three mistakes.
// t holds this light's cosines (t.NdotV, t.NdotL, t.NdotH, t.VdotH, t.NxH2); m is the material.
void brdfLobes(inout BrdfTerms t, Material m, vec3 diffuseF, float roughness) {
  float alpha = roughness * roughness;
  vec3 F0 = mix(vec3(DIELECTRIC_F0), m.albedo, m.metallic);
  vec3 F = F_Schlick(t.VdotH, F0);
  float D = D_GGX(t.NdotH, t.NxH2, alpha);
  float V = V_SchlickGGX(t.NdotV, t.NdotL, alpha);
  t.specular = D * V * F;
  t.diffuse = (1.0 - F) * (1.0 - m.metallic) * m.albedo * Fd_Lambert();
}
`,
  hints: [
    "D and G take alpha, and alpha is not the roughness slider's value: it is its square.",
    'A dielectric still reflects about 4 % head-on: F0 is mix(0.04, albedo, metallic), not albedo * metallic.',
    'F depends on the angle: F_Schlick(t.VdotH, F0) is in the library.',
  ],
  checks: [
    {
      kind: 'reference',
      target: 'brdf',
      inputs: 'roughness-peak',
      name: 'Roughness squared',
      explain: "At the mirror direction a metal's highlight depends on alpha alone, and it is off: is alpha the roughness, or its square?",
      hint: 'alpha = roughness * roughness (Burley 2012): the slider is perceptual.',
    },
    { kind: 'fresnel-factor', incidence: 'normal', hint: 'F0 of a dielectric is 0.04: mix(vec3(DIELECTRIC_F0), m.albedo, m.metallic).' },
    { kind: 'fresnel-factor', incidence: 'grazing', hint: 'F must rise toward grazing: F_Schlick(t.VdotH, F0).' },
    { kind: 'reference', target: 'brdf' },
    { kind: 'furnace', lobes: ['diffuse', 'specular'] },
  ],
  starterFails: ['Roughness squared', 'Dielectric F0', 'Fresnel toward grazing', 'Matches the reference BRDF'],
};
