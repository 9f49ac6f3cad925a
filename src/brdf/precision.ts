/**
 * Precision emulation: the shader formulations of the BRDF evaluated with every operation rounded
 * to fp32 (Math.fround) or to IEEE 754 binary16 (half), with or without flush-to-zero of
 * subnormals. SwiftShader runs mediump at fp32, so this is the only place half-precision failures
 * show. The functions mirror the GLSL twins in shaders/brdf operation by operation.
 */
import type { Vec3 } from './vec3';
import type { Material, Model } from './models';
import { resolveModel } from './models';
import { DIELECTRIC_F0, HALF_VECTOR_MIN_LENGTH_SQ, INV_PI, MEDIUMP_FLT_MAX, MIN_ROUGHNESS, MIN_ROUGHNESS_MEDIUMP } from './constants';
import { etaFromF0 } from './F_Dielectric';
import { energyTable, lookupEnergy, lookupEnergyLost } from './integrate/energy';
import type { BrdfValue } from './evaluateBrdf';

export type Precision = 'fp64' | 'fp32' | 'fp16' | 'fp16-ftz';

const HALF_MIN_NORMAL = 2 ** -14;
const HALF_MIN_SUBNORMAL = 2 ** -24;
/** Halfway between the largest half (65504) and 2^16: at or above it, rounding gives infinity. */
const HALF_OVERFLOW = 65520;

function roundHalfEven(x: number): number {
  const f = Math.floor(x);
  const d = x - f;
  if (d > 0.5) return f + 1;
  if (d < 0.5) return f;
  return f % 2 === 0 ? f : f + 1;
}

/** Round to the nearest IEEE half (ties to even); `ftz` flushes subnormals to signed zero. */
export function roundFp16(x: number, ftz = false): number {
  if (!Number.isFinite(x) || x === 0) return x;
  const ax = Math.abs(x);
  if (ax >= HALF_OVERFLOW) return x > 0 ? Infinity : -Infinity;
  let quantum: number;
  if (ax < HALF_MIN_NORMAL) {
    if (ftz) return x > 0 ? 0 : -0;
    quantum = HALF_MIN_SUBNORMAL;
  } else {
    let e = Math.floor(Math.log2(ax));
    if (2 ** e > ax) e--;
    if (2 ** (e + 1) <= ax) e++;
    quantum = 2 ** (e - 10);
  }
  const r = roundHalfEven(ax / quantum) * quantum;
  if (ftz && r < HALF_MIN_NORMAL) return x > 0 ? 0 : -0;
  return x > 0 ? r : -r;
}

export const roundFp32 = (x: number): number => Math.fround(x);

/** The rounding applied after every operation at a precision. */
export function rounder(p: Precision): (x: number) => number {
  switch (p) {
    case 'fp64':
      return (x) => x;
    case 'fp32':
      return roundFp32;
    case 'fp16':
      return (x) => roundFp16(x, false);
    case 'fp16-ftz':
      return (x) => roundFp16(x, true);
  }
}

/** Arithmetic whose every result is rounded, like a GPU at that precision. */
export class Arith {
  readonly r: (x: number) => number;
  readonly half: boolean;
  constructor(readonly precision: Precision) {
    this.r = rounder(precision);
    this.half = precision === 'fp16' || precision === 'fp16-ftz';
  }
  c = (x: number) => this.r(x);
  add = (a: number, b: number) => this.r(a + b);
  sub = (a: number, b: number) => this.r(a - b);
  mul = (a: number, b: number) => this.r(a * b);
  div = (a: number, b: number) => this.r(a / b);
  sqrt = (a: number) => this.r(Math.sqrt(a));
  min = (a: number, b: number) => Math.min(a, b);
  max = (a: number, b: number) => Math.max(a, b);
  /** Filament's saturateMediump: clamp to the largest half in mediump, identity otherwise. */
  saturate = (x: number) => (this.half ? Math.min(x, MEDIUMP_FLT_MAX) : x);
  dot = (a: Vec3, b: Vec3) => this.add(this.add(this.mul(a[0], b[0]), this.mul(a[1], b[1])), this.mul(a[2], b[2]));
  cross = (a: Vec3, b: Vec3): Vec3 => [
    this.sub(this.mul(a[1], b[2]), this.mul(a[2], b[1])),
    this.sub(this.mul(a[2], b[0]), this.mul(a[0], b[2])),
    this.sub(this.mul(a[0], b[1]), this.mul(a[1], b[0])),
  ];
  vec = (a: Vec3): Vec3 => [this.c(a[0]), this.c(a[1]), this.c(a[2])];
  /** normalize as GLSL does, x * inversesqrt(dot(x, x)); null for a zero vector. */
  normalize = (a: Vec3): Vec3 | null => {
    const len2 = this.dot(a, a);
    if (!(len2 > 0) || !Number.isFinite(len2)) return null;
    const inv = this.r(1 / Math.sqrt(len2));
    return [this.mul(a[0], inv), this.mul(a[1], inv), this.mul(a[2], inv)];
  };
}

