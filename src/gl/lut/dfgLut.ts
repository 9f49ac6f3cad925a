/**
 * The split-sum DFG LUT (Karis 2013, "Real Shading in Unreal Engine 4", eq. 8): generated on the
 * GPU once per renderer (page) per geometry model and size, and shared by every widget that
 * needs it (<pbr-furnace>'s fast path, the IBL widgets).
 *
 *   import { getDfgLut } from './dfgLut';
 *   const lut = getDfgLut(renderer, 'schlick-ggx');   // THREE.Texture, size x size, (scale, bias, t) in .rgb
 *   // GLSL: #include "furnace/dfgLut.glsl", then sampleDfgLut(uLut, NdotV, roughness)
 *
 * Layout: texel (i, j) holds (scale, bias, t) at n.v = i / (N - 1), roughness = j / (N - 1)
 * (floored at TABLE_MIN_NDOTV and MIN_ROUGHNESS), the node layout of the TS splitSumTable, written
 * by shaders/ibl/dfgLut.frag: scale and bias by GGX visible-normal sampling as a product rule
 * clipped at the horizon (splitSumClipped), t the fitted dominant-direction mix of the split sum
 * (dominantDirectionMix, src/brdf/integrate/dominantDirection.ts). Sample it at
 * u (N - 1) / N + 0.5 / N (shaders/furnace/dfgLut.glsl, dfgLutUv) so that n.v = 0 and 1,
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
import { buildShader } from '../core/shaderLoader';
import { dfgLutDefines, type DfgLutStrategy } from './defines';

/**
 * Default side: 128 (UE4's and Filament's size). Linear interpolation between its nodes errs by
 * at most 1.8e-4 in E over n.v >= 0.078 (the rim pixel of a 49-pixel furnace sphere), against
 * 4e-3 for a 32-wide table (measured against splitSum quadrature at r = 0.05 .. 1); the furnace
 * test holds the fast path within 3e-3 of directionalAlbedo at every pixel.
 */
export const DFG_LUT_DEFAULT_SIZE = 128;
/**
 * Integrand evaluations per texel and how they are placed: the clipped VNDF product rule at 256
 * errs by < 1e-3 against the quadrature, where Hammersley VNDF needs 1024 for 1.4e-3
 * (tests/gpu/lut.spec.ts, npm run bench).
 */
export const DFG_LUT_SAMPLES = 256;
export const DFG_LUT_STRATEGY: DfgLutStrategy = 'vndf-clipped';

interface LutEntry {
  target: THREE.WebGLRenderTarget;
  geometry: GeometryModel;
  size: number;
  generations: number;
  /** readDfgLut's read-back of the current contents; null until read and after each generate(). */
  nodes: Float32Array | null;
}

interface RendererLuts {
  entries: Map<string, LutEntry>;
  scene: THREE.Scene;
  camera: THREE.Camera;
  mesh: THREE.Mesh;
}

const perRenderer = new WeakMap<THREE.WebGLRenderer, RendererLuts>();
const materials = new Map<string, THREE.RawShaderMaterial>();
let totalGenerations = 0;

/** The shared LUT of a geometry model (generated on the first call for this renderer). */
export function getDfgLut(renderer: THREE.WebGLRenderer, geometry: GeometryModel, size = DFG_LUT_DEFAULT_SIZE): THREE.Texture {
  if (!GEOMETRY_MODELS.includes(geometry)) throw new RangeError(`getDfgLut: unknown geometry model "${String(geometry)}"`);
  if (!Number.isInteger(size) || size < 2 || size > 1024) throw new RangeError(`getDfgLut: size must be an integer in [2, 1024], got ${size}`);
  const luts = rendererLuts(renderer);
  const key = `${geometry}/${size}`;
  let entry = luts.entries.get(key);
  if (!entry) {
    entry = { target: createTarget(renderer, size, geometry), geometry, size, generations: 0, nodes: null };
    luts.entries.set(key, entry);
    generate(renderer, luts, entry);
  }
  return entry.target.texture;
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
  const entry = rendererLuts(renderer).entries.get(`${geometry}/${size}`)!;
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
    half.forEach((h, k) => (rgba[k] = THREE.DataUtils.fromHalfFloat(h)));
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
    const geometry = new THREE.BufferGeometry();
    // shaders/fullscreen.vert builds its triangle from gl_VertexID; three.js counts vertices from `position`.
    geometry.setAttribute('position', new THREE.BufferAttribute(new Float32Array(9), 3));
    const mesh = new THREE.Mesh(geometry);
    mesh.frustumCulled = false;
    const scene = new THREE.Scene();
    scene.add(mesh);
    const created: RendererLuts = { entries: new Map(), scene, camera: new THREE.Camera(), mesh };
    luts = created;
    perRenderer.set(renderer, created);
    // three.js re-initialises its state in its own listener, registered before this one.
    renderer.domElement.addEventListener('webglcontextrestored', () => {
      for (const entry of created.entries.values()) generate(renderer, created, entry);
    });
  }
  return luts;
}

function createTarget(renderer: THREE.WebGLRenderer, size: number, geometry: GeometryModel): THREE.WebGLRenderTarget {
  const floatLinear = renderer.extensions.has('OES_texture_float_linear');
  const target = new THREE.WebGLRenderTarget(size, size, {
    type: floatLinear ? THREE.FloatType : THREE.HalfFloatType,
    format: THREE.RGBAFormat,
    minFilter: THREE.LinearFilter,
    magFilter: THREE.LinearFilter,
    wrapS: THREE.ClampToEdgeWrapping,
    wrapT: THREE.ClampToEdgeWrapping,
    generateMipmaps: false,
    depthBuffer: false,
    stencilBuffer: false,
  });
  target.texture.name = `dfg-lut/${geometry}/${size}`;
  target.texture.colorSpace = THREE.NoColorSpace;
  return target;
}

function lutMaterial(geometry: GeometryModel, size: number): THREE.RawShaderMaterial {
  const key = `${geometry}/${size}`;
  let material = materials.get(key);
  if (!material) {
    const vertex = buildShader('fullscreen.vert', { stage: 'vertex' });
    const fragment = buildShader('ibl/dfgLut.frag', {
      stage: 'fragment',
      defines: dfgLutDefines({ geometry, size, samples: DFG_LUT_SAMPLES, strategy: DFG_LUT_STRATEGY }),
    });
    material = new THREE.RawShaderMaterial({
      name: `dfg-lut ${key}`,
      glslVersion: THREE.GLSL3,
      vertexShader: vertex.body,
      fragmentShader: fragment.body,
      blending: THREE.NoBlending,
      depthTest: false,
      depthWrite: false,
    });
    materials.set(key, material);
  }
  return material;
}

function generate(renderer: THREE.WebGLRenderer, luts: RendererLuts, entry: LutEntry): void {
  luts.mesh.material = lutMaterial(entry.geometry, entry.size);
  const previous = renderer.getRenderTarget();
  const autoClear = renderer.autoClear;
  renderer.autoClear = false; // every texel is written
  renderer.setRenderTarget(entry.target);
  renderer.render(luts.scene, luts.camera);
  renderer.setRenderTarget(previous);
  renderer.autoClear = autoClear;
  entry.nodes = null;
  entry.generations++;
  totalGenerations++;
}
