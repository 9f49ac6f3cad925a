/** GLSL ES 3.00 literals and macro names for TS values (the loader's generated defines use them). */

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

/** A uint literal (`747796405u`), for 32-bit hash constants. */
export function glslUint(x: number): string {
  if (!Number.isSafeInteger(x) || x < 0 || x > 0xffffffff) throw new RangeError(`${x} is not a 32-bit unsigned constant`);
  return `${x}u`;
}

/** Upper-snake symbol of a value: 'cube-irradiance' -> 'CUBE_IRRADIANCE'. */
export function glslSymbol(value: string): string {
  return value.toUpperCase().replace(/[^A-Z0-9]+/g, '_');
}
