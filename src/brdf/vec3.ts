/** Small float64 vector helpers for the reference BRDF. */
export type Vec3 = readonly [number, number, number];

export const dot = (a: Vec3, b: Vec3): number => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
export const add = (a: Vec3, b: Vec3): Vec3 => [a[0] + b[0], a[1] + b[1], a[2] + b[2]];
export const scale = (a: Vec3, s: number): Vec3 => [a[0] * s, a[1] * s, a[2] * s];
export const cross = (a: Vec3, b: Vec3): Vec3 => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
export const lengthSq = (a: Vec3): number => dot(a, a);

/** a / |a|, or null when |a| is zero or not finite (the caller decides what that means). */
export function normalize(a: Vec3): Vec3 | null {
  const len = Math.sqrt(lengthSq(a));
  return len > 0 && Number.isFinite(len) ? scale(a, 1 / len) : null;
}

/** a (1 - t) + b t: exact at both ends (mix(0.04, 1, 1) is exactly 1, so a white metal has F = 1). */
export const mix = (a: number, b: number, t: number): number => a * (1 - t) + b * t;
export const clamp = (x: number, lo: number, hi: number): number => Math.min(hi, Math.max(lo, x));

/** Reflect the direction `v` (pointing away from the surface) about the unit normal `h`. */
export const reflect = (v: Vec3, h: Vec3): Vec3 => {
  const k = 2 * dot(v, h);
  return [k * h[0] - v[0], k * h[1] - v[1], k * h[2] - v[2]];
};
