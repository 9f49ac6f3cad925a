/**
 * The split-sum DFG LUT as data: per geometry model a size x size table of (scale, bias, t) at
 * the nodes of splitSumTable (n.v = i / (N - 1), roughness = j / (N - 1), floored at
 * TABLE_MIN_NDOTV and MIN_ROUGHNESS), scale and bias from the float64 quadrature
 * (splitSumQuadrature) and t, the dominant-direction mix, from dominantDirectionMix. Written by
 * `npm run gen:tables` (tests/unit/brdf/dfgLutData.test.ts) into src/brdf/data/dfg-lut-<model>.bin:
 * three planes (scale, bias, t) of unorm16 words, second differences along each row
 * (./unorm16.ts), little-endian. src/gl/lut/dfgLut.ts uploads it instead of drawing the LUT.
 */
import type { GeometryModel } from '../models';
import { splitSumQuadrature } from '../integrate/splitSum';
import { dominantDirectionMix } from '../integrate/dominantDirection';
import { tableNdotV, tableRoughness } from '../integrate/lutCoords';
import { bytesToWords, rowDifferences, rowSums, unorm16Words, wordBytes, wordValues } from './unorm16';

/** The shipped table's side (the page's LUT size, DFG_LUT_DEFAULT_SIZE in src/gl/lut/dfgLut.ts). */
export const DFG_LUT_TABLE_SIZE = 128;
/** scale, bias, t. */
export const DFG_LUT_CHANNELS = 3;

export function dfgLutFileName(geometry: GeometryModel): string {
  return `dfg-lut-${geometry}.bin`;
}

/** The exact (scale, bias, t) of texel (i, j). */
export function dfgLutTexel(i: number, j: number, geometry: GeometryModel): [number, number, number] {
  const mu = tableNdotV(i, DFG_LUT_TABLE_SIZE);
  const r = tableRoughness(j, DFG_LUT_TABLE_SIZE);
  const model = { geometry };
  const s = splitSumQuadrature(mu, r, model);
  return [s.scale, s.bias, dominantDirectionMix(mu, r, model)];
}

/** Interleaved (scale, bias, t) texels -> the file's bytes. */
export function encodeDfgLut(texels: Float64Array, size = DFG_LUT_TABLE_SIZE): Uint8Array {
  const n = size * size;
  const planes = new Float64Array(n * DFG_LUT_CHANNELS);
  for (let k = 0; k < n; k++) for (let c = 0; c < DFG_LUT_CHANNELS; c++) planes[c * n + k] = texels[k * DFG_LUT_CHANNELS + c]!;
  return wordBytes(rowDifferences(unorm16Words(planes), size));
}

/** The file's bytes -> interleaved (scale, bias, t) texels. */
export function decodeDfgLut(bytes: Uint8Array, size = DFG_LUT_TABLE_SIZE): Float64Array {
  const n = size * size;
  const planes = wordValues(rowSums(bytesToWords(bytes), size));
  if (planes.length !== n * DFG_LUT_CHANNELS) throw new Error(`DFG LUT: ${planes.length} values, expected ${n * DFG_LUT_CHANNELS}`);
  const texels = new Float64Array(n * DFG_LUT_CHANNELS);
  for (let k = 0; k < n; k++) for (let c = 0; c < DFG_LUT_CHANNELS; c++) texels[k * DFG_LUT_CHANNELS + c] = planes[c * n + k]!;
  return texels;
}
