/**
 * The scene of one <pbr-material>: a unit sphere (or a square plane) at the origin, an orbiting
 * camera and up to three directional lights, drawn with the shared material program of its
 * variant. Also the CPU side of pixel picking: the camera ray through a canvas point, intersected
 * with the same analytic surface the mesh tessellates.
 */
import * as THREE from 'three';
import type { Vec3 } from '../../brdf/index';
import { canvasTheme } from '../core/canvasTheme';
import { checkUniformsAfterRender } from '../core/uniforms';
import { getMaterialProgram, setMaterialUniforms } from './programs';
import type { DirectionalLight, MaterialUniforms } from './programs';
import type { MaterialVariant } from './variants';

/** Camera distance from the origin; with FOV_DEG the unit sphere fills about 85% of the view. */
export const CAMERA_DISTANCE = 4.6;
export const FOV_DEG = 30;
/** Half the side of the plane surface (chosen to fill about the same area as the sphere). */
export const PLANE_HALF_SIZE = 1.1;

/** Direction (unit) at an azimuth about +y (0 = towards +z, the default camera) and an elevation. */
export function directionFromAngles(azimuthDeg: number, elevationDeg: number): Vec3 {
  const az = (azimuthDeg * Math.PI) / 180;
  const el = (elevationDeg * Math.PI) / 180;
  return [Math.cos(el) * Math.sin(az), Math.sin(el), Math.cos(el) * Math.cos(az)];
}

export interface SceneLights {
  azimuth: number;
  elevation: number;
  intensity: number;
  count: number;
}

/**
 * The key light follows the parameters; the fill (from the other side, low) and the rim (behind,
 * high) are fixed relative to it, dimmer, so a second or third light reads as such.
 */
export function sceneLights(p: SceneLights): DirectionalLight[] {
  const white: Vec3 = [1, 1, 1];
  const all: DirectionalLight[] = [
    { direction: directionFromAngles(p.azimuth, p.elevation), color: white, intensity: p.intensity },
    { direction: directionFromAngles(p.azimuth - 110, 10), color: white, intensity: p.intensity * 0.35 },
    { direction: directionFromAngles(p.azimuth + 180, 45), color: white, intensity: p.intensity * 0.6 },
  ];
  return all.slice(0, Math.max(1, Math.min(all.length, p.count)));
}

let sphereGeometry: THREE.BufferGeometry | null = null;
let planeGeometry: THREE.BufferGeometry | null = null;

/** Geometries are shared by every widget on the page (one upload each). */
function sharedGeometry(surface: MaterialVariant['surface']): THREE.BufferGeometry {
  if (surface === 'plane') {
    planeGeometry ??= new THREE.PlaneGeometry(2 * PLANE_HALF_SIZE, 2 * PLANE_HALF_SIZE, 1, 1);
    return planeGeometry;
  }
  sphereGeometry ??= new THREE.SphereGeometry(1, 96, 64);
  return sphereGeometry;
}

export interface SurfaceHit {
  point: Vec3;
  /** Unit surface normal. */
  n: Vec3;
  /** Unit direction from the point to the camera. */
  v: Vec3;
}

export class MaterialView {
  readonly scene = new THREE.Scene();
  readonly camera = new THREE.PerspectiveCamera(FOV_DEG, 1, 0.1, 20);
  private readonly mesh: THREE.Mesh;
  private variant: MaterialVariant | null = null;
  private uniforms: MaterialUniforms | null = null;
  /** The backdrop: the canvas theme's background (src/gl/core/canvasTheme.ts), set at each draw. */
  private readonly backdrop = new THREE.Color();

  constructor() {
    this.scene.background = this.backdrop;
    this.mesh = new THREE.Mesh(sharedGeometry('sphere'));
    this.mesh.frustumCulled = false;
    checkUniformsAfterRender(this.mesh);
    this.scene.add(this.mesh);
  }

  setVariant(variant: MaterialVariant): void {
    this.variant = variant;
    this.mesh.material = getMaterialProgram(variant);
    this.mesh.geometry = sharedGeometry(variant.surface);
  }

  setUniforms(u: MaterialUniforms): void {
    this.uniforms = u;
  }

  setCamera(azimuthDeg: number, elevationDeg: number): void {
    const [x, y, z] = directionFromAngles(azimuthDeg, elevationDeg);
    this.camera.position.set(x * CAMERA_DISTANCE, y * CAMERA_DISTANCE, z * CAMERA_DISTANCE);
    this.camera.up.set(0, 1, 0);
    this.camera.lookAt(0, 0, 0);
    this.camera.updateMatrixWorld();
  }

  private setAspect(aspect: number): void {
    if (this.camera.aspect !== aspect) {
      this.camera.aspect = aspect;
      this.camera.updateProjectionMatrix();
    }
  }

  /** RenderClient.draw: the material program is shared, so its uniforms are set right before. */
  draw(renderer: THREE.WebGLRenderer, width: number, height: number): void {
    if (!this.variant || !this.uniforms) return;
    this.setAspect(width / height);
    const mat = this.mesh.material as THREE.ShaderMaterial;
    setMaterialUniforms(mat, this.uniforms);
    mat.uniformsNeedUpdate = true;
    this.backdrop.set(canvasTheme().background);
    renderer.render(this.scene, this.camera);
  }

  /**
   * The surface point under a canvas point (normalised device coordinates, y up), computed on
   * the CPU: the camera ray intersected with the analytic sphere |p| = 1 or the plane z = 0.
   */
  pick(ndcX: number, ndcY: number, aspect: number): SurfaceHit | null {
    this.setAspect(aspect);
    this.camera.updateMatrixWorld();
    const origin = this.camera.position.clone();
    const dir = new THREE.Vector3(ndcX, ndcY, 0.5).unproject(this.camera).sub(origin).normalize();
    const o: Vec3 = [origin.x, origin.y, origin.z];
    const d: Vec3 = [dir.x, dir.y, dir.z];
    const surface = this.variant?.surface ?? 'sphere';
    return surface === 'plane' ? rayPlane(o, d) : raySphere(o, d);
  }
}

/** Nearest hit of o + t d (|d| = 1) with the unit sphere at the origin: t^2 + 2 b t + c = 0. */
export function raySphere(o: Vec3, d: Vec3): SurfaceHit | null {
  const b = o[0] * d[0] + o[1] * d[1] + o[2] * d[2];
  const c = o[0] * o[0] + o[1] * o[1] + o[2] * o[2] - 1;
  const disc = b * b - c;
  if (disc < 0) return null;
  const t = -b - Math.sqrt(disc);
  if (t <= 0) return null;
  const p: Vec3 = [o[0] + t * d[0], o[1] + t * d[1], o[2] + t * d[2]];
  const len = Math.hypot(p[0], p[1], p[2]);
  const n: Vec3 = [p[0] / len, p[1] / len, p[2] / len];
  return { point: p, n, v: [-d[0], -d[1], -d[2]] };
}

/** Hit of o + t d with the square |x|, |y| <= PLANE_HALF_SIZE of the plane z = 0, front side (+z). */
export function rayPlane(o: Vec3, d: Vec3): SurfaceHit | null {
  if (d[2] >= 0 || o[2] <= 0) return null;
  const t = -o[2] / d[2];
  const p: Vec3 = [o[0] + t * d[0], o[1] + t * d[1], 0];
  if (Math.abs(p[0]) > PLANE_HALF_SIZE || Math.abs(p[1]) > PLANE_HALF_SIZE) return null;
  return { point: p, n: [0, 0, 1], v: [-d[0], -d[1], -d[2]] };
}
