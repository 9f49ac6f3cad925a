/**
 * The GPU side of <pbr-furnace>: a grid of spheres in a uniform environment, rendered twice into
 * RGBA32F targets and shown side by side on the widget's canvas.
 *
 * - Ground truth (shaders/furnace/truth.frag): Monte Carlo over the shader BRDF, progressive.
 *   Each `accumulate` adds a batch of sample pairs per pixel to a running sum (two targets,
 *   ping-pong: RGBA32F blending is an extension, a read of the previous sum is not).
 * - Fast path (shaders/furnace/fast.frag): split-sum DFG LUT (src/gl/lut/dfgLut.ts) plus the
 *   Kulla-Conty compensation from the energy table (src/gl/material/energyTexture.ts).
 * - Display (shaders/furnace/display.frag): both panels, as an image or a heat map of |1 - L|.
 *
 * Everything goes through the page's one THREE.WebGLRenderer (src/gl/core/renderer.ts). Programs are
 * cached per define set (geometry model, multi-scatter) and shared by every furnace on a page.
 */
import * as THREE from 'three';
import type { GeometryModel, Vec3 } from '../../brdf/index';
import { REC709_LUMINANCE } from '../../color/luminance';
import { getEnergyTexture } from '../material/energyTexture';
import { glslFloat } from '../core/glslConstants';
import { buildShader } from '../core/shaderLoader';
import { variantDefines, variantFromModel } from '../material/variants';
import { getDfgLut } from '../lut/dfgLut';
import { TONE_MAPPING_DEFINES } from '../material/programs';
import {
  FURNACE_MAX_COLUMNS, FURNACE_MAX_ROWS, FURNACE_SPHERE_MARGIN, targetSize, type CanvasLayout, type TargetSize,
} from './layout';
import { HEAT_LOG_MAX, HEAT_LOG_MIN, HEAT_STOPS } from './heatmap';
import { FURNACE_RADIANCE, PCG_DEFINES, SOBOL_BITS } from './estimator';

export { FURNACE_RADIANCE };

export type FurnaceViewMode = 'image' | 'heat-map';
const VIEW_IDS: Readonly<Record<FurnaceViewMode, number>> = { image: 0, 'heat-map': 1 };

export interface FurnaceScene {
  roughness: readonly number[];
  metallic: readonly number[];
  /** Linear RGB. */
  albedo: Vec3;
  geometry: GeometryModel;
  multiScatter: boolean;
  /** Target pixels per cell side (odd). */
  cell: number;
}

const FURNACE_DEFINES: Readonly<Record<string, string>> = {
  FURNACE_MAX_COLUMNS: String(FURNACE_MAX_COLUMNS),
  FURNACE_MAX_ROWS: String(FURNACE_MAX_ROWS),
  FURNACE_SPHERE_MARGIN: glslFloat(FURNACE_SPHERE_MARGIN),
  FURNACE_HEAT_STOPS: String(HEAT_STOPS.length),
  FURNACE_VIEW_IMAGE: String(VIEW_IDS.image),
  FURNACE_VIEW_HEAT: String(VIEW_IDS['heat-map']),
  ...PCG_DEFINES,
  SOBOL_BITS: String(SOBOL_BITS),
  // shaders/color/toneMapping.glsl names its curves (the display uses only encodeSRGB from it).
  ...TONE_MAPPING_DEFINES,
};

/** The loader's sources of one furnace program (also compiled by tests/glsl/furnace-shaders.test.ts). */
export function buildFurnaceShaders(entry: 'truth' | 'fast' | 'display', geometry: GeometryModel = 'schlick-ggx', multiScatter = false) {
  // The truth evaluates the BRDF single-scattering and adds the Kulla-Conty lobe itself, with its
  // per-pixel constants hoisted out of the sample loop (shaders/furnace/truth.frag).
  const brdfMultiScatter = entry === 'fast' && multiScatter;
  const defines = entry === 'display' ? {} : variantDefines(variantFromModel({ geometry, multiScatter: brdfMultiScatter }));
  return {
    vertex: buildShader('fullscreen.vert', { stage: 'vertex' }),
    fragment: buildShader(`furnace/${entry}.frag`, {
      stage: 'fragment',
      defines: { ...defines, ...FURNACE_DEFINES, FURNACE_MULTI_SCATTER: multiScatter ? '1' : '0' },
    }),
  };
}

const programs = new Map<string, THREE.RawShaderMaterial>();

