import type { Exercise } from './types';

/** Lesson 5: Schlick's approximation, F = F0 + (F90 - F0) (1 - v.h)^5 (Schlick 1994, eq. 15). */
export const fresnelSchlick: Exercise = {
  id: 'fresnel-schlick',
  lesson: '05-fresnel',
  title: "Write Schlick's Fresnel",
  task:
    'F_Schlick returns F0 at every angle, so nothing gets brighter toward the rim. Make it rise from F0 ' +
    'when you look straight at a facet (v.h = 1) to F90 at grazing (v.h = 0), with the fifth power of ' +
    '1 - v.h. The second function, the one the sphere uses, calls yours for each colour channel.',
  starter: `// Schlick's Fresnel: F = F0 + (F90 - F0) (1 - v.h)^5.
float F_Schlick(float VdotH, float F0, float F90) {
  // TODO: rise from F0 at v.h = 1 to F90 at v.h = 0.
  return F0;
}

// The overload the material shader calls: F90 = 1, one F0 per colour channel.
vec3 F_Schlick(float VdotH, vec3 F0) {
  return vec3(F_Schlick(VdotH, F0.r, 1.0), F_Schlick(VdotH, F0.g, 1.0), F_Schlick(VdotH, F0.b, 1.0));
}
`,
  solution: `// Schlick's Fresnel: F = F0 + (F90 - F0) (1 - v.h)^5.
float F_Schlick(float VdotH, float F0, float F90) {
  float x = 1.0 - VdotH;
  float x2 = x * x;
  return F0 + (F90 - F0) * (x2 * x2 * x);
}

// The overload the material shader calls: F90 = 1, one F0 per colour channel.
vec3 F_Schlick(float VdotH, vec3 F0) {
  return vec3(F_Schlick(VdotH, F0.r, 1.0), F_Schlick(VdotH, F0.g, 1.0), F_Schlick(VdotH, F0.b, 1.0));
}
`,
  hints: [
    'At v.h = 1 the answer is F0 and at v.h = 0 it is F90: write F0 + (F90 - F0) * something that goes from 0 to 1.',
    'The something is (1 - v.h) to the fifth power: x * x * x * x * x, or pow(1.0 - VdotH, 5.0).',
  ],
  checks: [
    { kind: 'reference', target: 'F_Schlick', hint: 'Compare your value at v.h = 1 (should be F0) and at v.h = 0 (should be F90).' },
    { kind: 'reference', target: 'F_SchlickRGB', hint: 'The vec3 overload should call your float F_Schlick with F90 = 1 for each channel.' },
    { kind: 'fresnel-factor', incidence: 'grazing', hint: 'Toward grazing v.h is small, so (1 - v.h)^5 is close to 1 and F close to F90.' },
    { kind: 'finite', target: 'F_Schlick' },
  ],
  starterFails: ['Matches the reference F_Schlick(VdotH, F0, F90)', 'Matches the reference F_Schlick(VdotH, vec3 F0)', 'Fresnel toward grazing'],
};
