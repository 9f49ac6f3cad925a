/**
 * The split-sum DFG LUT (Karis 2013, "Real Shading in Unreal Engine 4", eq. 8), once per renderer
 * (page) per geometry model and size, shared by every widget that needs it (<pbr-furnace>'s fast
 * path, the IBL widgets). At the default size it is data: the float64 quadrature's table, made at
 * build time (src/brdf/data/dfgLut.ts, 96 kB a model, 7.6e-6 of the quadrature), fetched and
 * uploaded instead of drawn (185 ms of SwiftShader's GPU a model). Any other size, a table that
 * cannot be fetched, and `{ source: 'gpu' }` (the benchmark, the lesson on how it is made) draw
 * it on the GPU as below.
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
import { DFG_LUT_CHANNELS, DFG_LUT_TABLE_SIZE, decodeDfgLut } from '../../brdf/data/dfgLut';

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

/** Where a LUT comes from: the shipped table (default size) or the GPU generator. */
export type DfgLutSource = 'shipped' | 'gpu';

/**
 * The shipped tables' URLs (src/brdf/data/dfg-lut-<model>.bin), each from a module of its own:
 * Vite copies each table into the site's build, and the widget bundle (which inlines assets)
 * holds each in its own chunk, so a page fetches the models it uses and no other.
 */
const SHIPPED_URLS: Readonly<Record<GeometryModel, () => Promise<{ default: string }>>> = {
  'schlick-ggx': () => import('../../brdf/data/dfgLutUrl/schlick-ggx'),
  'smith-separable': () => import('../../brdf/data/dfgLutUrl/smith-separable'),
  'smith-height-correlated': () => import('../../brdf/data/dfgLutUrl/smith-height-correlated'),
};

/** A shipped table of one model, fetched once per page: its texels, or null if it could not be had (then the GPU draws it). */
const shippedTables = new Map<GeometryModel, { state: 'loading' | 'ready' | 'failed'; texels: Float64Array | null; ms: number }>();

function shippedTable(geometry: GeometryModel) {
  let entry = shippedTables.get(geometry);
  if (!entry) {
    const created = { state: 'loading' as 'loading' | 'ready' | 'failed', texels: null as Float64Array | null, ms: Number.NaN };
    entry = created;
    shippedTables.set(geometry, created);
    const t0 = performance.now();
    SHIPPED_URLS[geometry]()
      .then((m) => fetch(m.default))
      .then((r) => (r.ok ? r.arrayBuffer() : Promise.reject(new Error(`${r.status} ${r.statusText}`))))
      .then((bytes) => {
        created.texels = decodeDfgLut(new Uint8Array(bytes));
        created.state = 'ready';
        created.ms = performance.now() - t0;
      })
      .catch((e: unknown) => {
        console.info(`PBR Lab: the DFG LUT of ${geometry} is drawn on the GPU (its table did not load: ${e instanceof Error ? e.message : String(e)}).`);
        created.state = 'failed';
      });
  }
  return entry;
}

interface LutEntry {
  /** The GPU generator's target (made when the GPU draws this LUT). */
  target: THREE.WebGLRenderTarget | null;
  /** The shipped table, uploaded (when this LUT is data). */
  data: THREE.DataTexture | null;
  geometry: GeometryModel;
  size: number;
  generations: number;
  /** Rows written so far (size: complete). dfgLutSteps writes them a band at a time. */
  rows: number;
  /** GPU time of the bands that made it (ms, each timed to a read-back); NaN for a one-draw generate(). */
  ms: number;
  /** readDfgLut's read-back of the current contents; null until read and after each generate(). */
  nodes: Float32Array | null;
  source: DfgLutSource;
}

/** The LUTs generated for one renderer, by `${geometry}/${size}`. */
type RendererLuts = Map<string, LutEntry>;

const perRenderer = new WeakMap<THREE.WebGLRenderer, RendererLuts>();
/** shaders/lut/dfgLut.frag reads no uniform: everything it needs is a define. */
const NO_UNIFORMS = defineUniforms({});
let totalGenerations = 0;

/**
 * The shared LUT of a geometry model: the shipped table once it has loaded (dfgLutSteps waits
 * for it), else drawn on the GPU on the first call for this renderer.
 */
export function getDfgLut(renderer: THREE.WebGLRenderer, geometry: GeometryModel, size = DFG_LUT_DEFAULT_SIZE): THREE.Texture {
  const entry = lutEntry(renderer, geometry, size);
  if (entry.data) return entry.data;
  if (entry.rows < size && !uploadShipped(renderer, entry)) generate(renderer, entry);
  return entry.data ?? gpuTarget(renderer, entry).texture;
}

/** Upload the shipped table into this entry if it has loaded; false if the GPU must draw it. */
function uploadShipped(renderer: THREE.WebGLRenderer, entry: LutEntry): boolean {
  if (entry.size !== DFG_LUT_TABLE_SIZE || entry.source !== 'shipped' || entry.rows > 0) return false;
  const table = shippedTable(entry.geometry);
  if (table.state !== 'ready' || !table.texels) return false;
  const { size } = entry;
  const type = filterableFloatType(renderer);
  const rgba = new Float32Array(size * size * 4);
  for (let k = 0; k < size * size; k++) {
    for (let c = 0; c < DFG_LUT_CHANNELS; c++) rgba[4 * k + c] = table.texels[k * DFG_LUT_CHANNELS + c]!;
    rgba[4 * k + 3] = 1;
  }
  const pixels = type === THREE.FloatType ? rgba : Uint16Array.from(rgba, (v) => THREE.DataUtils.toHalfFloat(v));
  const texture = new THREE.DataTexture(pixels, size, size, THREE.RGBAFormat, type);
  texture.name = `dfg-lut/${entry.geometry}/${size} (shipped)`;
  texture.magFilter = THREE.LinearFilter;
  texture.minFilter = THREE.LinearFilter;
  texture.generateMipmaps = false;
  texture.needsUpdate = true;
  entry.data = texture;
  entry.rows = size;
  entry.ms = table.ms;
  finished(entry);
  entry.nodes = scaleBias(table.texels, size);
  return true;
}

