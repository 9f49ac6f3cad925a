/**
 * The three.js scene of the 3D lobe view of <pbr-lobe>: the surface r(l) * l of src/plots/lobe3d.ts
 * coloured by value (the canvas theme's surface map: viridis, src/color/colorMaps.ts), the surface disk, and n, v and the mirror direction as arrows,
 * seen by an orbiting camera. Rendered through the page's one renderer (src/gl/core/renderer.ts): the
 * widget owns the canvas and the RenderClient; this class owns the scene.
 *
 * Lobe frame (n = +z) to three.js (y up): a rotation of -90 deg about x, (x, y, z) -> (x, z, -y),
 * so n points up and the plane of incidence is the screen-facing x-y plane at azimuth 0.
 */
import * as THREE from 'three';
import type { Vec3 } from '../../brdf';
import type { LobeMesh } from '../../plots/lobe3d';
import { directionFromAngles } from '../material/view';
import { sampleColorMap } from '../../color/colorMaps';
import { type CanvasTheme, canvasTheme } from '../core/canvasTheme';
import { DEFAULT_CAMERA } from './constants';

export const LOBE_CAMERA_DISTANCE = 3.4;
export const LOBE_FOV_DEG = 32;
/** Where the camera looks: a little above the surface, the middle of a typical lobe. */
const TARGET = new THREE.Vector3(0, 0.35, 0);
/** Length of the n, v and mirror arrows (the lobe's largest radius is 1). */
const ARROW_LENGTH = 1.2;

function toThree(d: Vec3): THREE.Vector3 {
  return new THREE.Vector3(d[0], d[2], -d[1]);
}

export class Lobe3dScene {
  readonly scene = new THREE.Scene();
  readonly camera = new THREE.PerspectiveCamera(LOBE_FOV_DEG, 1, 0.1, 50);
  private readonly geometry = new THREE.BufferGeometry();
  private readonly surface: THREE.Mesh;
  private readonly arrows: Record<keyof CanvasTheme['arrows'], THREE.ArrowHelper>;
  private readonly backdrop = new THREE.Color();
  /** The theme the colours were last made in, and the mesh's values (to colour them again). */
  private theme: CanvasTheme | null = null;
  private levels: Float32Array | null = null;

  constructor() {
    this.scene.background = this.backdrop;
    const material = new THREE.MeshLambertMaterial({ vertexColors: true, side: THREE.DoubleSide });
    this.surface = new THREE.Mesh(this.geometry, material);
    this.surface.rotation.x = -Math.PI / 2; // lobe frame (z = n) to y up
    this.scene.add(this.surface);
    // Lambert shading gives the surface its shape; ambient keeps the colour map readable everywhere.
    this.scene.add(new THREE.AmbientLight(0xffffff, 1.6));
    const key = new THREE.DirectionalLight(0xffffff, 1.4);
    key.position.set(2, 4, 3);
    this.scene.add(key);
    // The surface of the material: a faint disk with a polar grid, radius 1.
    const grid = new THREE.PolarGridHelper(1, 8, 4, 64, 0x5a5f68, 0x3a3e45);
    this.scene.add(grid);
    const make = () => {
      const a = new THREE.ArrowHelper(new THREE.Vector3(0, 1, 0), new THREE.Vector3(), ARROW_LENGTH, 0xffffff, 0.12, 0.06);
      this.scene.add(a);
      return a;
    };
    this.arrows = { normal: make(), view: make(), mirror: make() };
    this.setCamera(...DEFAULT_CAMERA);
  }

  /** The surface's vertex colours: each value through the theme's surface map. */
  private surfaceColours(levels: Float32Array, theme: CanvasTheme): Float32Array {
    const colours = new Float32Array(levels.length * 3);
    const c = new THREE.Color();
    for (let i = 0; i < levels.length; i++) {
      const [r, g, b] = sampleColorMap(theme.surface, levels[i]!);
      c.setRGB(r, g, b, THREE.SRGBColorSpace); // converted to the linear working space
      colours[3 * i] = c.r;
      colours[3 * i + 1] = c.g;
      colours[3 * i + 2] = c.b;
    }
    return colours;
  }

  /** Backdrop and arrows in the theme's colours, and the surface too if it was coloured in another theme. */
  private applyTheme(theme: CanvasTheme): void {
    if (theme === this.theme) return;
    const colour = this.geometry.getAttribute('color') as THREE.BufferAttribute | undefined;
    if (this.theme && this.levels && colour) {
      (colour.array as Float32Array).set(this.surfaceColours(this.levels, theme));
      colour.needsUpdate = true; // the same buffer, uploaded again
    }
    this.theme = theme;
    this.backdrop.set(theme.background);
    for (const k of ['normal', 'view', 'mirror'] as const) this.arrows[k].setColor(theme.arrows[k]);
  }

  /** Upload a new lobe surface and point the arrows. */
  setMesh(mesh: LobeMesh): void {
    const theme = canvasTheme();
    this.levels = mesh.levels;
    const colours = this.surfaceColours(mesh.levels, theme);
    // three.js frees an attribute's GL buffer only when its geometry is disposed, not when the
    // attribute is replaced: give the old ones back first (the next draw uploads the new ones).
    if (this.geometry.getAttribute('position')) this.geometry.dispose();
    this.geometry.setAttribute('position', new THREE.BufferAttribute(mesh.positions, 3));
    this.geometry.setAttribute('color', new THREE.BufferAttribute(colours, 3));
    this.geometry.setIndex(new THREE.BufferAttribute(mesh.indices, 1));
    this.geometry.computeVertexNormals();
    this.geometry.computeBoundingSphere();
    this.arrows.normal.setDirection(toThree(mesh.normal));
    this.arrows.view.setDirection(toThree(mesh.view));
    this.arrows.mirror.setDirection(toThree(mesh.mirror));
    this.theme = null; // the surface is in `theme` already: only the backdrop and arrows follow
    this.applyTheme(theme);
  }

  /** Orbit: azimuth about the normal (0 = looking at the plane of incidence face on), elevation above the surface. */
  setCamera(azimuthDeg: number, elevationDeg: number): void {
    const [x, y, z] = directionFromAngles(azimuthDeg, elevationDeg);
    this.camera.position.set(x * LOBE_CAMERA_DISTANCE, y * LOBE_CAMERA_DISTANCE + TARGET.y, z * LOBE_CAMERA_DISTANCE);
    this.camera.up.set(0, 1, 0);
    this.camera.lookAt(TARGET);
    this.camera.updateMatrixWorld();
  }

  draw(renderer: THREE.WebGLRenderer, width: number, height: number): void {
    this.applyTheme(canvasTheme());
    const aspect = width / height;
    if (this.camera.aspect !== aspect) {
      this.camera.aspect = aspect;
      this.camera.updateProjectionMatrix();
    }
    renderer.render(this.scene, this.camera);
  }

  /**
   * Give back what the scene holds on the GPU (every geometry's buffers and every material's
   * program use); the objects stay, and three.js uploads them again if the scene is drawn again.
   */
  dispose(): void {
    this.scene.traverse((o) => {
      const { geometry, material } = o as Partial<THREE.Mesh>;
      geometry?.dispose();
      for (const m of Array.isArray(material) ? material : material ? [material] : []) m.dispose();
    });
  }
}
