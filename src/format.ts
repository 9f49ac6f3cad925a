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

/** A signed number with an explicit sign and a real minus. */
export function signed(x: number, decimals = 1): string {
  const s = Math.abs(x).toFixed(decimals);
  return Number(s) === 0 ? s : `${x < 0 ? '−' : '+'}${s}`;
}

const HTML_ESCAPES: Readonly<Record<string, string>> = { '&': '&amp;', '<': '&lt;', '>': '&gt;', '"': '&quot;', "'": '&#39;' };

/** Text made safe to place inside HTML markup (element content or a quoted attribute). */
export function escapeHtml(text: string): string {
  return text.replace(/[&<>"']/g, (c) => HTML_ESCAPES[c]!);
}
