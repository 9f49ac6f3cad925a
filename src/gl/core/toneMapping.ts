/**
 * The tone-mapping curves of every scene that shows radiance (material, furnace, IBL), by name
 * and id. The shader gets the id as the uniform uToneMapping and compares it with the generated
 * defines TONE_MAPPING_<NAME> (src/gl/core/glslConstants.ts; shaders/color/toneMapping.glsl).
 * Pure: no three.js.
 */
export const TONE_MAPPINGS = ['none', 'reinhard', 'aces'] as const;
export type ToneMapping = (typeof TONE_MAPPINGS)[number];

/** The uniform value of a curve; a RangeError (naming the curves) for anything else. */
export function toneMappingId(name: ToneMapping): number {
  const id = TONE_MAPPINGS.indexOf(name);
  if (id < 0) throw new RangeError(`toneMapping: "${String(name)}" is not one of ${TONE_MAPPINGS.join(', ')}`);
  return id;
}