/** Textbook GGX (Walter et al. 2007, eq. 33): a^2 / (pi ((n.h)^2 (a^2 - 1) + 1)^2). Cancels in fp16. */
export function D_GGX_textbook(A: Arith, NdotH: number, alpha: number): number {
  const a2 = A.mul(alpha, alpha);
  const d = A.add(A.mul(A.mul(NdotH, NdotH), A.sub(a2, 1)), 1);
  return A.saturate(A.div(a2, A.mul(A.mul(d, d), A.c(Math.PI))));
}

/** Lagrange-form GGX (Filament D_GGX): k = a / (|n x h|^2 + (n.h)^2 a^2), D = k^2 / pi. */
export function D_GGX_lagrange(A: Arith, NdotH: number, NxH2: number, alpha: number): number {
  const a = A.mul(NdotH, alpha);
  const k = A.div(alpha, A.add(NxH2, A.mul(a, a)));
  return A.saturate(A.mul(A.mul(k, k), A.c(INV_PI)));
}

function V_emulated(A: Arith, geometry: string, NdotV: number, NdotL: number, alpha: number): number {
  const a2 = A.mul(alpha, alpha);
  if (geometry === 'schlick-ggx') {
    const k = A.mul(alpha, 0.5);
    const gv = A.add(A.mul(NdotV, A.sub(1, k)), k);
    const gl = A.add(A.mul(NdotL, A.sub(1, k)), k);
    return A.div(1, A.mul(4, A.mul(gv, gl)));
  }
  if (geometry === 'smith-separable') {
    const gv = A.add(NdotV, A.sqrt(A.add(a2, A.mul(A.sub(1, a2), A.mul(NdotV, NdotV)))));
    const gl = A.add(NdotL, A.sqrt(A.add(a2, A.mul(A.sub(1, a2), A.mul(NdotL, NdotL)))));
    return A.div(1, A.mul(gv, gl));
  }
  const lv = A.mul(NdotL, A.sqrt(A.add(A.mul(A.mul(NdotV, NdotV), A.sub(1, a2)), a2)));
  const ll = A.mul(NdotV, A.sqrt(A.add(A.mul(A.mul(NdotL, NdotL), A.sub(1, a2)), a2)));
  return A.div(0.5, A.add(lv, ll));
}

function F_Schlick_emulated(A: Arith, VdotH: number, F0: number): number {
  const x = A.sub(1, VdotH);
  const x2 = A.mul(x, x);
  const x5 = A.mul(A.mul(x2, x2), x);
  return A.add(F0, A.mul(A.sub(1, F0), x5));
}

function F_Dielectric_emulated(A: Arith, cosTheta: number, F0: number): number {
  // GLSL has no portable infinity: the twin caps eta at MEDIUMP_FLT_MAX and reads the cap as
  // an infinitely dense medium (F = 1), which moves F by < 6.1e-5 (F0 > 0.99994 only).
  const eta = Math.min(etaFromF0(F0), MEDIUMP_FLT_MAX);
  if (eta >= MEDIUMP_FLT_MAX) return 1;
  const e = A.c(eta);
  const ci = A.min(1, A.max(0, cosTheta));
  const sin2t = A.div(A.sub(1, A.mul(ci, ci)), A.mul(e, e));
  if (sin2t >= 1) return 1;
  const ct = A.sqrt(A.sub(1, sin2t));
  const rPar = A.div(A.sub(A.mul(e, ci), ct), A.add(A.mul(e, ci), ct));
  const rPerp = A.div(A.sub(ci, A.mul(e, ct)), A.add(ci, A.mul(e, ct)));
  return A.mul(0.5, A.add(A.mul(rPar, rPar), A.mul(rPerp, rPerp)));
}

function Fd_Burley_emulated(A: Arith, NdotV: number, NdotL: number, LdotH: number, roughness: number): number {
  const F90 = A.add(0.5, A.mul(A.mul(2, roughness), A.mul(LdotH, LdotH)));
  const s = (c: number) => {
    const x = A.sub(1, c);
    const x2 = A.mul(x, x);
    return A.add(1, A.mul(A.sub(F90, 1), A.mul(A.mul(x2, x2), x)));
  };
  return A.mul(A.mul(s(NdotL), s(NdotV)), A.c(INV_PI));
}

