/** Constants of the material scene that its shaders share (as generated defines, src/gl/core/glslConstants.ts). */

/** Most directional lights one material draw takes: the size of the light arrays, MATERIAL_MAX_LIGHTS in GLSL. */
export const MAX_LIGHTS = 4;
