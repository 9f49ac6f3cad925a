/**
 * The one fullscreen pass of the page: a single triangle (shaders/fullscreen.vert places its
 * three vertices from gl_VertexID and covers the viewport) in a scene of its own, drawn with any
 * program over a whole render target, a cube face at a mip level, or the current viewport of
 * the canvas. Every pass of the IBL pipeline, the furnace and the DFG LUT draws through it.
 */
import * as THREE from 'three';
import type { Rect } from './gpuSteps';
import { checkUniformsAfterRender } from './uniforms';

let passScene: THREE.Scene | null = null;
let passMesh: THREE.Mesh | null = null;
/** Unused by fullscreen.vert; three.js needs a camera to render. */
const passCamera = new THREE.OrthographicCamera(-1, 1, 1, -1, 0, 1);

function pass(): { scene: THREE.Scene; mesh: THREE.Mesh } {
  if (!passScene || !passMesh) {
    // The attribute only tells three.js how many vertices there are.
    const geometry = new THREE.BufferGeometry();
    geometry.setAttribute('position', new THREE.BufferAttribute(new Float32Array(9), 3));
    passMesh = new THREE.Mesh(geometry);
    passMesh.frustumCulled = false;
    checkUniformsAfterRender(passMesh);
    passScene = new THREE.Scene();
    passScene.add(passMesh);
  }
  return { scene: passScene, mesh: passMesh };
}

export interface PassTarget {
  /** null: the canvas, in the viewport and scissor already set. */
  target: THREE.WebGLRenderTarget | null;
  face?: number;
  level?: number;
  /** Viewport size in pixels of the level written (default: the target's size >> level). */
  size?: [number, number];
  /** Draw only these pixels of the level (a band of a pass split across frames, src/gl/core/gpuSteps.ts). */
  scissor?: Rect;
}

/**
 * Draw `material` over the whole of a target (or the current viewport of the canvas), without
 * clearing: every pass writes every pixel. The previous render target, face and level are
 * restored afterwards.
 */
export function drawFullscreen(renderer: THREE.WebGLRenderer, material: THREE.Material, where: PassTarget): void {
  const { scene, mesh } = pass();
  mesh.material = material;
  const autoClear = renderer.autoClear;
  renderer.autoClear = false;
  const t = where.target;
  if (t) {
    const level = where.level ?? 0;
    const [w, h] = where.size ?? [Math.max(1, t.width >> level), Math.max(1, t.height >> level)];
    t.viewport.set(0, 0, w, h);
    const r = where.scissor;
    if (r) t.scissor.set(r.x, r.y, r.width, r.height);
    t.scissorTest = r !== undefined;
  }
  withTarget(renderer, where, () => renderer.render(scene, passCamera));
  if (t) t.scissorTest = false;
  renderer.autoClear = autoClear;
}

/**
 * Have three.js create (compile and link) `material`'s program for the fullscreen pass into
 * `where`, without drawing: the driver links while the page goes on (src/gl/core/gpuSteps.ts
 * waits on a fence). Bound to the same target as the draws, so the draw finds the same program.
 */
export function compileFullscreen(renderer: THREE.WebGLRenderer, material: THREE.Material, where: PassTarget): void {
  const { scene, mesh } = pass();
  mesh.material = material;
  withTarget(renderer, where, () => renderer.compile(scene, passCamera));
}

/** Run `f` with `where.target` (face, level) bound, then the previous target again. */
function withTarget(renderer: THREE.WebGLRenderer, where: PassTarget, f: () => void): void {
  const previous = renderer.getRenderTarget();
  const previousFace = renderer.getActiveCubeFace();
  const previousLevel = renderer.getActiveMipmapLevel();
  if (where.target) renderer.setRenderTarget(where.target, where.face ?? 0, where.level ?? 0);
  f();
  if (where.target) renderer.setRenderTarget(previous, previousFace, previousLevel);
}
