/**
 * Every program of <pbr-furnace> (ground truth and fast path for each geometry model, with and
 * without multi-scatter, and the display), compiled by glslangValidator as GLSL ES 3.00, so a
 * broken furnace shader fails here in seconds with its original file:line instead of in a browser.
 * (npm run test:glsl; moved from tests/unit, which must not need glslangValidator.)
 */
import { describe, expect, it } from 'vitest';
import { GEOMETRY_MODELS } from '../../src/brdf/index';
import { buildFurnaceShaders } from '../../src/gl/furnace/view';
import { compileAll, report } from './glslang';

describe('furnace shaders compile (glslangValidator, GLSL ES 3.00)', () => {
  const cases: [string, ReturnType<typeof buildFurnaceShaders>][] = [['display', buildFurnaceShaders('display')]];
  for (const geometry of GEOMETRY_MODELS)
    for (const ms of [false, true])
      for (const entry of ['truth', 'fast'] as const) cases.push([`${entry}-${geometry}-${ms ? 'ms' : 'ss'}`, buildFurnaceShaders(entry, geometry, ms)]);

  it.each(cases)('%s', (name, { vertex, fragment }) => {
    const failures = compileAll([
      { label: `${name}-vs`, built: vertex },
      { label: `${name}-fs`, built: fragment },
    ]);
    expect(failures.size, report(failures)).toBe(0);
  });
});
