/**
 * The environments <pbr-ibl> lights with: three real HDR photographs (CC0 EXRs of the
 * @pmndrs/assets package, 512 x 256, decoded with three.js's EXRLoader) and three analytic maps
 * with answers known in advance:
 * - furnace: uniform radiance 1, where every energy-conserving white surface reads exactly 1;
 * - sun-sky: a sky gradient and a sun disc low behind the sphere (a rim highlight, and a long
 *   reflection on a floor seen at a grazing angle: where n = v = r fails);
 * - single texel: black but for one texel, i.e. almost a directional light, so the ground truth
 *   must equal f_r(v, l) (n.l) E for that light.
 * Each image is decoded or generated once per page (a cached promise); the EXR modules are
 * imported dynamically, so a page without <pbr-ibl> never downloads them.
 */
import * as THREE from 'three';
import { EXRLoader } from 'three/examples/jsm/loaders/EXRLoader.js';
import type { Vec3 } from '../../brdf/index';
import { directionFromAngles } from '../material/view';
import { FURNACE_RADIANCE } from '../furnace/estimator';
import { ANALYTIC_ENV_HEIGHT, ANALYTIC_ENV_WIDTH } from './constants';
import { texelDirection, texelOf, texelSolidAngle, type EquirectImage } from './equirect';
import { markStage } from '../core/userTiming';

import { environmentInfo, type EnvironmentId } from './environmentList';

export { ENVIRONMENTS, ENVIRONMENT_IDS, environmentInfo, type EnvironmentId, type EnvironmentInfo } from './environmentList';

/**
 * Each EXR's URL, from a dynamic import: in the site's build a binary file of the build
 * (vite.config.ts's exrFiles turns each @pmndrs/assets module into the file it encodes), in the
 * widget bundle and the dev server the package's module, a base64 data URL. Either is fetched.
 */
const EXR_MODULES: Readonly<Record<'studio' | 'sky' | 'night', () => Promise<string>>> = {
  studio: () => import('@pmndrs/assets/hdri/studio.exr').then((m) => m.default),
  sky: () => import('@pmndrs/assets/hdri/sky.exr').then((m) => m.default),
  night: () => import('@pmndrs/assets/hdri/night.exr').then((m) => m.default),
};

async function fetchBytes(url: string): Promise<ArrayBuffer> {
  const response = await fetch(url);
  if (!response.ok) throw new Error(`could not load ${url}: ${response.status} ${response.statusText}`);
  return response.arrayBuffer();
}

/**
 * An OpenEXR file -> float RGBA rows, bottom row first (EXRLoader's layout, three's equirect).
 * Negative texels are set to 0: radiance cannot be negative, and importance sampling by
 * luminance needs non-negative weights. The @pmndrs/assets files have some, ringing left by
 * their resampling (sky.exr: 33 values down to -3394 beside the sun; studio.exr: 2028, down to
 * -149); both our pipeline and three.js's read the clamped image.
 */
export function decodeExr(buffer: ArrayBuffer): EquirectImage {
  const parsed = new EXRLoader().setDataType(THREE.FloatType).parse(buffer);
  const data = parsed.data;
  if (!(data instanceof Float32Array) || !parsed.width || !parsed.height) throw new Error('EXR decode gave no float image');
  const width = parsed.width;
  const height = parsed.height;
  if (data.length !== width * height * 4) throw new Error(`EXR decode gave ${data.length / (width * height)} channels, expected RGBA`);
  for (let i = 0; i < data.length; i++) {
    const v = data[i]!;
    if (!(v >= 0)) data[i] = 0; // negative or NaN
  }
  return { width, height, data };
}

// ---- analytic environments ---------------------------------------------------------------

/** The sun of 'sun-sky': where it is, how big, how bright. */
export const SUN = {
  azimuthDeg: 150,
  elevationDeg: 15,
  /** Angular radius: the real sun's is 0.27 degrees; 2 degrees spans a few texels of a 512-wide map. */
  radiusDeg: 2,
  radiance: [400, 380, 340] as Vec3,
} as const;

