/**
 * Lobe data for <pbr-lobe>: the BRDF sampled on a plane through the normal, from the TS reference.
 * Pure (no DOM): every number here comes from src/brdf, so the plot shows what the tests check.
 *
 * Frame: n = +z; the plane of incidence is the x-z plane; the view direction v lies on the x < 0
 * side, v = (-sin thetaV, 0, cos thetaV), so its mirror direction is (sin thetaV, 0, cos thetaV).
 * A slice at azimuth phi is the plane through n that makes the angle phi with the plane of
 * incidence; its directions are l(t) = (sin t cos phi, sin t sin phi, cos t), t in [-90, 90] deg,
 * positive t on the mirror side. phi = 0 is the plane of incidence. Because the BRDF is symmetric
 * under y -> -y, slices with phi in [0, 90] deg cover every plane through n.
 *
 * The functions take a direction-valued lobe (`lobeAt(params, l)`), so a 3D view can sample the
 * same function over the hemisphere (`sampleHemisphere`) and colour it by value.
 */
import { evaluateBrdf, evaluateBlinnPhong, directionalAlbedo, resolveModel, type Material, type Model, type ResolvedModel, type Vec3 } from '../brdf';
import { alphaFromRoughness, goldenSectionMax } from '../brdf';
import { cross, dot, normalize, scale } from '../brdf/vec3';
import { luminance } from '../color/luminance';

/** 'fr-cos': f_r cos(theta_l), the reflected radiance per unit irradiance; 'fr': f_r alone. */
export type LobeQuantity = 'fr-cos' | 'fr';
export type LobeChannel = 'luminance' | 'r' | 'g' | 'b';
/** 'cook-torrance' is the reference BRDF of the given model; 'blinn-phong' the lesson-2 baseline. */
export type LobeShading = 'cook-torrance' | 'blinn-phong';

export interface LobeModel {
  shading: LobeShading;
  model: ResolvedModel;
}

export interface LobeParams {
  material: Material;
  lobe: LobeModel;
  /** View angle from the normal, radians, in [0, pi/2). */
  thetaV: number;
  /** Azimuth of the slice plane from the plane of incidence, radians. */
  phi: number;
  quantity: LobeQuantity;
  channel: LobeChannel;
}

/** One plotted value split into its parts: total = diffuse + specular. */
export interface LobeValue {
  diffuse: number;
  specular: number;
  total: number;
}

export interface LobeSample extends LobeValue {
  /** Signed angle of l from n inside the slice, radians (positive on the mirror side). */
  t: number;
  l: Vec3;
}

export const NORMAL: Vec3 = [0, 0, 1];

export function lobeModel(model?: Model, shading: LobeShading = 'cook-torrance'): LobeModel {
  return { shading, model: resolveModel(model) };
}

/** v = (-sin thetaV, 0, cos thetaV): in the plane of incidence, left of the normal on the plot. */
export function viewDirection(thetaV: number): Vec3 {
  return [-Math.sin(thetaV), 0, Math.cos(thetaV)];
}

/** The direction at signed angle t inside the slice plane at azimuth phi. */
export function sliceDirection(t: number, phi: number): Vec3 {
  const s = Math.sin(t);
  return [s * Math.cos(phi), s * Math.sin(phi), Math.cos(t)];
}

/** Mirror (specular reflection) direction of v about n = +z: r = 2 (n.v) n - v. */
export function mirrorDirection(v: Vec3): Vec3 {
  return [-v[0], -v[1], v[2]];
}

/**
 * The signed slice angle of the slice direction nearest to `d` (the projection of d onto the slice
 * plane). For the mirror direction at phi = 0 this is exactly thetaV.
 */
export function sliceAngleOf(d: Vec3, phi: number): number {
  const inPlane = d[0] * Math.cos(phi) + d[1] * Math.sin(phi);
  return Math.atan2(inPlane, d[2]);
}

function channelValue(c: Vec3, channel: LobeChannel): number {
  switch (channel) {
    case 'r':
      return c[0];
    case 'g':
      return c[1];
    case 'b':
      return c[2];
    default:
      return luminance(c);
  }
}

/** The plotted lobe value toward l (unit, local frame), for the view v of `params`. */
export function lobeAt(params: LobeParams, l: Vec3, v: Vec3 = viewDirection(params.thetaV)): LobeValue {
  const rgb =
    params.lobe.shading === 'blinn-phong'
      ? evaluateBlinnPhong(params.material, [0, 0, 1], v, l)
      : evaluateBrdf(params.material, NORMAL, v, l, params.lobe.model);
  const w = params.quantity === 'fr-cos' ? Math.max(0, l[2]) : 1;
  const diffuse = channelValue(rgb.diffuse, params.channel) * w;
  const specular = channelValue(rgb.specular, params.channel) * w;
  return { diffuse, specular, total: diffuse + specular };
}

/** Value of the lobe at signed slice angle t. */
export function lobeAtAngle(params: LobeParams, t: number): LobeSample {
  const l = sliceDirection(t, params.phi);
  return { t, l, ...lobeAt(params, l) };
}

const HALF_PI = Math.PI / 2;

/**
 * The angles at which the slice is sampled: a uniform grid over [-90, 90] deg plus a dense grid
 * around the mirror direction, where a low-roughness specular spike (width ~ 2 alpha in l) would
 * fall between uniform samples. Sorted, unique, endpoints included.
 */
