/**
 * The unknown-attribute check every widget shares: which attributes of an element are neither
 * the widget's own nor global HTML ones, and the one sentence that names each and the nearest
 * valid attribute.
 */

import { clip } from '../../format';

/** Longest attribute for which the nearest valid name is looked up. */
const NEAR_MISS_MAX_LENGTH = 40;

/** Attributes any HTML element may carry: never reported as unknown widget attributes. */
export const GLOBAL_ATTRIBUTE = /^(id|class|style|title|hidden|lang|dir|slot|part|tabindex|inert|translate|is|aria-.*|data-.*|on.*)$/;

/** The attributes of `el` that are neither the widget's own (`known`) nor global HTML ones. */
export function unknownAttributes(el: Element, known: Iterable<string>): string[] {
  const own = new Set(known);
  return el.getAttributeNames().filter((a) => !own.has(a) && !GLOBAL_ATTRIBUTE.test(a));
}

/**
 * Optimal string alignment distance (Damerau 1964, Levenshtein 1966): insertions, deletions,
 * substitutions and swaps of neighbours each cost 1, so "roughnes" and "rougnhess" are 1 away.
 */
export function editDistance(a: string, b: string): number {
  const rows = a.length + 1;
  const cols = b.length + 1;
  const d: number[] = new Array(rows * cols).fill(0);
  for (let i = 0; i < rows; i++) d[i * cols] = i;
  for (let j = 0; j < cols; j++) d[j] = j;
  for (let i = 1; i < rows; i++) {
    for (let j = 1; j < cols; j++) {
      const cost = a[i - 1] === b[j - 1] ? 0 : 1;
      let best = Math.min(d[(i - 1) * cols + j]! + 1, d[i * cols + j - 1]! + 1, d[(i - 1) * cols + j - 1]! + cost);
      if (i > 1 && j > 1 && a[i - 1] === b[j - 2] && a[i - 2] === b[j - 1]) best = Math.min(best, d[(i - 2) * cols + j - 2]! + 1);
      d[i * cols + j] = best;
    }
  }
  return d[rows * cols - 1]!;
}

/**
 * The valid attribute nearest to `attr`: the one sharing a dash-separated word with it (so
 * "debug-view" finds "view"), else the fewest edits; ties go to the earlier one in `known`.
 */
export function nearestAttribute(attr: string, known: readonly string[]): string | null {
  const words = attr.toLowerCase().split('-');
  const scored = known.map((k, index) => {
    const shared = k.split('-').some((w) => words.includes(w));
    return { k, index, cost: editDistance(attr.toLowerCase(), k) - (shared ? 100 : 0) };
  });
  scored.sort((x, y) => x.cost - y.cost || x.index - y.index);
  return scored[0]?.k ?? null;
}

/**
 * The message for one unknown attribute, the same words on every widget:
 * `rougness is not an attribute of <pbr-material> (did you mean roughness?); ignored.`
 * A hint, where a widget has one for a name people reach for, replaces the nearest name.
 */
export function unknownAttributeMessage(attr: string, tag: string, known: readonly string[], hints: Readonly<Record<string, string>> = {}): string {
  // A name far longer than any valid one is nobody's near miss (and the distance is quadratic).
  const nearest = attr.length <= NEAR_MISS_MAX_LENGTH ? nearestAttribute(attr, known) : null;
  const hint = Object.hasOwn(hints, attr) ? hints[attr] : nearest;
  return `${clip(attr)} is not an attribute of <${tag}>${hint ? ` (did you mean ${hint}?)` : ''}; ignored.`;
}