/** Sky colours of 'sun-sky' (linear radiance): zenith, horizon and ground. */
export const SKY = {
  zenith: [0.18, 0.34, 0.85] as Vec3,
  horizon: [0.8, 0.86, 1.0] as Vec3,
  ground: [0.22, 0.2, 0.18] as Vec3,
} as const;

/** The one bright texel of 'texel': its direction and the irradiance it delivers, L x Omega. */
export const BRIGHT_TEXEL = { azimuthDeg: 40, elevationDeg: 35, irradiance: 3 } as const;

function blankImage(): EquirectImage {
  return { width: ANALYTIC_ENV_WIDTH, height: ANALYTIC_ENV_HEIGHT, data: new Float32Array(ANALYTIC_ENV_WIDTH * ANALYTIC_ENV_HEIGHT * 4) };
}

function setTexel(image: EquirectImage, i: number, j: number, c: Vec3): void {
  const k = (j * image.width + i) * 4;
  image.data[k] = c[0];
  image.data[k + 1] = c[1];
  image.data[k + 2] = c[2];
  image.data[k + 3] = 1;
}

export function furnaceImage(): EquirectImage {
  const image = blankImage();
  image.data.fill(FURNACE_RADIANCE);
  return image;
}

/** Sky: horizon to zenith by sqrt(sin elevation), a short blend into the ground; the sun disc on top. */
export function sunSkyImage(): EquirectImage {
  const image = blankImage();
  const sun = directionFromAngles(SUN.azimuthDeg, SUN.elevationDeg);
  const cosRadius = Math.cos((SUN.radiusDeg * Math.PI) / 180);
  const lerp = (a: Vec3, b: Vec3, t: number): Vec3 => [a[0] + (b[0] - a[0]) * t, a[1] + (b[1] - a[1]) * t, a[2] + (b[2] - a[2]) * t];
  for (let j = 0; j < image.height; j++) {
    for (let i = 0; i < image.width; i++) {
      const d = texelDirection(image, i, j);
      let c: Vec3;
      if (d[1] >= 0) c = lerp(SKY.horizon, SKY.zenith, Math.sqrt(d[1]));
      else c = lerp(SKY.horizon, SKY.ground, Math.min(1, -d[1] * 8));
      if (d[0] * sun[0] + d[1] * sun[1] + d[2] * sun[2] >= cosRadius) c = SUN.radiance;
      setTexel(image, i, j, c);
    }
  }
  return image;
}

export function singleTexelImage(): EquirectImage {
  const image = blankImage();
  for (let k = 3; k < image.data.length; k += 4) image.data[k] = 1;
  const [i, j] = texelOf(image, directionFromAngles(BRIGHT_TEXEL.azimuthDeg, BRIGHT_TEXEL.elevationDeg));
  const L = BRIGHT_TEXEL.irradiance / texelSolidAngle(j, image.width, image.height);
  setTexel(image, i, j, [L, L, L]);
  return image;
}

/** The direction through the centre of the bright texel (what the ground truth's light is). */
export function brightTexelDirection(): Vec3 {
  const image = blankImage();
  const [i, j] = texelOf(image, directionFromAngles(BRIGHT_TEXEL.azimuthDeg, BRIGHT_TEXEL.elevationDeg));
  return texelDirection(image, i, j);
}

const cache = new Map<EnvironmentId, Promise<EquirectImage>>();

/** The environment's image, decoded or generated once per page. */
export function loadEnvironment(id: EnvironmentId): Promise<EquirectImage> {
  environmentInfo(id);
  let p = cache.get(id);
  if (!p) {
    p = generate(id);
    cache.set(id, p);
    p.catch(() => cache.delete(id)); // a failed load may be retried
  }
  return p;
}

async function generate(id: EnvironmentId): Promise<EquirectImage> {
  switch (id) {
    case 'furnace':
      return furnaceImage();
    case 'sun-sky':
      return sunSkyImage();
    case 'texel':
      return singleTexelImage();
    default: {
      const bytes = await fetchBytes(await EXR_MODULES[id]());
      const t0 = performance.now();
      const image = decodeExr(bytes);
      markStage(`ibl/${id} EXR decode`, t0);
      return image;
    }
  }
}
