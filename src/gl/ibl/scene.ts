/**
 * The two scenes of <pbr-ibl>, as the shaders trace them (shaders/ibl/scene.glsl) and as three.js
 * rasterises them for its own view: the unit sphere seen from the default camera of
 * <pbr-material>, or a floor seen at a grazing angle, where the split sum's n = v = r
 * assumption is furthest from the truth. Also the CPU twin of the tracing, for picking a pixel
 * and knowing its n.v.
 */
import * as THREE from 'three';
import type { Vec3 } from '../../brdf/index';
import type { Uniforms } from '../core/uniforms';
import { CAMERA_DISTANCE, FOV_DEG, directionFromAngles, raySphere, type SurfaceHit } from '../material/view';
import { IBL_SCENES, type IblScene } from './constants';
import type { IBL_SCENE_UNIFORMS } from './programs';

/**
 * Half the side of the floor square (y = 0): large enough that its far edge is within a pixel
 * of the horizon, so the floor reads as unbounded (and its silhouette is the straight horizon).
 */
export const FLOOR_HALF_SIZE = 1000;

/**
 * The floor's camera: CAMERA_DISTANCE from the origin, 8 degrees above the floor, on the side
 * away from the low sun of 'sun-sky' (azimuth 150 degrees), looking towards it and 14 degrees
 * down: the view direction is 76 degrees from the normal at the centre of the image, and the
 * sun's reflection (where view rays descend at the sun's 15 degrees) lies in view.
 */
export const FLOOR_CAMERA = { azimuthDeg: -30, elevationDeg: 8, pitchDownDeg: 14 } as const;

export interface CameraPose {
  position: Vec3;
  right: Vec3;
  up: Vec3;
  forward: Vec3;
  tanHalfFov: number;
}

function normalize(v: Vec3): Vec3 {
  const l = Math.hypot(v[0], v[1], v[2]);
  return [v[0] / l, v[1] / l, v[2] / l];
}
function cross(a: Vec3, b: Vec3): Vec3 {
  return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
}

/**
 * The sphere's camera: CAMERA_DISTANCE along +z, looking at the origin (<pbr-material>'s default);
 * the floor's: FLOOR_CAMERA. y up, the basis three.js's lookAt builds.
 */
export function cameraPose(scene: IblScene): CameraPose {
  const [az, el] = scene === 'floor' ? [FLOOR_CAMERA.azimuthDeg, FLOOR_CAMERA.elevationDeg] : [0, 0];
  const d = directionFromAngles(az, el);
  const position: Vec3 = [d[0] * CAMERA_DISTANCE, d[1] * CAMERA_DISTANCE, d[2] * CAMERA_DISTANCE];
  const forward =
    scene === 'floor' ? directionFromAngles(FLOOR_CAMERA.azimuthDeg + 180, -FLOOR_CAMERA.pitchDownDeg) : normalize([-position[0], -position[1], -position[2]]);
  const right = normalize(cross(forward, [0, 1, 0]));
  const up = cross(right, forward);
  return { position, right, up, forward, tanHalfFov: Math.tan((FOV_DEG * Math.PI) / 360) };
}

/** The surface seen through pixel (x, y) of a w x h image, y up from the bottom row (GL order). */
export function tracePixel(scene: IblScene, x: number, y: number, w: number, h: number): SurfaceHit | null {
  const c = cameraPose(scene);
  const nx = ((x + 0.5) / w) * 2 - 1;
  const ny = ((y + 0.5) / h) * 2 - 1;
  const a = w / h;
  const d = normalize([
    c.forward[0] + nx * c.tanHalfFov * a * c.right[0] + ny * c.tanHalfFov * c.up[0],
    c.forward[1] + nx * c.tanHalfFov * a * c.right[1] + ny * c.tanHalfFov * c.up[1],
    c.forward[2] + nx * c.tanHalfFov * a * c.right[2] + ny * c.tanHalfFov * c.up[2],
  ]);
  if (scene === 'sphere') return raySphere(c.position, d);
  const o = c.position;
  if (d[1] >= 0 || o[1] <= 0) return null;
  const t = -o[1] / d[1];
  const p: Vec3 = [o[0] + t * d[0], 0, o[2] + t * d[2]];
  if (Math.abs(p[0]) > FLOOR_HALF_SIZE || Math.abs(p[2]) > FLOOR_HALF_SIZE) return null;
  return { point: p, n: [0, 1, 0], v: [-d[0], -d[1], -d[2]] };
}

/** Scene uniforms of iblShade.frag, groundTruth.frag and iblDisplay.frag for an image of w x h pixels. */
export function setSceneUniforms(u: Uniforms<typeof IBL_SCENE_UNIFORMS>, scene: IblScene, w: number, h: number): void {
  const c = cameraPose(scene);
  u.uCameraPosition.value.set(...c.position);
  u.uCameraRight.value.set(...c.right);
  u.uCameraUp.value.set(...c.up);
  u.uCameraForward.value.set(...c.forward);
  u.uTanHalfFov.value = c.tanHalfFov;
  u.uViewSize.value.set(w, h);
  u.uScene.value = IBL_SCENES.indexOf(scene);
  u.uFloorHalfSize.value = FLOOR_HALF_SIZE;
}

let sphere: THREE.BufferGeometry | null = null;
let floor: THREE.BufferGeometry | null = null;

/**
 * The same surfaces as meshes for three.js's view. The sphere is finer than <pbr-material>'s
 * (256 x 128): its chords are within 1 - cos(pi / 256) = 8e-5 of the analytic surface, so both
 * views shade (almost) the same points.
 */
export function sceneGeometry(scene: IblScene): THREE.BufferGeometry {
  if (scene === 'floor') {
    floor ??= new THREE.PlaneGeometry(2 * FLOOR_HALF_SIZE, 2 * FLOOR_HALF_SIZE).rotateX(-Math.PI / 2);
    return floor;
  }
  sphere ??= new THREE.SphereGeometry(1, 256, 128);
  return sphere;
}

export function threeCamera(scene: IblScene): THREE.PerspectiveCamera {
  const c = cameraPose(scene);
  const camera = new THREE.PerspectiveCamera(FOV_DEG, 1, 0.1, scene === 'floor' ? 4 * FLOOR_HALF_SIZE : 50);
  camera.position.set(...c.position);
  camera.up.set(0, 1, 0);
  camera.lookAt(c.position[0] + c.forward[0], c.position[1] + c.forward[1], c.position[2] + c.forward[2]);
  camera.updateMatrixWorld();
  return camera;
}
