// Seeded, deterministic sample points for the progressive ground truth.
// - pcgHash: Jarzynski and Olano 2020, "Hash Functions for GPU Rendering", JCGT 9(3), the PCG
//   hash (sec. 2, listing "pcg"): a per-pixel seed, hence a per-pixel Cranley-Patterson rotation.
// - sobol2D: the first two dimensions of the Sobol sequence (Sobol 1967): the van der Corput
//   radical inverse and the second dimension from direction numbers v_k = v_{k-1} ^ (v_{k-1} >> 1).
//   A (0, 2)-sequence: every prefix of length 2^k is stratified, so a progressive estimate is
//   well distributed at every sample count (Hammersley's i / N needs N fixed in advance).
#include "brdf/integrate/hammersley.glsl"

uint pcgHash(uint v) {
  uint state = v * 747796405u + 2891336453u;
  uint word = ((state >> ((state >> 28u) + 4u)) ^ state) * 277803737u;
  return (word >> 22u) ^ word;
}

float sobolSecondDimension(uint i) {
  uint v = 1u << 31u;
  uint r = 0u;
  for (uint k = i; k != 0u; k >>= 1u) {
    if ((k & 1u) != 0u) r ^= v;
    v ^= v >> 1u;
  }
  return float(r) / 4294967296.0;
}

vec2 sobol2D(uint i) {
  return vec2(radicalInverseBase2(i), sobolSecondDimension(i));
}

// A rotation in [0, 1)^2 drawn from a seed.
vec2 rotationFromSeed(uint seed) {
  uint a = pcgHash(seed);
  uint b = pcgHash(a ^ 0x9e3779b9u);
  return vec2(float(a), float(b)) / 4294967296.0;
}
