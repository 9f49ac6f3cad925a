import type { Vec3 } from '../vec3';

/**
 * Orthonormal basis (t, b, n) around a unit normal n, continuous except at n.z = 0 sign flips and
 * with no branch on a degenerate cross product: Duff, Burgess, Christensen, Hery, Kensler, Liani,
 * Villemin 2017, "Building an Orthonormal Basis, Revisited", JCGT 6(1), listing 3. Twin of
 * orthonormalBasis in shaders/brdf/integrate/basis.glsl.
 */
export function orthonormalBasis(n: Vec3): [Vec3, Vec3, Vec3] {
  const s = n[2] >= 0 ? 1 : -1;
  const a = -1 / (s + n[2]);
  const b = n[0] * n[1] * a;
  return [[1 + s * n[0] * n[0] * a, s * b, -s * n[0]], [b, s + n[1] * n[1] * a, -n[1]], n];
}
