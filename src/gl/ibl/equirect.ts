/**
 * The equirectangular (latitude-longitude) environment on the CPU: the direction of a texel, the
 * solid angle it covers, and the tables that importance-sample it by luminance. Twins of
 * shaders/ibl/common.glsl (equirectUv, equirectDirection, luminance) and
 * shaders/ibl/envSampling.glsl (what the tables mean).
 *
 * Layout (three.js's, so its PMREMGenerator and our pipeline see the same sky): RGBA float rows,
 * row 0 at the bottom (latitude -90 degrees), u = atan(z, x) / (2 pi) + 1/2, y up.
 */
import type { Vec3 } from '../../brdf/index';
import { LUMA_B, LUMA_G, LUMA_R } from './constants';

/** Linear radiance, RGBA (alpha unused), width x height, row 0 = bottom. */
export interface EquirectImage {
  readonly width: number;
  readonly height: number;
  readonly data: Float32Array;
}

/** Rec. 709 luminance (ITU-R BT.709-6, item 3.3). */
export function luminance(r: number, g: number, b: number): number {
  return LUMA_R * r + LUMA_G * g + LUMA_B * b;
}

/** three.js equirectUv (ShaderChunk common.glsl.js): [u, v] in [0, 1]^2 of a direction. */
export function equirectUv(d: Vec3): [number, number] {
  const len = Math.hypot(d[0], d[1], d[2]) || 1;
  const u = Math.atan2(d[2], d[0]) / (2 * Math.PI) + 0.5;
  const v = Math.asin(Math.min(1, Math.max(-1, d[1] / len))) / Math.PI + 0.5;
  return [u, v];
}

/** Inverse of equirectUv. */
export function equirectDirection(u: number, v: number): Vec3 {
  const phi = (u - 0.5) * 2 * Math.PI;
  const lat = (v - 0.5) * Math.PI;
  return [Math.cos(lat) * Math.cos(phi), Math.sin(lat), Math.cos(lat) * Math.sin(phi)];
}

/** Direction through the centre of texel (i, j). */
export function texelDirection(image: EquirectImage, i: number, j: number): Vec3 {
  return equirectDirection((i + 0.5) / image.width, (j + 0.5) / image.height);
}

/**
 * Solid angle of one texel of row j: a band of latitude [lat_j, lat_j+1] cut into `width` equal
 * longitude slices, (2 pi / width)(sin lat_j+1 - sin lat_j). Rows sum to exactly 4 pi.
 */
export function texelSolidAngle(j: number, width: number, height: number): number {
  const s0 = Math.sin((j / height - 0.5) * Math.PI);
  const s1 = Math.sin(((j + 1) / height - 0.5) * Math.PI);
  return ((2 * Math.PI) / width) * (s1 - s0);
}

/** The texel holding a direction (the map is piecewise constant), as in equirectTexel (GLSL). */
export function texelOf(image: EquirectImage, d: Vec3): [number, number] {
  const [u, v] = equirectUv(d);
  const i = Math.min(image.width - 1, Math.max(0, Math.floor(u * image.width)));
  const j = Math.min(image.height - 1, Math.max(0, Math.floor(v * image.height)));
  return [i, j];
}

export function radianceAt(image: EquirectImage, d: Vec3): Vec3 {
  const [i, j] = texelOf(image, d);
  const k = (j * image.width + i) * 4;
  return [image.data[k]!, image.data[k + 1]!, image.data[k + 2]!];
}

/** Importance-sampling tables of shaders/ibl/envSampling.glsl. */
export interface SamplingTables {
  /** H entries: P(row <= j). */
  marginal: Float32Array;
  /** W x H: P(column <= i | row j), row after row. */
  conditional: Float32Array;
  /** Z = sum over texels of luminance x solid angle (the pdf is luminance(L) / Z per steradian). */
  norm: number;
}

/**
 * Piecewise-constant 2D distribution (Pharr, Jakob, Humphreys, "Physically Based Rendering", 4th
 * ed., sec. A.5): weight of a texel = luminance x solid angle, accumulated in float64, each CDF
 * ending at exactly 1. A row of zero weight gets a uniform conditional (never chosen anyway).
 */
export function buildSamplingTables(image: EquirectImage): SamplingTables {
  const { width: W, height: H, data } = image;
  const conditional = new Float32Array(W * H);
  const marginal = new Float32Array(H);
  const rowWeights = new Float64Array(H);
  for (let j = 0; j < H; j++) {
    const omega = texelSolidAngle(j, W, H);
    let sum = 0;
    const cdf = new Float64Array(W);
    for (let i = 0; i < W; i++) {
      const k = (j * W + i) * 4;
      sum += Math.max(0, luminance(data[k]!, data[k + 1]!, data[k + 2]!)) * omega;
      cdf[i] = sum;
    }
    rowWeights[j] = sum;
    for (let i = 0; i < W; i++) conditional[j * W + i] = sum > 0 ? cdf[i]! / sum : (i + 1) / W;
    conditional[j * W + W - 1] = 1;
  }
  let total = 0;
  for (let j = 0; j < H; j++) total += rowWeights[j]!;
  if (!(total > 0)) throw new RangeError('the environment is black: nothing to importance-sample');
  let running = 0;
  for (let j = 0; j < H; j++) {
    running += rowWeights[j]!;
    marginal[j] = running / total;
  }
  marginal[H - 1] = 1;
  return { marginal, conditional, norm: total };
}

/** Integral of the radiance over the sphere, per channel: sum L Omega. */
export function radiantSum(image: EquirectImage): Vec3 {
  const out: [number, number, number] = [0, 0, 0];
  for (let j = 0; j < image.height; j++) {
    const omega = texelSolidAngle(j, image.width, image.height);
    for (let i = 0; i < image.width; i++) {
      const k = (j * image.width + i) * 4;
      out[0] += image.data[k]! * omega;
      out[1] += image.data[k + 1]! * omega;
      out[2] += image.data[k + 2]! * omega;
    }
  }
  return out;
}
