/**
 * The one place the site's renderer and widgets get material programs from: the shader
 * engineer's src/gl/variants.ts + programs.ts (the stand-in used before they existed is gone).
 */
export { DEFAULT_VARIANT, variantKey, type MaterialVariant } from './variants';
export {
  getMaterialProgram, setMaterialUniforms, installShaderErrorReporting,
  type MaterialUniformValues, type LightUniform,
} from './programs';