function program(entry: 'truth' | 'fast' | 'display', geometry: GeometryModel, multiScatter: boolean): THREE.RawShaderMaterial {
  const key = entry === 'display' ? entry : `${entry}/${geometry}/${multiScatter ? 'ms' : 'ss'}`;
  let material = programs.get(key);
  if (!material) {
    const { vertex, fragment } = buildFurnaceShaders(entry, geometry, multiScatter);
    const uniforms: Record<string, THREE.IUniform> = {
      uRadiance: { value: FURNACE_RADIANCE },
      uAlbedo: { value: new THREE.Vector3(1, 1, 1) },
      uRoughness: { value: new Array<number>(FURNACE_MAX_COLUMNS).fill(0) },
      uMetallic: { value: new Array<number>(FURNACE_MAX_ROWS).fill(0) },
      uRows: { value: 1 },
      uColumns: { value: 1 },
      uCell: { value: 1 },
      uPrevious: { value: null },
      uKeepPrevious: { value: false },
      uFirstSample: { value: 0 },
      uSampleCount: { value: 0 },
      uDfgLut: { value: null },
      uSource: { value: null },
      uScale: { value: 1 },
      uView: { value: 0 },
      uPanelTopLeft: { value: new THREE.Vector2() },
      uCellPx: { value: 1 },
      uPitch: { value: new THREE.Vector2(1, 1) },
      uLuminance: { value: new THREE.Vector3(...REC709_LUMINANCE) },
      uLogRange: { value: new THREE.Vector2(HEAT_LOG_MIN, HEAT_LOG_MAX) },
      uStops: { value: HEAT_STOPS.map((c) => new THREE.Vector3(...c)) },
    };
    if (entry !== 'display' && multiScatter) uniforms.uEnergyTable = { value: getEnergyTexture(geometry) };
    material = new THREE.RawShaderMaterial({
      name: `pbr-furnace ${key}`,
      glslVersion: THREE.GLSL3,
      vertexShader: vertex.body,
      fragmentShader: fragment.body,
      uniforms,
      blending: THREE.NoBlending,
      depthTest: false,
      depthWrite: false,
    });
    programs.set(key, material);
  }
  return material;
}

function floatTarget(width: number, height: number, name: string): THREE.WebGLRenderTarget {
  const target = new THREE.WebGLRenderTarget(width, height, {
    type: THREE.FloatType,
    format: THREE.RGBAFormat,
    minFilter: THREE.NearestFilter,
    magFilter: THREE.NearestFilter,
    generateMipmaps: false,
    depthBuffer: false,
    stencilBuffer: false,
  });
  target.texture.name = name;
  target.texture.colorSpace = THREE.NoColorSpace;
  return target;
}

let fullscreenGeometry: THREE.BufferGeometry | null = null;

function fullscreenTriangle(): THREE.BufferGeometry {
  if (!fullscreenGeometry) {
    fullscreenGeometry = new THREE.BufferGeometry();
    // shaders/fullscreen.vert builds the triangle from gl_VertexID; three.js counts vertices from `position`.
    fullscreenGeometry.setAttribute('position', new THREE.BufferAttribute(new Float32Array(9), 3));
  }
  return fullscreenGeometry;
}

export class FurnaceView {
  private readonly scene = new THREE.Scene();
  private readonly camera = new THREE.Camera();
  private readonly mesh = new THREE.Mesh(fullscreenTriangle());
  private sums: [THREE.WebGLRenderTarget, THREE.WebGLRenderTarget] | null = null;
  private fast: THREE.WebGLRenderTarget | null = null;
  private current = 0;
  private state: FurnaceScene | null = null;
  size: TargetSize | null = null;
  /** Sample pairs per pixel in the running sum. */
  samples = 0;

  constructor() {
    this.mesh.frustumCulled = false;
    this.scene.add(this.mesh);
  }

  /** Set what is rendered; the running sum restarts (call after any change). */
  configure(state: FurnaceScene): void {
    this.state = state;
    const size = targetSize(state.roughness.length, state.metallic.length, state.cell);
    if (!this.size || size.width !== this.size.width || size.height !== this.size.height) {
      this.disposeTargets();
      this.sums = [floatTarget(size.width, size.height, 'furnace-sum-a'), floatTarget(size.width, size.height, 'furnace-sum-b')];
      this.fast = floatTarget(size.width, size.height, 'furnace-fast');
    }
    this.size = size;
    this.samples = 0;
  }

  /** Forget the running sum (after a context loss its contents are gone). */
  restart(): void {
    this.samples = 0;
  }

  private setSceneUniforms(material: THREE.RawShaderMaterial): void {
    const s = this.state!;
    const u = material.uniforms;
    (u.uAlbedo!.value as THREE.Vector3).set(s.albedo[0], s.albedo[1], s.albedo[2]);
    const r = u.uRoughness!.value as number[];
    const m = u.uMetallic!.value as number[];
    for (let i = 0; i < FURNACE_MAX_COLUMNS; i++) r[i] = s.roughness[i] ?? 0;
    for (let j = 0; j < FURNACE_MAX_ROWS; j++) m[j] = s.metallic[j] ?? 0;
    u.uRows!.value = s.metallic.length;
    u.uColumns!.value = s.roughness.length;
    u.uCell!.value = s.cell;
    material.uniformsNeedUpdate = true;
  }

