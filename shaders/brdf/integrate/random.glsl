// Integer building blocks of the progressive Monte Carlo estimators (the furnace's ground truth,
// shaders/furnace/sequence.glsl; the IBL ground truth and reference, shaders/ibl/rotatedSobol.glsl).
// Twin of sobol2Bits and pcgHash in src/brdf/integrate/random.ts.
// - sobol2Bits: dimension 2 of Sobol's sequence as 32 bits (Sobol' 1967, "On the distribution
//   of points in a cube and the approximate evaluation of integrals"; as in Kollig and Keller
//   2002, "Efficient Multidimensional Sampling", Sobol2()): with the van der Corput radical
//   inverse (radicalInverseBase2, hammersley.glsl) as dimension 1, a (0, 2)-sequence, so every
//   prefix of 2^m points is a (0, m, 2)-net and a progressive estimate is well stratified after
//   any power-of-two number of samples (Hammersley's i / N needs N fixed in advance). Direction
//   numbers v_k = v_{k-1} ^ (v_{k-1} >> 1) (column k of Pascal's triangle mod 2).
// - pcgHash: Jarzynski and Olano 2020, "Hash Functions for GPU Rendering", JCGT 9(3), pcg().
//   PCG_* are generated defines (src/gl/core/glslConstants.ts) from the constants of
//   src/brdf/integrate/random.ts.
#include "brdf/integrate/hammersley.glsl"

// #region sobol2
// Stops after the highest set bit of index: the same bits as the twin's 32 steps, which only
// advance v past there.
uint sobol2Bits(uint index) {
  uint r = 0u;
  uint v = 0x80000000u; // column b of the generator matrix (Pascal's triangle mod 2)
  for (uint k = index; k != 0u; k >>= 1u) {
    if ((k & 1u) != 0u) r ^= v;
    v ^= v >> 1u;
  }
  return r;
}
// #endregion sobol2

uint pcgHash(uint v) {
  uint state = v * PCG_MULTIPLIER + PCG_INCREMENT;
  uint word = ((state >> ((state >> 28u) + 4u)) ^ state) * PCG_OUTPUT_MULTIPLIER;
  return (word >> 22u) ^ word;
}
