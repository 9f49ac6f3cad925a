/**
 * GLSL `#define`s generated from the one definition of every shared constant,
 * src/brdf/constants.ts. No GLSL file repeats one of these numbers as a literal
 * (tests/unit/shader-constants.test.ts scans shaders/ for them).
 *
 * Every numeric export of constants.ts becomes a float define, except those named in
 * INT_CONSTANTS (used as texel indices or loop bounds). A new constant appears in GLSL with no
 * edit here; a non-numeric export fails loudly.
 */
import * as constants from '../../brdf/constants';

/** Constants that GLSL uses as integers (texture sizes, loop bounds). */
export const INT_CONSTANTS: ReadonlySet<string> = new Set(['ENERGY_LUT_SIZE', 'SPLIT_SUM_HORIZON_STEPS', 'DOMINANT_DIRECTION_ORDER', 'DOMINANT_DIRECTION_SCAN', 'DOMINANT_DIRECTION_STEPS']);

/**
 * A float literal GLSL ES 3.00 accepts for x, with enough digits to round-trip in float64
 * (the driver then rounds to fp32 once, as Math.fround would): 65504 -> "65504.0",
 * 1e-12 -> "1e-12" (a decimal-floating-constant with an exponent part, ESSL 3.00 sec. 4.1.4).
 */
export function glslFloat(x: number): string {
  if (!Number.isFinite(x)) throw new RangeError(`GLSL has no literal for ${x}`);
  const s = String(x);
  if (/[.eE]/.test(s)) return s;
  return `${s}.0`;
}

/** An int literal: refuses non-integers so a fractional constant cannot be truncated silently. */
export function glslInt(x: number): string {
  if (!Number.isSafeInteger(x)) throw new RangeError(`${x} is not an integer constant`);
  return String(x);
}

function buildConstantDefines(): Record<string, string> {
  const out: Record<string, string> = {};
  for (const [name, value] of Object.entries(constants)) {
    if (typeof value !== 'number') throw new TypeError(`constants.ts export ${name} is not a number; give it a GLSL mapping`);
    out[name] = INT_CONSTANTS.has(name) ? glslInt(value) : glslFloat(value);
  }
  for (const name of INT_CONSTANTS) if (!(name in out)) throw new Error(`INT_CONSTANTS names ${name}, which constants.ts does not export`);
  return out;
}

/** name -> GLSL literal, for every constant in src/brdf/constants.ts (sorted by name). */
export const GLSL_CONSTANT_DEFINES: Readonly<Record<string, string>> = Object.freeze(
  Object.fromEntries(Object.entries(buildConstantDefines()).sort(([a], [b]) => (a < b ? -1 : a > b ? 1 : 0))),
);