export function sampleAngles(params: LobeParams, uniform = 361, dense = 97): number[] {
  const out: number[] = [];
  for (let i = 0; i < uniform; i++) out.push(-HALF_PI + (Math.PI * i) / (uniform - 1));
  const centre = sliceAngleOf(mirrorDirection(viewDirection(params.thetaV)), params.phi);
  const halfWidth = Math.min(HALF_PI, 8 * alphaFromRoughness(params.material.roughness));
  for (let i = 0; i < dense; i++) {
    const t = centre - halfWidth + (2 * halfWidth * i) / (dense - 1);
    if (t > -HALF_PI && t < HALF_PI) out.push(t);
  }
  out.sort((a, b) => a - b);
  // Drop angles within 1e-9 rad of the previous one (the two grids can meet at the mirror).
  const unique: number[] = [];
  for (const t of out) if (unique.length === 0 || t - unique[unique.length - 1]! > 1e-9) unique.push(t);
  return unique;
}

/** The lobe sampled along the slice (see `sampleAngles`). */
export function sampleLobe(params: LobeParams, angles: readonly number[] = sampleAngles(params)): LobeSample[] {
  return angles.map((t) => lobeAtAngle(params, t));
}

export type LobePart = keyof LobeValue;

export interface LobePeak {
  /** Signed slice angle of the maximum, radians. */
  t: number;
  value: number;
}

/** The peak's golden-section refinement: at most this many steps, stopping at a 1e-12 rad bracket. */
const PEAK_REFINE_STEPS = 80;
const PEAK_REFINE_TOLERANCE = 1e-12;

/**
 * The maximum of one part of the lobe on the slice: the best sample of `sampleAngles`, refined by
 * golden-section search between its neighbours. At grazing view angles the specular peak lies
 * beyond the mirror direction (the off-specular peak: Torrance and Sparrow 1967, "Theory for
 * Off-Specular Reflection from Roughened Surfaces"), which is what this locates.
 */
export function findPeak(params: LobeParams, part: LobePart = 'total', samples?: readonly LobeSample[]): LobePeak {
  const s = samples ?? sampleLobe(params);
  let best = 0;
  for (let i = 1; i < s.length; i++) if (s[i]![part] > s[best]![part]) best = i;
  // Bracket two samples either side: the maximum lies between the best sample's neighbours, and
  // the wider bracket keeps that true when two samples are nearly equal.
  const lo = s[Math.max(0, best - 2)]!.t;
  const hi = s[Math.min(s.length - 1, best + 2)]!.t;
  const f = (t: number) => lobeAtAngle(params, t)[part];
  const t = hi > lo ? goldenSectionMax(f, lo, hi, PEAK_REFINE_STEPS, PEAK_REFINE_TOLERANCE) : s[best]!.t;
  const value = f(t);
  // The refinement can only improve on the best sample; keep the sample if rounding says otherwise.
  return value >= s[best]![part] ? { t, value } : { t: s[best]!.t, value: s[best]![part] };
}

/** Directional albedo of the lobe's model toward v (the reference's E(n.v), F = 1). */
export function lobeDirectionalAlbedo(params: LobeParams): number {
  return directionalAlbedo(Math.cos(params.thetaV), params.material.roughness, params.lobe.model);
}

/**
 * The lobe over the hemisphere, for a 3D view: `rows` polar angles x `cols` azimuths (theta in
 * [0, 90] deg, phi in [0, 360) deg). Values in row-major order, with their directions.
 */
export function sampleHemisphere(params: LobeParams, rows = 46, cols = 96): { l: Vec3[]; values: LobeValue[] } {
  const v = viewDirection(params.thetaV);
  const l: Vec3[] = [];
  const values: LobeValue[] = [];
  for (let i = 0; i < rows; i++) {
    const theta = (HALF_PI * i) / (rows - 1);
    for (let j = 0; j < cols; j++) {
      const phi = (2 * Math.PI * j) / cols;
      const d: Vec3 = [Math.sin(theta) * Math.cos(phi), Math.sin(theta) * Math.sin(phi), Math.cos(theta)];
      l.push(d);
      values.push(lobeAt(params, d, v));
    }
  }
  return { l, values };
}

/**
 * A picked shading point (world n, v, l) in the lobe's frame: thetaV, and the slice (phi in
 * [0, 90] deg, by the y -> -y symmetry) that contains l, with l's signed angle in it. The frame
 * is z = n, x = minus the tangential part of v (so v is on the x < 0 side); when v is along n
 * any tangent will do (the lobe is then symmetric about n). Null when v or l is below the surface.
 */
export function frameOfPick(n: Vec3, v: Vec3, l: Vec3): { thetaV: number; phi: number; tL: number } | null {
  const z = normalize(n);
  const vu = normalize(v);
  const lu = normalize(l);
  if (!z || !vu || !lu) return null;
  const NdotV = dot(z, vu);
  const NdotL = dot(z, lu);
  if (!(NdotV > 0) || !(NdotL > 0)) return null;
  const sub = (a: Vec3, b: Vec3): Vec3 => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
  const tangent = sub(vu, scale(z, NdotV));
  const helper: Vec3 = Math.abs(z[0]) < 0.9 ? [1, 0, 0] : [0, 1, 0];
  const xAxis = normalize(scale(tangent, -1)) ?? normalize(sub(helper, scale(z, dot(helper, z))))!;
  const yAxis = cross(z, xAxis);
  const lx = dot(lu, xAxis);
  const ly = Math.abs(dot(lu, yAxis)); // fold y -> -y: the lobe is symmetric about the plane of incidence
  const sinT = Math.hypot(lx, ly);
  // Azimuth of l in [0, pi]; planes at phi > 90 deg are the planes at 180 - phi with t negated.
  const az = Math.atan2(ly, lx);
  const phi = az <= Math.PI / 2 ? az : Math.PI - az;
  const sign = az <= Math.PI / 2 ? 1 : -1;
  return { thetaV: Math.acos(Math.min(1, NdotV)), phi, tL: sign * Math.atan2(sinT, NdotL) };
}