/** The smallest roughness a precision honours: alpha^2 must stay normal in half. */
export function minRoughnessFor(p: Precision): number {
  return p === 'fp16' || p === 'fp16-ftz' ? MIN_ROUGHNESS_MEDIUMP : MIN_ROUGHNESS;
}

/**
 * evaluateBrdf as the shader computes it, at a precision. Same contract: zero below the horizon
 * and for an undefined half vector; mediump clamps D and D V to the largest half.
 */
export function evaluateBrdfEmulated(m: Material, nIn: Vec3, vIn: Vec3, lIn: Vec3, modelIn: Model | undefined, p: Precision): BrdfValue {
  const zero: BrdfValue = { diffuse: [0, 0, 0], specular: [0, 0, 0] };
  const model = resolveModel(modelIn);
  const A = new Arith(p);
  const n = A.normalize(A.vec(nIn));
  const v = A.normalize(A.vec(vIn));
  const l = A.normalize(A.vec(lIn));
  if (!n || !v || !l) return zero;
  const NdotV = A.dot(n, v);
  const NdotL = A.dot(n, l);
  if (!(NdotV > 0) || !(NdotL > 0)) return zero;
  const vl: Vec3 = [A.add(v[0], l[0]), A.add(v[1], l[1]), A.add(v[2], l[2])];
  if (!(A.dot(vl, vl) > A.c(HALF_VECTOR_MIN_LENGTH_SQ))) return zero;
  const h = A.normalize(vl);
  if (!h) return zero;
  const NdotH = A.max(0, A.dot(n, h));
  const VdotH = A.min(1, A.max(0, A.dot(v, h)));
  const LdotH = A.min(1, A.max(0, A.dot(l, h)));
  const nxh = A.cross(n, h);
  const NxH2 = A.dot(nxh, nxh);

  // The floored roughness sets alpha; Burley takes the unfloored perceptual roughness (as the
  // float64 reference does).
  const perceptual = A.c(Math.min(1, Math.max(0, m.roughness)));
  const roughness = A.c(Math.min(1, Math.max(minRoughnessFor(p), m.roughness)));
  const alpha = A.mul(roughness, roughness); // alphaFromRoughness (roughness.glsl) in A's arithmetic
  const metallic = A.c(Math.min(1, Math.max(0, m.metallic)));
  const albedo = A.vec(m.albedo);
  const F0 = albedo.map((c) => A.add(A.mul(DIELECTRIC_F0, A.sub(1, metallic)), A.mul(c, metallic))) as unknown as Vec3;
  const D = D_GGX_lagrange(A, NdotH, NxH2, alpha);
  // Saturate V before the product: with flush-to-zero its denominator can vanish at grazing
  // (V = Inf) exactly where D underflows to 0, and 0 * Inf is NaN. Then saturate D V as well.
  const V = A.saturate(V_emulated(A, model.geometry, NdotV, NdotL, alpha));
  const DV = A.saturate(A.mul(D, V));
  const F = F0.map((f0) => (model.fresnel === 'exact' ? F_Dielectric_emulated(A, VdotH, f0) : F_Schlick_emulated(A, VdotH, f0)));
  let ms: number[] = [0, 0, 0];
  if (model.multiScatter) {
    const table = energyTable(model.geometry);
    // The shader's texture stores 1 - E (formed in float64), so its digits survive E -> 1.
    const lostV = A.c(1 - lookupEnergy(table, NdotV, roughness));
    const lostL = A.c(1 - lookupEnergy(table, NdotL, roughness));
    const lost = A.c(lookupEnergyLost(table, roughness));
    const Eavg = A.sub(1, lost);
    const base = lost > 0 ? A.div(A.mul(A.mul(lostV, lostL), A.c(INV_PI)), lost) : 0;
    ms = F0.map((f0) => {
      const Favg = A.add(f0, A.div(A.sub(1, f0), 21));
      const Fms = A.div(A.mul(A.mul(Favg, Favg), Eavg), A.sub(1, A.mul(Favg, A.sub(1, Eavg))));
      return A.mul(base, Fms);
    });
  }
  const specular = F.map((f, i) => A.add(A.mul(DV, f), ms[i]!)) as unknown as Vec3;
  const c = A.sub(1, metallic);
  const diffuse = albedo.map((a, i) =>
    model.diffuse === 'burley'
      ? A.mul(A.mul(a, c), Fd_Burley_emulated(A, NdotV, NdotL, LdotH, perceptual))
      : A.mul(A.mul(A.mul(A.sub(1, F[i]!), a), c), A.c(INV_PI)),
  ) as unknown as Vec3;
  return { diffuse, specular };
}
