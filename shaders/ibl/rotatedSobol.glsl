// Seeded, deterministic sample points for the progressive ground truth.
// - pcgHash (brdf/integrate/random.glsl): a per-pixel seed, hence a per-pixel Cranley-Patterson
//   rotation.
// - sobol2D: the first two dimensions of the Sobol sequence (Sobol 1967): the van der Corput
//   radical inverse and the second dimension (sobol2Bits, brdf/integrate/random.glsl) as a
//   fraction of 2^32. A (0, 2)-sequence: every prefix of length 2^k is stratified, so a
//   progressive estimate is well distributed at every sample count (Hammersley's i / N needs N
//   fixed in advance).
#include "brdf/integrate/hammersley.glsl"
#include "brdf/integrate/random.glsl"

vec2 sobol2D(uint i) {
  return vec2(radicalInverseBase2(i), float(sobol2Bits(i)) / 4294967296.0);
}

// A rotation in [0, 1)^2 drawn from a seed.
vec2 rotationFromSeed(uint seed) {
  uint a = pcgHash(seed);
  uint b = pcgHash(a ^ 0x9e3779b9u);
  return vec2(float(a), float(b)) / 4294967296.0;
}
