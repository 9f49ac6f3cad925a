/**
 * The split-sum DFG LUT (Karis 2013, "Real Shading in Unreal Engine 4", eq. 8): generated on the
 * GPU once per renderer (page) per geometry model and size, and shared by every widget that
 * needs it (<pbr-furnace>'s fast path, the IBL widgets).
 *
 *   import { getDfgLut } from './dfgLut';
 *   const lut = getDfgLut(renderer, 'schlick-ggx');   // THREE.Texture, size x size, (scale, bias, t) in .rgb
 *   // GLSL: #include "brdf/integrate/lutCoords.glsl", then dfgLookup(uLut, lutSize, NdotV, roughness)
 *
 * Layout: texel (i, j) holds (scale, bias, t) at n.v = i / (N - 1), roughness = j / (N - 1)
 * (floored at TABLE_MIN_NDOTV and MIN_ROUGHNESS), the node layout of the TS splitSumTable, written
 * by shaders/lut/dfgLut.frag: scale and bias by GGX visible-normal sampling as a product rule
 * clipped at the horizon (splitSumClipped), t the fitted dominant-direction mix of the split sum
 * (dominantDirectionMix, src/brdf/integrate/dominantDirection.ts). Sample it at
 * u (N - 1) / N + 0.5 / N (dfgLutUv in shaders/brdf/integrate/lutCoords.glsl) so that n.v = 0 and 1,
 * roughness 0 and 1 land on texel centres: the edges are the table's exact nodes, not
 * extrapolations (three.js's 16 x 16 table, addressed at texel centres, reads 0.345 at
 * roughness 1 facing the viewer where the exact value is 0.307).
 * Linear filtering: RGBA32F where OES_texture_float_linear exists, else RGBA16F (always
 * filterable; 11-bit mantissa, 5e-4 relative, far below the LUT's Monte Carlo error).
 *
 * The texture is generated once, then only read; a lost context is handled by regenerating it
 * into the same texture object when the context comes back, so holders of the texture keep a
 * valid one.
 */
import * as THREE from 'three';
import type { GeometryModel } from '../../brdf/index';
import { GEOMETRY_MODELS } from '../../brdf/index';
import { compileFullscreen, drawFullscreen } from '../core/fullscreenPass';
import { createProgram, programCache } from '../core/programs';
import { buildShader } from '../core/shaderLoader';
import { filterableFloatType, floatTarget } from '../core/targets';
import { defineUniforms } from '../core/uniforms';
import { bandSizer, syncRead, warmUp, type Rect, type Steps } from '../core/gpuSteps';
import { dfgLutDefines, type DfgLutStrategy } from './defines';

/**
 * Default side: 128 (UE4's and Filament's size), fine enough that linear interpolation between
 * its nodes keeps the furnace's fast path within 3e-3 of directionalAlbedo at every pixel
 * (tests/e2e/furnace-widget.spec.ts).
 */
export const DFG_LUT_DEFAULT_SIZE = 128;
/**
 * Integrand evaluations per texel and how they are placed: the clipped VNDF product rule, which
 * meets tests/gpu/lut.spec.ts's bar against the quadrature at 256 evaluations where Hammersley
 * VNDF does not (the spec and npm run bench print both errors).
 */
export const DFG_LUT_SAMPLES = 256;
export const DFG_LUT_STRATEGY: DfgLutStrategy = 'vndf-clipped';

interface LutEntry {
  target: THREE.WebGLRenderTarget;
  geometry: GeometryModel;
  size: number;
  generations: number;
  /** Rows written so far (size: complete). dfgLutSteps writes them a band at a time. */
  rows: number;
  /** GPU time of the bands that made it (ms, each timed to a read-back); NaN for a one-draw generate(). */
  ms: number;
  /** readDfgLut's read-back of the current contents; null until read and after each generate(). */
  nodes: Float32Array | null;
}

/** The LUTs generated for one renderer, by `${geometry}/${size}`. */
type RendererLuts = Map<string, LutEntry>;

const perRenderer = new WeakMap<THREE.WebGLRenderer, RendererLuts>();
/** shaders/lut/dfgLut.frag reads no uniform: everything it needs is a define. */
const NO_UNIFORMS = defineUniforms({});
let totalGenerations = 0;

/** The shared LUT of a geometry model (generated on the first call for this renderer). */
export function getDfgLut(renderer: THREE.WebGLRenderer, geometry: GeometryModel, size = DFG_LUT_DEFAULT_SIZE): THREE.Texture {
  const entry = lutEntry(renderer, geometry, size);
  if (entry.rows < size) generate(renderer, entry);
  return entry.target.texture;
}

/**
 * The same LUT, drawn a band of rows per step (src/gl/core/gpuSteps.ts) so that a page keeps
 * responding while it is made (one draw of it took 800 ms here). Ends once the LUT is complete;
 * getDfgLut then returns it without drawing.
 */
