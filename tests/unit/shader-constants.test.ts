import { describe, expect, it } from 'vitest';
import * as constants from '../../src/brdf/constants';
import { energyMu, energyU } from '../../src/brdf/index';
import { GLSL_CONSTANT_DEFINES, glslFloat, glslInt, INT_CONSTANTS } from '../../src/gl/core/glslConstants';
import { SHADER_FILES } from '../../src/gl/core/shaderLoader';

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
  });

  it('ENERGY_U_WARP is the warp energyU and energyMu use', () => {
    const w = constants.ENERGY_U_WARP;
    expect(GLSL_CONSTANT_DEFINES.ENERGY_U_WARP).toBeDefined();
    for (const alpha of [1e-4, 0.01, 0.3, 1])
      for (const mu of [0, 1e-4, 0.01, 0.5, 0.99, 1]) {
        const a = alpha * w;
        expect(mu * (1 + a) / (mu + a)).toBeCloseTo(energyU(mu, alpha), 14);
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

describe('no shared constant is repeated as a GLSL literal', () => {
  // Formula coefficients (1/2, 2, 4 ...) are not constants; a shared constant whose value is
  // one of these cannot be told from them and is not scanned. Nor are small integer counts
  // (loop bounds below 16: 8 points, 10 or 12 steps), which read like coefficients (8.0 pi).
  const COEFFICIENTS = new Set([0, 0.25, 0.5, 1, 2, 4]);
  const isSmallCount = (v: number) => Number.isInteger(v) && v < 16;
  const scanned = Object.entries(constants).filter(([, v]) => typeof v === 'number' && !COEFFICIENTS.has(v) && !isSmallCount(v)) as [string, number][];

  it('scans for something (the scan itself finds a planted literal)', () => {
    const planted = literals('float x = 3.14159; // 0.04 in a comment is fine\nfloat y = 1.0;');
    expect(planted.map((l) => l.value)).toEqual([3.14159, 1.0]);
  });

  it('every shader file', () => {
    const hits: string[] = [];
    for (const [path, source] of Object.entries(SHADER_FILES))
      for (const lit of literals(source))
        for (const [name, value] of scanned)
          // 1e-3 relative: catches truncated copies (3.14159, 0.3183) as well as exact ones
          if (Math.abs(lit.value - value) <= 1e-3 * Math.abs(value)) hits.push(`shaders/${path}:${lit.line}: ${lit.text} repeats ${name}`);
    expect(hits).toEqual([]);
    expect(Object.keys(SHADER_FILES).length).toBeGreaterThan(15);
  });
});
