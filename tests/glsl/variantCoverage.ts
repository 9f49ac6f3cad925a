/**
 * Which material variants the GLSL checks compile. The full product of every choice is about a
 * million programs, so: every combination of the model choices (geometry x Fresnel x diffuse x
 * multi-scatter) with both shadings and both precisions, plus a pairwise covering set over every
 * field of MaterialVariant (every value of every field appears together with every value of
 * every other field at least once). Preprocessor branches in these shaders interact at most in
 * pairs (a debug view with a term switch, a mistake with a model), which pairwise covers.
 */
import type { MaterialVariant } from '../../src/gl/material/variants';
import { PRECISIONS, SHADINGS, VARIANT_ROWS, makeVariant, rowValues, variantKey } from '../../src/gl/material/variants';
import { DIFFUSE_MODELS, FRESNEL_MODELS, GEOMETRY_MODELS } from '../../src/brdf/index';

interface Dimension {
  name: string;
  values: readonly unknown[];
  set: (v: MaterialVariant, value: unknown) => void;
}

const bool = [false, true] as const;
/** One dimension per row of the variant table (src/state/material.ts VARIANT_TABLE): a new row is covered with no edit here. */
export const DIMENSIONS: readonly Dimension[] = VARIANT_ROWS.map((row) => ({
  name: row.param.name,
  values: rowValues(row),
  set: (v, x) => ((v as unknown as Record<string, unknown>)[row.param.name] = x),
}));

/** Greedy pairwise covering (AETG-style, deterministic): rows of value indices, one per dimension. */
export function pairwiseRows(sizes: readonly number[]): number[][] {
  const key = (i: number, a: number, j: number, b: number) => `${i}:${a}|${j}:${b}`;
  const uncovered = new Set<string>();
  for (let i = 0; i < sizes.length; i++)
    for (let j = i + 1; j < sizes.length; j++) for (let a = 0; a < sizes[i]!; a++) for (let b = 0; b < sizes[j]!; b++) uncovered.add(key(i, a, j, b));
  const rows: number[][] = [];
  while (uncovered.size > 0) {
    const [first] = uncovered;
    const m = /^(\d+):(\d+)\|(\d+):(\d+)$/.exec(first!)!;
    const row: (number | undefined)[] = sizes.map(() => undefined);
    row[Number(m[1])] = Number(m[2]);
    row[Number(m[3])] = Number(m[4]);
    for (let d = 0; d < sizes.length; d++) {
      if (row[d] !== undefined) continue;
      let best = 0;
      let bestGain = -1;
      for (let a = 0; a < sizes[d]!; a++) {
        let gain = 0;
        for (let e = 0; e < sizes.length; e++) {
          const b = row[e];
          if (b === undefined || e === d) continue;
          if (uncovered.has(e < d ? key(e, b, d, a) : key(d, a, e, b))) gain++;
        }
        if (gain > bestGain) [best, bestGain] = [a, gain];
      }
      row[d] = best;
    }
    const full = row as number[];
    for (let i = 0; i < full.length; i++) for (let j = i + 1; j < full.length; j++) uncovered.delete(key(i, full[i]!, j, full[j]!));
    rows.push(full);
  }
  return rows;
}

function variantOfRow(row: readonly number[]): MaterialVariant {
  const v = makeVariant();
  DIMENSIONS.forEach((d, i) => {
    d.set(v, d.values[row[i]!]);
  });
  return v;
}

/** The variants the checks compile, deduplicated by variantKey. */
export function coveredVariants(): MaterialVariant[] {
  const out = new Map<string, MaterialVariant>();
  const add = (v: MaterialVariant) => out.set(variantKey(v), v);
  for (const geometry of GEOMETRY_MODELS)
    for (const fresnel of FRESNEL_MODELS)
      for (const diffuse of DIFFUSE_MODELS)
        for (const multiScatter of bool)
          for (const shading of SHADINGS)
            for (const precision of PRECISIONS) add(makeVariant({ geometry, fresnel, diffuse, multiScatter, shading, precision }));
  for (const row of pairwiseRows(DIMENSIONS.map((d) => d.values.length))) add(variantOfRow(row));
  return [...out.values()];
}
