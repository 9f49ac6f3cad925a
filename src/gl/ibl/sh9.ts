/**
 * Nine-coefficient spherical-harmonic irradiance (Ramamoorthi and Hanrahan 2001, "An Efficient
 * Representation for Irradiance Environment Maps"). The projection runs here, in float64, over
 * every texel of the equirect (each weighted by its exact solid angle); shaders/ibl/sh9.glsl
 * evaluates the result. Order: 00, 1-1, 10, 11, 2-2, 2-1, 20, 21, 22, world axes (y up).
 */
import type { Vec3 } from '../../brdf/index';
import { SH_A0, SH_A1, SH_A2, SH_K00, SH_K1, SH_K2, SH_K20, SH_K22 } from './constants';
import { texelDirection, texelSolidAngle, type EquirectImage } from './equirect';

/** The nine real SH basis functions at a unit direction (eq. 3 of the paper). */
export function shBasis(d: Vec3): number[] {
  const [x, y, z] = d;
  return [SH_K00, SH_K1 * y, SH_K1 * z, SH_K1 * x, SH_K2 * x * y, SH_K2 * y * z, SH_K20 * (3 * z * z - 1), SH_K2 * x * z, SH_K22 * (x * x - y * y)];
}

/** Band of coefficient k (0, 1 1 1, 2 2 2 2 2). */
const BAND = [0, 1, 1, 1, 2, 2, 2, 2, 2] as const;
const A = [SH_A0, SH_A1, SH_A2] as const;

/** L_lm = integral L(w) Y_lm(w) dw (eq. 2), as a sum over texels: nine RGB triples. */
export function projectSH9(image: EquirectImage): Vec3[] {
  const out: [number, number, number][] = Array.from({ length: 9 }, () => [0, 0, 0] as [number, number, number]);
  for (let j = 0; j < image.height; j++) {
    const omega = texelSolidAngle(j, image.width, image.height);
    for (let i = 0; i < image.width; i++) {
      const k = (j * image.width + i) * 4;
      const Y = shBasis(texelDirection(image, i, j));
      const r = image.data[k]! * omega;
      const g = image.data[k + 1]! * omega;
      const b = image.data[k + 2]! * omega;
      for (let c = 0; c < 9; c++) {
        const y = Y[c]!;
        const o = out[c]!;
        o[0] += r * y;
        o[1] += g * y;
        o[2] += b * y;
      }
    }
  }
  return out;
}

/** E_lm = A_l L_lm (eq. 7), A0 = pi, A1 = 2 pi / 3, A2 = pi / 4 (eq. 9): irradiance coefficients. */
export function irradianceCoefficients(L: readonly Vec3[]): Vec3[] {
  return L.map((c, k) => {
    const a = A[BAND[k]!]!;
    return [c[0] * a, c[1] * a, c[2] * a] as Vec3;
  });
}

/** E(n) = sum E_lm Y_lm(n) (eq. 10), the twin of shIrradiance in shaders/ibl/sh9.glsl. */
export function shIrradiance(E: readonly Vec3[], n: Vec3): Vec3 {
  const Y = shBasis(n);
  const out: [number, number, number] = [0, 0, 0];
  for (let c = 0; c < 9; c++) {
    out[0] += E[c]![0] * Y[c]!;
    out[1] += E[c]![1] * Y[c]!;
    out[2] += E[c]![2] * Y[c]!;
  }
  return out;
}
