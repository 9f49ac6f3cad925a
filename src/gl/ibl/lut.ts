/**
 * The DFG LUT (scale, bias) of the split sum. The widget uses the page's one LUT per geometry
 * model, src/gl/lut/dfgLut.ts's getDfgLut (shared with every other widget; <pbr-ibl> has it drawn in
 * steps first, dfgLutSteps); the texture holds node
 * values at n.v = i / (N - 1), roughness = j / (N - 1), sampled with dfgLookup (shaders/brdf/integrate/lutCoords.glsl).
 *
 * `buildDfgLut` renders the same shader, shaders/lut/dfgLut.frag, at any size, sample count and
 * strategy, timed: the benchmark's entry.
 */
import type * as THREE from 'three';
import type { GeometryModel } from '../../brdf/index';
import { drawFullscreen } from '../core/fullscreenPass';
import { createProgram, programCache } from '../core/programs';
import { buildShader } from '../core/shaderLoader';
import { floatTarget } from '../core/targets';
import { defineUniforms } from '../core/uniforms';
import { dfgLutDefines, type DfgLutStrategy } from '../lut/defines';
import { DFG_LUT_DEFAULT_SIZE, dfgLutMs, getDfgLut } from '../lut/dfgLut';
import { syncRead } from '../core/gpuSteps';

export type LutStrategy = DfgLutStrategy;

export interface DfgLutOptions {
  geometry: GeometryModel;
  size: number;
  samples: number;
  strategy: LutStrategy;
  /** Fit the dominant direction into the third channel (default true, as the site's LUT). */
  dominantDirection?: boolean;
}

export interface DfgLut {
  texture: THREE.Texture;
  size: number;
  /** Milliseconds to generate it (synchronised by a read-back); NaN when the peer module made it. */
  ms: number;
  /** Who made it: 'src/gl/lut/dfgLut.ts' or 'src/gl/ibl/lut.ts'. */
  source: string;
  /** The generating options, where known. */
  options: DfgLutOptions | null;
}

/** shaders/lut/dfgLut.frag reads no uniform. */
const NO_UNIFORMS = defineUniforms({});

function lutMaterial(o: DfgLutOptions): THREE.RawShaderMaterial {
  const key = `${o.geometry}/${o.size}/${o.samples}/${o.strategy}/${o.dominantDirection !== false}`;
  return programCache.get(`pbr-ibl dfgLut ${key}`, (name) =>
    createProgram(name, {
      vertex: buildShader('fullscreen.vert', { stage: 'vertex' }),
      fragment: buildShader('lut/dfgLut.frag', { stage: 'fragment', defines: dfgLutDefines(o) }),
      uniforms: NO_UNIFORMS,
      pass: true,
    }),
  ).material;
}

/** Render a DFG LUT with shaders/lut/dfgLut.frag into a new float target (the caller owns it). */
export function buildDfgLut(renderer: THREE.WebGLRenderer, o: DfgLutOptions): { target: THREE.WebGLRenderTarget; ms: number } {
  const target = floatTarget(o.size, o.size, { name: `dfg-lut/${o.geometry}/${o.size}`, filter: 'linear' });
  const t0 = performance.now();
  drawFullscreen(renderer, lutMaterial(o), { target });
  syncRead(renderer, target);
  return { target, ms: performance.now() - t0 };
}

const luts = new Map<GeometryModel, DfgLut>();

/**
 * The page's LUT for a geometry model: src/gl/lut/dfgLut.ts's, at its default size, so every widget
 * on the page (<pbr-furnace> included) shares one. Generated on first use; its time is measured
 * here only when this call is the one that generates it (NaN otherwise).
 */
export function getLut(renderer: THREE.WebGLRenderer, geometry: GeometryModel): DfgLut {
  let lut = luts.get(geometry);
  if (!lut) {
    const t0 = performance.now();
    const progressive = dfgLutMs(renderer, geometry);
    const texture = getDfgLut(renderer, geometry);
    const target = (texture as THREE.Texture & { renderTarget?: THREE.WebGLRenderTarget }).renderTarget;
    let ms = progressive;
    if (Number.isNaN(progressive) && target) {
      syncRead(renderer, target);
      ms = performance.now() - t0;
    }
    lut = { texture, size: DFG_LUT_DEFAULT_SIZE, ms, source: 'src/gl/lut/dfgLut.ts', options: null };
    luts.set(geometry, lut);
  }
  return lut;
}

/** Forget every LUT (their GPU contents are gone after a context loss). */
export function resetLuts(): void {
  luts.clear();
}