  private pass(renderer: THREE.WebGLRenderer, material: THREE.RawShaderMaterial, target: THREE.WebGLRenderTarget): void {
    this.mesh.material = material;
    const previous = renderer.getRenderTarget();
    const autoClear = renderer.autoClear;
    renderer.autoClear = false; // every texel is written
    renderer.setRenderTarget(target);
    renderer.render(this.scene, this.camera);
    renderer.setRenderTarget(previous);
    renderer.autoClear = autoClear;
  }

  /** Add `count` sample pairs per pixel to the ground truth. */
  accumulate(renderer: THREE.WebGLRenderer, count: number): void {
    const s = this.state;
    if (!s || !this.sums || count <= 0) return;
    const material = program('truth', s.geometry, s.multiScatter);
    this.setSceneUniforms(material);
    const u = material.uniforms;
    const from = this.sums[this.current]!;
    const to = this.sums[1 - this.current]!;
    u.uPrevious!.value = from.texture;
    u.uKeepPrevious!.value = this.samples > 0;
    u.uFirstSample!.value = this.samples;
    u.uSampleCount!.value = count;
    this.pass(renderer, material, to);
    this.current = 1 - this.current;
    this.samples += count;
  }

  /** Render the fast path (once per configuration). */
  renderFast(renderer: THREE.WebGLRenderer): void {
    const s = this.state;
    if (!s || !this.fast) return;
    const material = program('fast', s.geometry, s.multiScatter);
    this.setSceneUniforms(material);
    material.uniforms.uDfgLut!.value = getDfgLut(renderer, s.geometry);
    this.pass(renderer, material, this.fast);
  }

  /** The running sum (divide by `samples`) as read back: RGBA floats, bottom row first. */
  readTruth(renderer: THREE.WebGLRenderer, into?: Float32Array): Float32Array {
    return this.read(renderer, this.sums?.[this.current] ?? null, into);
  }

  /** The fast path's radiance as read back. */
  readFast(renderer: THREE.WebGLRenderer, into?: Float32Array): Float32Array {
    return this.read(renderer, this.fast, into);
  }

  private read(renderer: THREE.WebGLRenderer, target: THREE.WebGLRenderTarget | null, into?: Float32Array): Float32Array {
    const size = this.size;
    if (!target || !size) return new Float32Array(0);
    const out = into && into.length === size.width * size.height * 4 ? into : new Float32Array(size.width * size.height * 4);
    renderer.readRenderTargetPixels(target, 0, 0, size.width, size.height, out);
    return out;
  }

  /**
   * Draw both panels into the canvas rectangle the page renderer set (width x height device
   * pixels): the clear colour behind, then one draw per panel.
   */
  composite(renderer: THREE.WebGLRenderer, width: number, height: number, layout: CanvasLayout, view: FurnaceViewMode, background: THREE.Color): void {
    const s = this.state;
    if (!s || !this.sums || !this.fast) return;
    renderer.setClearColor(background, 1);
    renderer.clear(true, false, false);
    const scale = Math.min(width / layout.width, height / layout.height);
    const material = program('display', s.geometry, false);
    this.setSceneUniforms(material);
    const u = material.uniforms;
    u.uView!.value = VIEW_IDS[view];
    u.uCellPx!.value = scale;
    (u.uPitch!.value as THREE.Vector2).set(layout.pitch.x * scale, layout.pitch.y * scale);
    const sources: [THREE.Texture, number][] = [
      [this.sums[this.current]!.texture, this.samples > 0 ? 1 / this.samples : 0],
      [this.fast.texture, 1],
    ];
    this.mesh.material = material;
    const autoClear = renderer.autoClear;
    renderer.autoClear = false; // one clear (above) for both panels
    layout.panels.forEach((panel, k) => {
      const [texture, sourceScale] = sources[k]!;
      u.uSource!.value = texture;
      u.uScale!.value = sourceScale;
      // GL coordinates: y up from the bottom of the canvas rectangle.
      (u.uPanelTopLeft!.value as THREE.Vector2).set(panel.cells.x * scale, height - panel.cells.y * scale);
      material.uniformsNeedUpdate = true;
      renderer.render(this.scene, this.camera);
    });
    renderer.autoClear = autoClear;
  }

  private disposeTargets(): void {
    this.sums?.forEach((t) => t.dispose());
    this.fast?.dispose();
    this.sums = null;
    this.fast = null;
  }

  dispose(): void {
    this.disposeTargets();
  }
}
