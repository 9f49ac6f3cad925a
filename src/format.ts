/** Number and text formatting shared by every widget's readouts, tables and captions. */

/** x to `digits` significant digits, without exponent clutter for everyday magnitudes. */
export function sig(x: number, digits = 3): string {
  if (!Number.isFinite(x)) return String(x);
  if (x === 0) return '0';
  const a = Math.abs(x);
  if (a >= 1e5 || a < 1e-3) return x.toExponential(digits - 1);
  return Number(x.toPrecision(digits)).toString();
}

export function percent(x: number, decimals = 1): string {
  return `${(100 * x).toFixed(decimals)}%`;
}

/**
 * x.toFixed(decimals), without the "-0.0" a tiny negative rounds to (a read-out that says the
 * mirror is at -0.0 degrees reads as a different direction from 0.0).
 */
export function fixed(x: number, decimals = 1): string {
  const s = x.toFixed(decimals);
  return /^-0(\.0*)?$/.test(s) ? s.slice(1) : s;
}

/** An angle in degrees, to `decimals` places, with its unit. */
export function degrees(x: number, decimals = 1): string {
  return `${fixed(x, decimals)}°`;
}

/** A signed number with an explicit sign and a real minus. */
export function signed(x: number, decimals = 1): string {
  const s = Math.abs(x).toFixed(decimals);
  return Number(s) === 0 ? s : `${x < 0 ? '−' : '+'}${s}`;
}

/** The most characters of a page's input a message quotes (a longer one is cut, with its length). */
export const QUOTE_MAX = 60;

/** `text` as a message names it: at most QUOTE_MAX characters, a longer one cut, with its length. */
export function clip(text: string): string {
  return text.length <= QUOTE_MAX ? text : `${text.slice(0, QUOTE_MAX - 1)}… (${text.length} characters)`;
}

/** `text` in double quotes (JSON escapes), cut like `clip` with the length outside the quotes. */
export function quoted(text: string): string {
  return text.length <= QUOTE_MAX ? JSON.stringify(text) : `${JSON.stringify(`${text.slice(0, QUOTE_MAX - 1)}…`)} (${text.length} characters)`;
}

/**
 * Any value as attribute text, without throwing: a Symbol, a BigInt or an object whose
 * toString throws is still something a message can name.
 */
export function attributeText(value: unknown): string {
  if (typeof value === 'string') return value;
  if (typeof value === 'symbol') return value.toString();
  try {
    return String(value);
  } catch {
    return Object.prototype.toString.call(value);
  }
}

const HTML_ESCAPES: Readonly<Record<string, string>> = { '&': '&amp;', '<': '&lt;', '>': '&gt;', '"': '&quot;', "'": '&#39;' };

/** Text made safe to place inside HTML markup (element content or a quoted attribute). */
export function escapeHtml(text: string): string {
  return text.replace(/[&<>"']/g, (c) => HTML_ESCAPES[c]!);
}
