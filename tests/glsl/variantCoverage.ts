/**
 * Which material variants the GLSL checks compile. The full product of every choice is about a
 * million programs, so: every combination of the model choices (geometry x Fresnel x diffuse x
 * multi-scatter) with both shadings and both precisions, plus a pairwise covering set over every
 * field of MaterialVariant (every value of every field appears together with every value of
 * every other field at least once). Preprocessor branches in these shaders interact at most in
 * pairs (a debug view with a term switch, a mistake with a model), which pairwise covers.
 */
import type { MaterialVariant } from '../../src/gl/material/variants';
import { DEBUG_VIEWS, NORMAL_MAP_MODES, PRECISIONS, SHADINGS, SURFACES, makeVariant, variantKey } from '../../src/gl/material/variants';
import { DIFFUSE_MODELS, FRESNEL_MODELS, GEOMETRY_MODELS } from '../../src/brdf/index';

type Setter = (v: MaterialVariant, value: unknown) => void;
interface Dimension {
  name: string;
  values: readonly unknown[];
  set: Setter;
}

const bool = [false, true] as const;
export const DIMENSIONS: readonly Dimension[] = [
  { name: 'geometry', values: GEOMETRY_MODELS, set: (v, x) => (v.geometry = x as MaterialVariant['geometry']) },
  { name: 'fresnel', values: FRESNEL_MODELS, set: (v, x) => (v.fresnel = x as MaterialVariant['fresnel']) },
  { name: 'diffuse', values: DIFFUSE_MODELS, set: (v, x) => (v.diffuse = x as MaterialVariant['diffuse']) },
  { name: 'multiScatter', values: bool, set: (v, x) => (v.multiScatter = x as boolean) },
  { name: 'terms.D', values: bool, set: (v, x) => (v.terms.D = x as boolean) },
  { name: 'terms.G', values: bool, set: (v, x) => (v.terms.G = x as boolean) },
  { name: 'terms.F', values: bool, set: (v, x) => (v.terms.F = x as boolean) },
  { name: 'terms.diffuse', values: bool, set: (v, x) => (v.terms.diffuse = x as boolean) },
  { name: 'terms.specular', values: bool, set: (v, x) => (v.terms.specular = x as boolean) },
  { name: 'debugView', values: DEBUG_VIEWS, set: (v, x) => (v.debugView = x as MaterialVariant['debugView']) },
  { name: 'shading', values: SHADINGS, set: (v, x) => (v.shading = x as MaterialVariant['shading']) },
  { name: 'precision', values: PRECISIONS, set: (v, x) => (v.precision = x as MaterialVariant['precision']) },
  { name: 'mistakes.linearRoughness', values: bool, set: (v, x) => (v.mistakes.linearRoughness = x as boolean) },
  { name: 'mistakes.noFresnel', values: bool, set: (v, x) => (v.mistakes.noFresnel = x as boolean) },
  { name: 'mistakes.zeroF0', values: bool, set: (v, x) => (v.mistakes.zeroF0 = x as boolean) },
  { name: 'mistakes.bakedLighting', values: bool, set: (v, x) => (v.mistakes.bakedLighting = x as boolean) },
  { name: 'mistakes.normalMap', values: NORMAL_MAP_MODES, set: (v, x) => (v.mistakes.normalMap = x as MaterialVariant['mistakes']['normalMap']) },
  { name: 'surface', values: SURFACES, set: (v, x) => (v.surface = x as MaterialVariant['surface']) },
];

/** Greedy pairwise covering (AETG-style, deterministic): rows of value indices, one per dimension. */
export function pairwiseRows(sizes: readonly number[]): number[][] {
  const key = (i: number, a: number, j: number, b: number) => `${i}:${a}|${j}:${b}`;
  const uncovered = new Set<string>();
  for (let i = 0; i < sizes.length; i++)
    for (let j = i + 1; j < sizes.length; j++)
      for (let a = 0; a < sizes[i]!; a++) for (let b = 0; b < sizes[j]!; b++) uncovered.add(key(i, a, j, b));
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
  DIMENSIONS.forEach((d, i) => d.set(v, d.values[row[i]!]));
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
