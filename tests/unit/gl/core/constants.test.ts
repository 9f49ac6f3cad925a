import { describe, expect, it } from 'vitest';
import * as constants from '../../../../src/brdf/constants';
import { energyMu, energyU } from '../../../../src/brdf/index';
import { GLSL_CONSTANT_DEFINES, GLSL_CONSTANT_GROUPS, glslFloat, glslInt, glslUint, INT_CONSTANTS } from '../../../../src/gl/core/glslConstants';
import { SHADER_FILES } from '../../../../src/gl/core/shaderLoader';

const parse = (literal: string) => Number(literal.replace(/\.0$/, ''));

describe('GLSL constants come from src/brdf/constants.ts', () => {
  it('every numeric export becomes a define that parses back to the same float64', () => {
    const numeric = Object.entries(constants).filter(([, v]) => typeof v === 'number') as [string, number][];
    expect(numeric.length).toBe(Object.keys(constants).length);
    for (const [name, value] of numeric) {
      const literal = GLSL_CONSTANT_DEFINES[name];
      expect(literal, name).toBeDefined();
      expect(parse(literal!), name).toBe(value);
      if (INT_CONSTANTS.has(name)) expect(literal, name).toMatch(/^\d+$/);
      else expect(literal, `${name} must be a float literal`).toMatch(/[.eE]/);
    }
  });

  it('formats GLSL ES float and int literals and refuses what has none', () => {
    expect(glslFloat(65504)).toBe('65504.0');
    expect(glslFloat(1e-12)).toBe('1e-12');
    expect(glslFloat(0.04)).toBe('0.04');
    expect(() => glslFloat(Infinity)).toThrow(RangeError);
    expect(() => glslFloat(NaN)).toThrow(RangeError);
    expect(glslInt(48)).toBe('48');
    expect(() => glslInt(1.5)).toThrow(RangeError);
    expect(glslUint(2891336453)).toBe('2891336453u');
    expect(() => glslUint(2 ** 32)).toThrow(RangeError);
    expect(() => glslUint(-1)).toThrow(RangeError);
  });

  it('one route for every constant: each group names its TS module, no name is generated twice', () => {
    const names = GLSL_CONSTANT_GROUPS.flatMap((g) => Object.keys(g.defines));
    expect(new Set(names).size).toBe(names.length);
    for (const g of GLSL_CONSTANT_GROUPS) expect(g.origin).toMatch(/^src\//);
    // The IBL, tone-mapping, PCG and display defines come this way too (they used to be build defines).
    for (const name of [
      'IBL_ENV_CUBE_SIZE',
      'SH_K00',
      'TONE_MAPPING_ACES',
      'PCG_MULTIPLIER',
      'DISPLAY_LUT',
      'IBL_SCENE_FLOOR',
      'FURNACE_VIEW_HEAT',
      'MATERIAL_MAX_LIGHTS',
    ])
      expect(names, name).toContain(name);
  });

  it('no shader defines a generated name itself', () => {
    const generated = new Set(GLSL_CONSTANT_GROUPS.flatMap((g) => Object.keys(g.defines)));
    const hits: string[] = [];
    for (const [path, source] of Object.entries(SHADER_FILES))
      for (const m of source.matchAll(/^\s*#\s*define\s+(\w+)/gm)) if (generated.has(m[1]!)) hits.push(`shaders/${path}: #define ${m[1]}`);
    expect(hits).toEqual([]);
  });

  it('ENERGY_U_WARP is the warp energyU and energyMu use', () => {
    const w = constants.ENERGY_U_WARP;
    expect(GLSL_CONSTANT_DEFINES.ENERGY_U_WARP).toBeDefined();
    for (const alpha of [1e-4, 0.01, 0.3, 1])
      for (const mu of [0, 1e-4, 0.01, 0.5, 0.99, 1]) {
        const a = alpha * w;
        expect((mu * (1 + a)) / (mu + a)).toBeCloseTo(energyU(mu, alpha), 14);
        const u = energyU(mu, alpha);
        expect((a * u) / (1 + a - u)).toBeCloseTo(energyMu(u, alpha), 12);
      }
  });
});

/** Numeric literals of a GLSL source with their lines, comments removed. */
function literals(source: string): { value: number; text: string; line: number }[] {
  const out: { value: number; text: string; line: number }[] = [];
  const code = source.replace(/\/\*[\s\S]*?\*\//g, (m) => m.replace(/[^\n]/g, ' '));
  code.split('\n').forEach((raw, i) => {
    const line = raw.replace(/\/\/.*$/, '');
    for (const m of line.matchAll(/(?<![\w.])((?:\d+\.\d*|\.\d+|\d+)(?:[eE][+-]?\d+)?)(?![\w.])/g)) out.push({ value: Number(m[1]), text: m[1]!, line: i + 1 });
  });
  return out;
}

describe('no generated constant is repeated as a GLSL literal', () => {
  // Formula coefficients (1/2, 2, 4 ...) are not constants; a shared constant whose value is
  // one of these cannot be told from them and is not scanned. Nor are small integer counts
  // (loop bounds below 16: 8 points, 10 or 12 steps), which read like coefficients (8.0 pi).
  const COEFFICIENTS = new Set([0, 0.25, 0.5, 1, 2, 4]);
  const isSmallCount = (v: number) => Number.isInteger(v) && v < 16;
  // Of the other groups, the fractions (IBL_LUMA_*, SH_K*, ...) and the 32-bit hash constants:
  // their integer sizes (SOBOL_BITS 24, a 64-texel table) coincide with unrelated counts in GLSL
  // (a 24 x 12 bump grid, a 1/64 coverage threshold).
  const isScanned = (group: (typeof GLSL_CONSTANT_GROUPS)[number], v: number) =>
    group.origin === 'src/brdf/constants.ts' || !Number.isInteger(v) || v >= 2 ** 16;
  const scanned = GLSL_CONSTANT_GROUPS.flatMap((g) => Object.entries(g.values).filter(([, v]) => isScanned(g, v))).filter(
    ([, v]) => !COEFFICIENTS.has(v) && !isSmallCount(v),
  );

  it('scans for something (the scan itself finds a planted literal)', () => {
    const planted = literals('float x = 1.5625; // 0.04 in a comment is fine\nfloat y = 1.0;');
    expect(planted.map((l) => l.value)).toEqual([1.5625, 1.0]);
  });

  it('every shader file', () => {
    const hits: string[] = [];
    // 1e-3 relative: catches truncated copies (3.14159, 0.3183) as well as exact ones
    for (const [path, source] of Object.entries(SHADER_FILES)) {
      for (const lit of literals(source)) {
        for (const [name, value] of scanned) {
          if (Math.abs(lit.value - value) <= 1e-3 * Math.abs(value)) hits.push(`shaders/${path}:${lit.line}: ${lit.text} repeats ${name}`);
        }
      }
    }
    expect(hits).toEqual([]);
    expect(Object.keys(SHADER_FILES).length).toBeGreaterThan(15);
  });
});
