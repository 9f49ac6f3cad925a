/**
 * The playground's exercises, by id (`<pbr-playground exercise="fresnel-schlick">`), in lesson
 * order. Each is graded by the checks of src/gl/playground/checks.ts.
 */
import { breakEnergy } from './break-energy';
import { commonMistakes } from './common-mistakes';
import { cookTorrance } from './cook-torrance';
import { fresnelSchlick } from './fresnel-schlick';
import { ggxNormalisation } from './ggx-normalisation';
import { smithG } from './smith-g';
import type { Exercise } from './types';

export type { Exercise } from './types';

export const EXERCISES: readonly Exercise[] = [breakEnergy, ggxNormalisation, smithG, fresnelSchlick, cookTorrance, commonMistakes];

const BY_ID = new Map(EXERCISES.map((e) => [e.id, e]));

/** The exercise of an id, or undefined (the element reports an unknown id with the known ones). */
export function exerciseById(id: string): Exercise | undefined {
  return BY_ID.get(id);
}

export const EXERCISE_IDS: readonly string[] = EXERCISES.map((e) => e.id);