export function* dfgLutSteps(renderer: THREE.WebGLRenderer, geometry: GeometryModel, size = DFG_LUT_DEFAULT_SIZE): Steps {
  const entry = lutEntry(renderer, geometry, size);
  if (entry.rows >= size) return;
  const material = lutMaterial(geometry, size);
  const drawRows = (rect: Rect) => drawFullscreen(renderer, material, { target: entry.target, scissor: rect });
  yield* warmUp(renderer, material, drawRows, () => compileFullscreen(renderer, material, { target: entry.target }), false);
  while (entry.rows < size) {
    const rows = Math.min(size - entry.rows, bandSizer.rows('dfg-lut', size * DFG_LUT_SAMPLES, size));
    const t0 = performance.now();
    drawRows({ x: 0, y: entry.rows, width: size, height: rows });
    syncRead(renderer, entry.target);
    const ms = performance.now() - t0;
    bandSizer.record('dfg-lut', rows, size * DFG_LUT_SAMPLES, ms);
    entry.ms += ms;
    entry.rows += rows;
    if (entry.rows >= size) finished(entry);
    yield 'step';
  }
}

function lutEntry(renderer: THREE.WebGLRenderer, geometry: GeometryModel, size: number): LutEntry {
  if (!GEOMETRY_MODELS.includes(geometry)) throw new RangeError(`getDfgLut: unknown geometry model "${String(geometry)}"`);
  if (!Number.isInteger(size) || size < 2 || size > 1024) throw new RangeError(`getDfgLut: size must be an integer in [2, 1024], got ${size}`);
  const luts = rendererLuts(renderer);
  const key = `${geometry}/${size}`;
  let entry = luts.get(key);
  if (!entry) {
    const target = floatTarget(size, size, { name: `dfg-lut/${geometry}/${size}`, filter: 'linear', type: filterableFloatType(renderer) });
    entry = { target, geometry, size, generations: 0, rows: 0, ms: 0, nodes: null };
    luts.set(key, entry);
  }
  return entry;
}

/** How many LUTs were rendered on this page (each geometry and size once, plus context restores). */
export function dfgLutGenerations(): number {
  return totalGenerations;
}

/**
 * The LUT's texels read back, (scale, bias) interleaved, row j (roughness) after row j - 1: for
 * tests and the IBL widget's readout. The synchronous read-back runs once per LUT (and again
 * after a context restore regenerates it); every caller gets the same array: do not modify it.
 */
export function readDfgLut(renderer: THREE.WebGLRenderer, geometry: GeometryModel, size = DFG_LUT_DEFAULT_SIZE): Float32Array {
  getDfgLut(renderer, geometry, size);
  const entry = rendererLuts(renderer).get(`${geometry}/${size}`)!;
  entry.nodes ??= readNodes(renderer, entry);
  return entry.nodes;
}

function readNodes(renderer: THREE.WebGLRenderer, entry: LutEntry): Float32Array {
  const size = entry.size;
  const rgba = new Float32Array(size * size * 4);
  if (entry.target.texture.type === THREE.FloatType) {
    renderer.readRenderTargetPixels(entry.target, 0, 0, size, size, rgba);
  } else {
    const half = new Uint16Array(size * size * 4);
    renderer.readRenderTargetPixels(entry.target, 0, 0, size, size, half);
    half.forEach((h, k) => {
      rgba[k] = THREE.DataUtils.fromHalfFloat(h);
    });
  }
  const out = new Float32Array(size * size * 2);
  for (let k = 0; k < size * size; k++) {
    out[k * 2] = rgba[k * 4]!;
    out[k * 2 + 1] = rgba[k * 4 + 1]!;
  }
  return out;
}

function rendererLuts(renderer: THREE.WebGLRenderer): RendererLuts {
  let luts = perRenderer.get(renderer);
  if (!luts) {
    const created: RendererLuts = new Map();
    luts = created;
    perRenderer.set(renderer, created);
    // three.js re-initialises its state in its own listener, registered before this one.
    renderer.domElement.addEventListener('webglcontextrestored', () => {
      for (const entry of created.values()) {
        entry.rows = 0;
        generate(renderer, entry);
      }
    });
  }
  return luts;
}

function lutMaterial(geometry: GeometryModel, size: number): THREE.RawShaderMaterial {
  return programCache.get(`dfg-lut ${geometry}/${size}`, (name) =>
    createProgram(name, {
      vertex: buildShader('fullscreen.vert', { stage: 'vertex' }),
      fragment: buildShader('lut/dfgLut.frag', {
        stage: 'fragment',
        defines: dfgLutDefines({ geometry, size, samples: DFG_LUT_SAMPLES, strategy: DFG_LUT_STRATEGY }),
      }),
      uniforms: NO_UNIFORMS,
      pass: true,
    }),
  ).material;
}

/** Draw the rows not yet written, at once (all of them after a context restore). */
function generate(renderer: THREE.WebGLRenderer, entry: LutEntry): void {
  const { size } = entry;
  drawFullscreen(renderer, lutMaterial(entry.geometry, size), {
    target: entry.target,
    scissor: { x: 0, y: entry.rows, width: size, height: size - entry.rows },
  });
  entry.rows = size;
  entry.ms = Number.NaN;
  finished(entry);
}

/** The GPU time of the LUT's bands (dfgLutSteps), NaN if it was drawn at once or is not complete. */
export function dfgLutMs(renderer: THREE.WebGLRenderer, geometry: GeometryModel, size = DFG_LUT_DEFAULT_SIZE): number {
  const entry = rendererLuts(renderer).get(`${geometry}/${size}`);
  return entry && entry.rows >= size ? entry.ms : Number.NaN;
}

function finished(entry: LutEntry): void {
  entry.nodes = null;
  entry.generations++;
  totalGenerations++;
}
