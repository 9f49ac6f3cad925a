/**
 * Every IBL program (src/gl/ibl/programs.ts) compiles as GLSL ES 3.00 under glslangValidator, for
 * every geometry model, and its errors would name shaders/ibl/<file>:<line>. Runs in Node in
 * seconds, before any browser test meets the shaders (npm run test:glsl; moved from tests/unit,
 * which must not need glslangValidator).
 */
import { describe, expect, it } from 'vitest';
import { GEOMETRY_MODELS } from '../../src/brdf/index';
import { DISPLAY_MODES } from '../../src/gl/ibl/constants';
import { buildIblShaders, displayDefines, IBL_ENTRIES, type IblProgram } from '../../src/gl/ibl/programs';
import { compileAll, report } from './glslang';

describe('IBL shaders compile (glslangValidator, GLSL ES 3.00)', () => {
  for (const program of Object.keys(IBL_ENTRIES) as IblProgram[])
    for (const geometry of GEOMETRY_MODELS)
      it(`${program} / ${geometry}`, () => {
        const { vertex, fragment } = buildIblShaders(program, geometry);
        const failures = compileAll([
          { label: `${program} / ${geometry} vertex`, built: vertex },
          { label: `${program} / ${geometry} fragment`, built: fragment },
        ]);
        expect(failures.size, report(failures)).toBe(0);
      });
  // The display pass as the widgets build it: one program per mode.
  for (const mode of DISPLAY_MODES)
    it(`display / ${mode} alone (DISPLAY_ONLY)`, () => {
      const { fragment } = buildIblShaders('display', 'schlick-ggx', displayDefines(mode));
      const failures = compileAll([{ label: `display / ${mode} fragment`, built: fragment }]);
      expect(failures.size, report(failures)).toBe(0);
    });
});
