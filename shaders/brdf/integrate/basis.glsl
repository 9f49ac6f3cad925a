// An orthonormal basis (t, b, n) around a unit normal, continuous except at n.z = 0 sign flips,
// with no branch on a degenerate cross product: Duff, Burgess, Christensen, Hery, Kensler, Liani,
// Villemin 2017, "Building an Orthonormal Basis, Revisited", JCGT 6(1), listing 3. Twin of
// orthonormalBasis in src/brdf/integrate/basis.ts. Used by the furnace's ground truth and every
// IBL pass (toWorld in shaders/ibl/common.glsl).

// #region orthonormalBasis
void orthonormalBasis(vec3 n, out vec3 t, out vec3 b) {
  float s = n.z >= 0.0 ? 1.0 : -1.0;
  float a = -1.0 / (s + n.z);
  float c = n.x * n.y * a;
  t = vec3(1.0 + s * n.x * n.x * a, s * c, -s * n.x);
  b = vec3(c, s + n.y * n.y * a, -n.y);
}

// The same basis as a matrix, columns (t, b, n): local (x, y, z) -> world.
mat3 orthonormalBasis(vec3 n) {
  vec3 t, b;
  orthonormalBasis(n, t, b);
  return mat3(t, b, n);
}
// #endregion orthonormalBasis
