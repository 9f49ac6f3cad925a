/**
 * GPU timing on this machine: there is no EXT_disjoint_timer_query and gl.finish() returns at
 * once, so a stage is timed from before its draws to after a read-back of one texel of what it
 * wrote (the read-back cannot return before the draws it depends on have finished).
 */
import * as THREE from 'three';

const scratch = new Float32Array(4);
const scratchHalf = new Uint16Array(4);

/** Block until the GPU has finished writing `target` (face `face` of a cube target). */
export function syncRead(renderer: THREE.WebGLRenderer, target: THREE.WebGLRenderTarget, face?: number): void {
  const half = target.texture.type === THREE.HalfFloatType;
  const cubeFace = (target as THREE.WebGLCubeRenderTarget).isWebGLCubeRenderTarget ? (face ?? 0) : undefined;
  renderer.readRenderTargetPixels(target, 0, 0, 1, 1, half ? scratchHalf : scratch, cubeFace);
}
