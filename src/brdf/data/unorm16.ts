/**
 * The tables PBR Lab ships as data (src/brdf/data/): 16-bit unsigned normalised integers,
 * little-endian, v = word / 65535 for values in [0, 1]. Quantisation error at most
 * 0.5 / 65535 = 7.6e-6. Half floats take the same two bytes but have 11 significant bits: in
 * [0.5, 1), where most of these tables lie, their spacing is 2^-11, an error of up to 2.4e-4,
 * over the 2e-4 the tables must keep (tests/unit/brdf/tables.test.ts measures both).
 */

/** The largest word: 1.0. */
export const UNORM16_MAX = 65535;
/** The largest error of a value in [0, 1] stored as unorm16 (half a step). */
export const UNORM16_MAX_ERROR = 0.5 / UNORM16_MAX;

/**
 * Second differences along rows of `rowLength` words, modulo 2^16 (the first two words of a row
 * kept as they are): smooth tables become mostly small numbers, which gzip packs twice as tight
 * (the energy tables: 13.4 kB gzipped as words, 7.3 kB as second differences). Lossless.
 */
export function rowDifferences(words: Uint16Array, rowLength: number): Uint16Array {
  const out = new Uint16Array(words.length);
  for (let i = 0; i < words.length; i++) {
    const k = i % rowLength;
    const predicted = k === 0 ? 0 : k === 1 ? words[i - 1]! : 2 * words[i - 1]! - words[i - 2]!;
    out[i] = (words[i]! - predicted) & 0xffff;
  }
  return out;
}

/** Inverse of rowDifferences. */
export function rowSums(differences: Uint16Array, rowLength: number): Uint16Array {
  const out = new Uint16Array(differences.length);
  for (let i = 0; i < differences.length; i++) {
    const k = i % rowLength;
    const predicted = k === 0 ? 0 : k === 1 ? out[i - 1]! : 2 * out[i - 1]! - out[i - 2]!;
    out[i] = (differences[i]! + predicted) & 0xffff;
  }
  return out;
}

/** Values in [0, 1] (clamped) -> unorm16 words. */
export function unorm16Words(values: ArrayLike<number>): Uint16Array {
  return Uint16Array.from({ length: values.length }, (_, i) => Math.round(Math.min(1, Math.max(0, values[i]!)) * UNORM16_MAX));
}

/** Words -> little-endian bytes. */
export function wordBytes(words: Uint16Array): Uint8Array {
  const bytes = new Uint8Array(words.length * 2);
  const view = new DataView(bytes.buffer);
  for (let i = 0; i < words.length; i++) view.setUint16(2 * i, words[i]!, true);
  return bytes;
}

/** Little-endian bytes -> words. */
export function bytesToWords(bytes: Uint8Array): Uint16Array {
  const view = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  return Uint16Array.from({ length: bytes.byteLength >> 1 }, (_, i) => view.getUint16(2 * i, true));
}

/** Unorm16 words -> values in [0, 1]. */
export function wordValues(words: Uint16Array): Float64Array {
  return Float64Array.from(words, (w) => w / UNORM16_MAX);
}

/** Base64 (what a generated module holds) -> bytes; atob is in browsers, workers and Node >= 16. */
export function bytesOfBase64(text: string): Uint8Array {
  const binary = atob(text);
  const bytes = new Uint8Array(binary.length);
  for (let i = 0; i < binary.length; i++) bytes[i] = binary.charCodeAt(i);
  return bytes;
}

/** Bytes -> base64 (for the generators). */
export function base64OfBytes(bytes: Uint8Array): string {
  let binary = '';
  for (let i = 0; i < bytes.length; i += 0x8000) binary += String.fromCharCode(...bytes.subarray(i, i + 0x8000));
  return btoa(binary);
}
