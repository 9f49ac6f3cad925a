/**
 * Integer building blocks of the progressive Monte Carlo estimators, and a seeded PRNG. Twin of
 * shaders/brdf/integrate/random.glsl (sobol2Bits, pcgHash; same names, same bits).
 */

/** PCG's LCG multiplier and increment and its output multiplier (Jarzynski and Olano 2020, pcg()). */
export const PCG_MULTIPLIER = 747796405;
export const PCG_INCREMENT = 2891336453;
export const PCG_OUTPUT_MULTIPLIER = 277803737;

/**
 * Sobol' dimension 2 as 32 bits (Sobol' 1967, "On the distribution of points in a cube and the
 * approximate evaluation of integrals"; Kollig and Keller 2002, "Efficient Multidimensional
 * Sampling", Sobol2()): with the van der Corput radical inverse (radicalInverseBase2,
 * hammersley.ts) as dimension 1, a (0, 2)-sequence. Direction numbers
 * v_k = v_{k-1} ^ (v_{k-1} >> 1) (column k of Pascal's triangle mod 2).
 */
export function sobol2Bits(index: number): number {
  const i = index >>> 0;
  let r = 0;
  let v = 0x80000000; // column b of the generator matrix (Pascal's triangle mod 2)
  for (let b = 0; b < 32; b++) {
    if ((i >>> b) & 1) r = (r ^ v) >>> 0;
    v = (v ^ (v >>> 1)) >>> 0;
  }
  return r;
}

/** PCG hash (Jarzynski and Olano 2020, "Hash Functions for GPU Rendering", JCGT 9(3), pcg()). */
export function pcgHash(v: number): number {
  const state = (Math.imul(v >>> 0, PCG_MULTIPLIER) + PCG_INCREMENT) >>> 0;
  const word = Math.imul(((state >>> ((state >>> 28) + 4)) ^ state) >>> 0, PCG_OUTPUT_MULTIPLIER) >>> 0;
  return ((word >>> 22) ^ word) >>> 0;
}

/**
 * A small seeded PRNG (Mulberry32, Tommy Ettinger 2017, public domain) for tests and stochastic
 * estimators: the same seed gives the same sequence on every machine. TS only (no shader draws
 * from it).
 */
export function mulberry32(seed: number): () => number {
  let a = seed >>> 0;
  return () => {
    a = (a + 0x6d2b79f5) >>> 0;
    let t = a;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}
