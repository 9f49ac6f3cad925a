import type { Exercise } from './types';

/** Lesson 2: break energy conservation on purpose; passed when the white furnace catches it. */
export const breakEnergy: Exercise = {
  id: 'break-energy',
  lesson: '02-energy-conservation',
  title: 'Break energy conservation (on purpose)',
  task:
    'This is the reference BRDF, and it conserves energy. Break it: change it so that the surface ' +
    'reflects more light than arrives, and watch the white furnace catch it. The exercise is passed ' +
    'when the furnace check reports your break (and the BRDF still gives finite, non-negative values).',
  starter: `// The reference's lobes: specular D V F (V = G / (4 n.l n.v)), diffuse (1 - F)(1 - metallic) albedo / pi.
void brdfLobes(inout BrdfTerms t, Material m, vec3 diffuseF, float roughness) {
  t.specular = t.D * t.V * t.F;
  t.diffuse = (1.0 - diffuseF) * (1.0 - m.metallic) * m.albedo * Fd_Lambert();
}
`,
  solution: `// The reference's lobes, with the 1/pi of Lambert left out: the diffuse lobe reflects pi times too much.
void brdfLobes(inout BrdfTerms t, Material m, vec3 diffuseF, float roughness) {
  t.specular = t.D * t.V * t.F;
  t.diffuse = (1.0 - diffuseF) * (1.0 - m.metallic) * m.albedo;
}
`,
  hints: [
    'Fd_Lambert() is 1/pi: it is what makes a white Lambertian surface reflect exactly what arrives.',
    'Or make the specular lobe larger: multiply it by 2.0 and see at which angles it breaks first.',
  ],
  checks: [
    { kind: 'finite', target: 'brdf', hint: 'Break the energy, not the arithmetic: the values must stay finite and non-negative.' },
    { kind: 'furnace', lobes: ['diffuse', 'specular'], goal: 'violate', hint: 'Leave out the Fd_Lambert() factor, or scale a lobe up.' },
  ],
  starterFails: ['White furnace catches the break'],
};
