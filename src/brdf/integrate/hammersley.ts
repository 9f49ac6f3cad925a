/**
 * The Hammersley point set: (i / n, radical inverse of i in base 2).
 * Hammersley and Handscomb 1964, "Monte Carlo Methods", sec. 3.4 (van der Corput sequence);
 * bit reversal as in Karis 2013, "Real Shading in Unreal Engine 4" (Hammersley()). Twin of
 * shaders/brdf/integrate/hammersley.glsl.
 */
export function radicalInverseBase2(i: number): number {
  let bits = i >>> 0;
  bits = ((bits << 16) | (bits >>> 16)) >>> 0;
  bits = (((bits & 0x55555555) << 1) | ((bits & 0xaaaaaaaa) >>> 1)) >>> 0;
  bits = (((bits & 0x33333333) << 2) | ((bits & 0xcccccccc) >>> 2)) >>> 0;
  bits = (((bits & 0x0f0f0f0f) << 4) | ((bits & 0xf0f0f0f0) >>> 4)) >>> 0;
  bits = (((bits & 0x00ff00ff) << 8) | ((bits & 0xff00ff00) >>> 8)) >>> 0;
  return bits / 4294967296;
}

/** Point i of an n-point Hammersley set in [0, 1)^2. */
export function hammersley(i: number, n: number): [number, number] {
  return [i / n, radicalInverseBase2(i)];
}
