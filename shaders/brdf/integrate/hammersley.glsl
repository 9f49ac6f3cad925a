// The Hammersley point set (i / n, radical inverse of i in base 2). Twin of
// src/brdf/integrate/hammersley.ts. Hammersley and Handscomb 1964, "Monte Carlo Methods",
// sec. 3.4; bit reversal as in Karis 2013, "Real Shading in Unreal Engine 4" (Hammersley()).
// ESSL 3.00 has no bitfieldReverse (that is ESSL 3.10), so the bits are swapped by hand.

// #region hammersley
float radicalInverseBase2(uint i) {
  uint bits = (i << 16u) | (i >> 16u);
  bits = ((bits & 0x55555555u) << 1u) | ((bits & 0xaaaaaaaau) >> 1u);
  bits = ((bits & 0x33333333u) << 2u) | ((bits & 0xccccccccu) >> 2u);
  bits = ((bits & 0x0f0f0f0fu) << 4u) | ((bits & 0xf0f0f0f0u) >> 4u);
  bits = ((bits & 0x00ff00ffu) << 8u) | ((bits & 0xff00ff00u) >> 8u);
  return float(bits) / 4294967296.0;
}

vec2 hammersley(int i, int n) {
  return vec2(float(i) / float(n), radicalInverseBase2(uint(i)));
}
// #endregion hammersley
