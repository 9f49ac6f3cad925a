// Progressive quasi-random points for the furnace's ground truth, one independent scramble per
// pixel. Twin of src/gl/furnace-estimator.ts (sobol2Bits, pcgHash, furnaceScrambleKeys,
// furnacePoint).
// - Points: the first two dimensions of Sobol's sequence, (van der Corput, Sobol' dimension 2),
//   a (0, 2)-sequence: every prefix of 2^m points is a (0, m, 2)-net, so the estimate is well
//   stratified after any power-of-two number of samples, not only at the end (Sobol' 1967,
//   "On the distribution of points in a cube and the approximate evaluation of integrals";
//   dimension 2 as in Kollig and Keller 2002, "Efficient Multidimensional Sampling", Sobol2()).
// - Scramble: random digit scrambling, an XOR of each coordinate's bits with a per-pixel key,
//   keeps that net property (Kollig and Keller 2002, sec. 2.3) and turns the shared error pattern
//   of unscrambled points into independent per-pixel noise. The van der Corput coordinate is
//   radicalInverseBase2(i ^ k): bit reversal is linear over XOR, so that equals the radical
//   inverse of i XOR reverse(k), a digit scramble.
// - Keys: the PCG hash (Jarzynski and Olano 2020, "Hash Functions for GPU Rendering", JCGT 9(3),
//   pcg()) of the pixel index.
#include "brdf/integrate/hammersley.glsl"

// #region sobol2
uint sobol2Bits(uint index) {
  uint r = 0u;
  uint v = 0x80000000u; // column b of the generator matrix (Pascal's triangle mod 2)
  for (int b = 0; b < 32; b++) {
    if (((index >> uint(b)) & 1u) != 0u) r ^= v;
    v ^= v >> 1u;
  }
  return r;
}
// #endregion sobol2

// PCG_* and SOBOL_BITS are generated from src/gl/furnace-estimator.ts (src/gl/furnace.ts).
uint pcgHash(uint v) {
  uint state = v * PCG_MULTIPLIER + PCG_INCREMENT;
  uint word = ((state >> ((state >> 28u) + 4u)) ^ state) * PCG_OUTPUT_MULTIPLIER;
  return (word >> 22u) ^ word;
}

uvec2 furnaceScrambleKeys(ivec2 p, int width) {
  uint k1 = pcgHash(uint(p.y * width + p.x));
  return uvec2(k1, pcgHash(k1));
}

// Point i in [0, 1)^2. The Sobol coordinate keeps SOBOL_BITS bits, so that float() is exact and < 1.
vec2 furnacePoint(uint i, uvec2 keys) {
  float u1 = radicalInverseBase2(i ^ keys.x);
  float u2 = float((sobol2Bits(i) ^ keys.y) >> uint(32 - SOBOL_BITS)) / exp2(float(SOBOL_BITS));
  return vec2(u1, u2);
}