/** (scale, bias) of interleaved (scale, bias, t) texels, as readDfgLut gives them. */
function scaleBias(texels: Float64Array, size: number): Float32Array {
  const out = new Float32Array(size * size * 2);
  for (let k = 0; k < size * size; k++) {
    out[2 * k] = texels[k * DFG_LUT_CHANNELS]!;
    out[2 * k + 1] = texels[k * DFG_LUT_CHANNELS + 1]!;
  }
  return out;
}

function gpuTarget(renderer: THREE.WebGLRenderer, entry: LutEntry): THREE.WebGLRenderTarget {
  entry.target ??= floatTarget(entry.size, entry.size, {
    name: `dfg-lut/${entry.geometry}/${entry.size}`,
    filter: 'linear',
    type: filterableFloatType(renderer),
  });
  return entry.target;
}

/**
 * The same LUT, drawn a band of rows per step (src/gl/core/gpuSteps.ts) so that a page keeps
 * responding while it is made (one draw of it took 800 ms here). Ends once the LUT is complete;
 * getDfgLut then returns it without drawing.
 */
export function* dfgLutSteps(renderer: THREE.WebGLRenderer, geometry: GeometryModel, size = DFG_LUT_DEFAULT_SIZE, source: DfgLutSource = 'shipped'): Steps {
  const entry = lutEntry(renderer, geometry, size, source);
  if (entry.rows >= size) return;
  // The shipped table: wait for it (no GPU work), then upload it.
  if (entry.source === 'shipped' && size === DFG_LUT_TABLE_SIZE) {
    while (shippedTable(geometry).state === 'loading') yield 'wait';
    if (uploadShipped(renderer, entry)) return;
  }
  const target = gpuTarget(renderer, entry);
  const material = lutMaterial(geometry, size);
  const drawRows = (rect: Rect) => drawFullscreen(renderer, material, { target, scissor: rect });
  yield* warmUp(renderer, material, drawRows, () => compileFullscreen(renderer, material, { target }), false);
  while (entry.rows < size) {
    const rows = Math.min(size - entry.rows, bandSizer.rows('dfg-lut', size * DFG_LUT_SAMPLES, size));
    const t0 = performance.now();
    drawRows({ x: 0, y: entry.rows, width: size, height: rows });
    syncRead(renderer, target);
    const ms = performance.now() - t0;
    bandSizer.record('dfg-lut', rows, size * DFG_LUT_SAMPLES, ms);
    entry.ms += ms;
    entry.rows += rows;
    if (entry.rows >= size) finished(entry);
    yield 'step';
  }
}

/**
 * The page's entry of a LUT; `source` is how it is made, fixed by the first caller (the GPU
 * generator's own checks ask for 'gpu' before any widget draws).
 */
function lutEntry(renderer: THREE.WebGLRenderer, geometry: GeometryModel, size: number, source: DfgLutSource = 'shipped'): LutEntry {
  if (!GEOMETRY_MODELS.includes(geometry)) throw new RangeError(`getDfgLut: unknown geometry model "${String(geometry)}"`);
  if (!Number.isInteger(size) || size < 2 || size > 1024) throw new RangeError(`getDfgLut: size must be an integer in [2, 1024], got ${size}`);
  const luts = rendererLuts(renderer);
  const key = `${geometry}/${size}`;
  let entry = luts.get(key);
  if (!entry) {
    entry = { target: null, data: null, source, geometry, size, generations: 0, rows: 0, ms: 0, nodes: null };
    luts.set(key, entry);
  }
  return entry;
}

/** How many LUTs were made on this page, drawn or uploaded (each geometry and size once, plus context restores). */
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
  const target = gpuTarget(renderer, entry);
  const rgba = new Float32Array(size * size * 4);
  if (target.texture.type === THREE.FloatType) {
    renderer.readRenderTargetPixels(target, 0, 0, size, size, rgba);
  } else {
    const half = new Uint16Array(size * size * 4);
    renderer.readRenderTargetPixels(target, 0, 0, size, size, half);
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
        if (entry.data) {
          // three.js uploads the table again on its next use: made again, as a drawn one would be.
          entry.data.needsUpdate = true;
          entry.generations++;
          totalGenerations++;
          continue;
        }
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
    target: gpuTarget(renderer, entry),
    scissor: { x: 0, y: entry.rows, width: size, height: size - entry.rows },
  });
  entry.rows = size;
  entry.ms = Number.NaN;
  finished(entry);
}

/** The GPU time of the LUT's bands (dfgLutSteps), the shipped table's fetch and decode, NaN if it was drawn at once or is not complete. */
export function dfgLutMs(renderer: THREE.WebGLRenderer, geometry: GeometryModel, size = DFG_LUT_DEFAULT_SIZE): number {
  const entry = rendererLuts(renderer).get(`${geometry}/${size}`);
  return entry && entry.rows >= size ? entry.ms : Number.NaN;
}

function finished(entry: LutEntry): void {
  entry.nodes = null;
  entry.generations++;
  totalGenerations++;
}
