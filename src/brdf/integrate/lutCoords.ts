import { MIN_ROUGHNESS, TABLE_MIN_NDOTV } from '../constants';

/**
 * The node layout of the split-sum (DFG) tables and how a lookup reads them: column i of an N x N
 * table holds n.v = i / (N - 1), row j roughness j / (N - 1), so both ends are nodes, not half a
 * texel inside them, and a lookup interpolates bilinearly between the nodes. Twin of
 * shaders/brdf/integrate/lutCoords.glsl (tableNdotV, tableRoughness, dfgLookup), whose dfgLutUv
 * puts a texture read on these nodes: u (N - 1) / N + 0.5 / N (the remap three.js uses for its
 * LTC tables, src/renderers/shaders/ShaderChunk/lights_physical_pars_fragment.glsl.js, LTC_Uv).
 */

/** The n.v of table column i: i / (size - 1), floored at TABLE_MIN_NDOTV (the BRDF is 0 at n.v = 0). */
export function tableNdotV(i: number, size: number): number {
  return Math.max(i / (size - 1), TABLE_MIN_NDOTV);
}

/** The roughness of table row j: j / (size - 1), floored at MIN_ROUGHNESS (alphaFromRoughness floors there too). */
export function tableRoughness(j: number, size: number): number {
  return Math.max(j / (size - 1), MIN_ROUGHNESS);
}

/**
 * Where x in [0, 1] falls on an axis of n nodes k / (n - 1): the nodes below and above it and the
 * fraction between them, clamped to the edges. The weights a bilinear texture read at dfgLutUv's
 * coordinate gives the two texels.
 */
export function nodeAxis(x: number, n: number): [number, number, number] {
  const p = Math.min(1, Math.max(0, x)) * (n - 1);
  const i0 = Math.min(n - 2, Math.floor(p));
  return [i0, i0 + 1, p - i0];
}

/**
 * A size x size table of nodes at (n.v, roughness), bilinear between them: what the GPU's
 * filtered read at dfgLutUv returns (twin of dfgLookup, lutCoords.glsl). `nodes` holds `channels`
 * values per node, row j (roughness) after row j - 1, as splitSumTable lays them out.
 */
export function dfgLookup(nodes: ArrayLike<number>, size: number, NdotV: number, roughness: number, channels = 2): number[] {
  const [i0, i1, fx] = nodeAxis(NdotV, size);
  const [j0, j1, fy] = nodeAxis(roughness, size);
  const at = (i: number, j: number, c: number) => nodes[(j * size + i) * channels + c]!;
  const out: number[] = [];
  for (let c = 0; c < channels; c++) {
    out.push((at(i0, j0, c) * (1 - fx) + at(i1, j0, c) * fx) * (1 - fy) + (at(i0, j1, c) * (1 - fx) + at(i1, j1, c) * fx) * fy);
  }
  return out;
}
