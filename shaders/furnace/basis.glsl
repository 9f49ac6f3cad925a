// An orthonormal basis (t, b, n) around a unit normal, continuous except at n.z = 0 sign flips:
// Duff, Burgess, Christensen, Hery, Kensler, Liani, Villemin 2017, "Building an Orthonormal
// Basis, Revisited", JCGT 6(1), listing 3. Twin of orthonormalBasis in src/gl/furnace-estimator.ts.

// #region orthonormalBasis
mat3 orthonormalBasis(vec3 n) {
  float s = n.z >= 0.0 ? 1.0 : -1.0;
  float a = -1.0 / (s + n.z);
  float b = n.x * n.y * a;
  vec3 t = vec3(1.0 + s * n.x * n.x * a, s * b, -s * n.x);
  vec3 bt = vec3(b, s + n.y * n.y * a, -n.y);
  return mat3(t, bt, n); // columns: local (x, y, z) -> world
}
// #endregion orthonormalBasis
