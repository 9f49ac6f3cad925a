// Progressive quasi-random points for the furnace's ground truth, one independent scramble per
// pixel. Twin of furnaceScrambleKeys and furnacePoint in src/gl/furnace/estimator.ts (whose
// sobol2Bits and pcgHash are src/brdf/integrate/random.ts).
// - Points: the first two dimensions of Sobol's sequence, (van der Corput, Sobol' dimension 2),
//   a (0, 2)-sequence (sobol2Bits and pcgHash: brdf/integrate/random.glsl).
// - Scramble: random digit scrambling, an XOR of each coordinate's bits with a per-pixel key,
//   keeps that net property (Kollig and Keller 2002, "Efficient Multidimensional Sampling",
//   sec. 2.3) and turns the shared error pattern of unscrambled points into independent
//   per-pixel noise. The van der Corput coordinate is radicalInverseBase2(i ^ k): bit reversal
//   is linear over XOR, so that equals the radical inverse of i XOR reverse(k), a digit scramble.
// - Keys: the PCG hash of the pixel index.
#include "brdf/integrate/hammersley.glsl"
#include "brdf/integrate/random.glsl"

uvec2 furnaceScrambleKeys(ivec2 p, int width) {
  uint k1 = pcgHash(uint(p.y * width + p.x));
  return uvec2(k1, pcgHash(k1));
}

// Point i in [0, 1)^2. The Sobol coordinate keeps SOBOL_BITS bits, so that float() is exact and < 1.
// SOBOL_BITS is a generated define (src/gl/core/glslConstants.ts) from src/gl/furnace/estimator.ts.
vec2 furnacePoint(uint i, uvec2 keys) {
  float u1 = radicalInverseBase2(i ^ keys.x);
  float u2 = float((sobol2Bits(i) ^ keys.y) >> uint(32 - SOBOL_BITS)) / exp2(float(SOBOL_BITS));
  return vec2(u1, u2);
}
