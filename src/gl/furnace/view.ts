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
 * Everything goes through the page's one THREE.WebGLRenderer (src/gl/core/renderer.ts) and its
 * fullscreen pass (src/gl/core/fullscreenPass.ts). Programs are cached per define set (geometry
 * model, multi-scatter) in the page's program cache and shared by every furnace on a page.
 */
import type * as THREE from 'three';
import { Color, Vector4 } from 'three';
import type { GeometryModel, Vec3 } from '../../brdf/index';
import { REC709_LUMINANCE } from '../../color/luminance';
import { compileFullscreen, drawFullscreen } from '../core/fullscreenPass';
import { prelink, startWarmUp, type Rect } from '../core/gpuSteps';
import { createProgram, programCache, type Program } from '../core/programs';
import { buildShader } from '../core/shaderLoader';
import { floatTarget } from '../core/targets';
import { bool, defineUniforms, float, floatArray, int, texture, vec2, vec3, vec3Array, type Uniforms } from '../core/uniforms';
import { getDfgLut } from '../lut/dfgLut';
import { getEnergyTexture } from '../material/energyTexture';
import { variantDefines, variantFromModel } from '../material/variants';
import { FURNACE_RADIANCE } from './estimator';
import { FURNACE_VIEW_MODES, HEAT_LOG_MAX, HEAT_LOG_MIN, HEAT_STOP_COUNT, type FurnaceViewMode } from './heatmap';
import type { CanvasTheme } from '../core/canvasTheme';
import { FURNACE_MAX_COLUMNS, FURNACE_MAX_ROWS, targetSize, type CanvasLayout, type TargetSize } from './layout';

export type { FurnaceViewMode };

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

type Entry = 'truth' | 'fast' | 'display';

/** The loader's sources of one furnace program (also compiled by tests/glsl/furnace-shaders.test.ts). */
export function buildFurnaceShaders(entry: Entry, geometry: GeometryModel = 'schlick-ggx', multiScatter = false) {
  // The truth evaluates the BRDF single-scattering and adds the Kulla-Conty lobe itself, with its
  // per-pixel constants hoisted out of the sample loop (shaders/furnace/truth.frag).
  const brdfMultiScatter = entry === 'fast' && multiScatter;
  const defines = entry === 'display' ? {} : variantDefines(variantFromModel({ geometry, multiScatter: brdfMultiScatter }));
  return {
    vertex: buildShader('fullscreen.vert', { stage: 'vertex' }),
    fragment: buildShader(`furnace/${entry}.frag`, {
      stage: 'fragment',
      defines: { ...defines, FURNACE_MULTI_SCATTER: multiScatter ? '1' : '0' },
    }),
  };
}

/** The grid every furnace program reads: rows of metallic, cells of `uCell` pixels, the environment. */
const GRID = { uRadiance: float(FURNACE_RADIANCE), uRows: int(1), uCell: int(1) };
/** The spheres' materials (truth.frag, fast.frag). */
const SPHERES = {
  uAlbedo: vec3(1, 1, 1),
  uRoughness: floatArray(FURNACE_MAX_COLUMNS),
  uMetallic: floatArray(FURNACE_MAX_ROWS),
};
const TRUTH = defineUniforms({
  ...GRID,
  ...SPHERES,
  uColumns: int(1),
  uPrevious: texture(),
  uKeepPrevious: bool(),
  uFirstSample: int(),
  uSampleCount: int(),
});
const FAST = defineUniforms({ ...GRID, ...SPHERES, uDfgLut: texture() });
const DISPLAY = defineUniforms({
  ...GRID,
  uColumns: int(1),
  uSource: texture(),
  uScale: float(1),
  uView: int(),
  uPanelTopLeft: vec2(),
  uCellPx: float(1),
  uPitch: vec2(1, 1),
  uLuminance: vec3(...REC709_LUMINANCE),
  uLogRange: vec2(HEAT_LOG_MIN, HEAT_LOG_MAX),
  uStops: vec3Array(HEAT_STOP_COUNT), // the theme's heat map, set per composite
});
/** The energy table of the Kulla-Conty lobe (src/gl/material/energyTexture.ts), with multi-scatter. */
const ENERGY = { uEnergyTable: texture() };

type GridUniforms = Uniforms<typeof GRID>;
type SphereUniforms = GridUniforms & Uniforms<typeof SPHERES>;

function withEnergyTable<P extends { readonly uniforms: Uniforms<typeof ENERGY> }>(program: P, geometry: GeometryModel): P {
  program.uniforms.uEnergyTable.value = getEnergyTexture(geometry);
  return program;
}

/** The ground truth's program of a scene's model (exported for tests/unit/gl/core/uniforms.test.ts, as the others). */
export function truthProgram(s: Pick<FurnaceScene, 'geometry' | 'multiScatter'>): Program<(typeof TRUTH)['specs']> {
  return programCache.get(`pbr-furnace truth/${s.geometry}/${s.multiScatter ? 'ms' : 'ss'}`, (name) => {
    const { vertex, fragment } = buildFurnaceShaders('truth', s.geometry, s.multiScatter);
    if (!s.multiScatter) return createProgram(name, { vertex, fragment, uniforms: TRUTH, pass: true });
    return withEnergyTable(createProgram(name, { vertex, fragment, uniforms: TRUTH.extend(ENERGY), pass: true }), s.geometry);
  });
}

export function fastProgram(s: Pick<FurnaceScene, 'geometry' | 'multiScatter'>): Program<(typeof FAST)['specs']> {
  return programCache.get(`pbr-furnace fast/${s.geometry}/${s.multiScatter ? 'ms' : 'ss'}`, (name) => {
    const { vertex, fragment } = buildFurnaceShaders('fast', s.geometry, s.multiScatter);
    if (!s.multiScatter) return createProgram(name, { vertex, fragment, uniforms: FAST, pass: true });
    return withEnergyTable(createProgram(name, { vertex, fragment, uniforms: FAST.extend(ENERGY), pass: true }), s.geometry);
  });
}

export function displayProgram(): Program<(typeof DISPLAY)['specs']> {
  return programCache.get('pbr-furnace display', (name) => {
    const { vertex, fragment } = buildFurnaceShaders('display');
    return createProgram(name, { vertex, fragment, uniforms: DISPLAY, pass: true });
  });
}

function setGrid(u: GridUniforms, s: FurnaceScene): void {
  u.uRows.value = s.metallic.length;
  u.uCell.value = s.cell;
}

function setSpheres(u: SphereUniforms, s: FurnaceScene): void {
  setGrid(u, s);
  u.uAlbedo.value.set(s.albedo[0], s.albedo[1], s.albedo[2]);
  const r = u.uRoughness.value;
  const m = u.uMetallic.value;
  for (let i = 0; i < FURNACE_MAX_COLUMNS; i++) r[i] = s.roughness[i] ?? 0;
  for (let j = 0; j < FURNACE_MAX_ROWS; j++) m[j] = s.metallic[j] ?? 0;
}

const scratchScissor = new Vector4();

export class FurnaceView {
  private readonly background = new Color();
  private sums: [THREE.WebGLRenderTarget, THREE.WebGLRenderTarget] | null = null;
  private fast: THREE.WebGLRenderTarget | null = null;
  private current = 0;
  private state: FurnaceScene | null = null;
  size: TargetSize | null = null;
  /** Sample pairs per pixel in the running sum. */
  samples = 0;

  /** Set what is rendered; the running sum restarts (call after any change). */
  configure(state: FurnaceScene): void {
    this.state = state;
    const size = targetSize(state.roughness.length, state.metallic.length, state.cell);
    if (!this.size || size.width !== this.size.width || size.height !== this.size.height) {
      this.disposeTargets();
      const target = (name: string) => floatTarget(size.width, size.height, { name });
      this.sums = [target('furnace-sum-a'), target('furnace-sum-b')];
      this.fast = target('furnace-fast');
    }
    this.size = size;
    this.samples = 0;
  }

  /** Forget the running sum (after a context loss its contents are gone). */
  restart(): void {
    this.samples = 0;
  }

  /** Add `count` sample pairs per pixel to the ground truth. */
  accumulate(renderer: THREE.WebGLRenderer, count: number): void {
    if (!this.state || !this.sums || count <= 0) return;
    this.drawTruth(renderer, count);
    this.current = 1 - this.current;
    this.samples += count;
  }

  /** The ground truth's pass of `count` sample pairs into the other sum (or its `scissor` pixels, for a warm-up). */
  private drawTruth(renderer: THREE.WebGLRenderer, count: number, scissor?: Rect): void {
    const s = this.state!;
    const { material, uniforms: u } = truthProgram(s);
    setSpheres(u, s);
    u.uColumns.value = s.roughness.length;
    const from = this.sums![this.current]!;
    const to = this.sums![1 - this.current]!;
    u.uPrevious.value = from.texture;
    u.uKeepPrevious.value = this.samples > 0;
    u.uFirstSample.value = this.samples;
    u.uSampleCount.value = count;
    material.uniformsNeedUpdate = true;
    drawFullscreen(renderer, material, { target: to, scissor });
  }

  /**
   * Before the first draws of this scene's programs: warm the next one up (src/gl/core/gpuSteps.ts)
   * and return true (draw nothing else until its fence has passed); false once all three are warm.
   */
  warmUp(renderer: THREE.WebGLRenderer): boolean {
    const s = this.state;
    if (!s || !this.sums || !this.fast) return false;
    const fast = fastProgram(s).material;
    const truth = truthProgram(s).material;
    const display = displayProgram().material;
    // All three links start at once (they run in the background), then each is drawn once.
    for (const m of [fast, truth, display]) prelink(renderer, m, () => compileFullscreen(renderer, m, { target: null }));
    return (
      startWarmUp(renderer, fast, (r) => this.renderFast(renderer, r)) ||
      startWarmUp(renderer, truth, (r) => this.drawTruth(renderer, 1, r)) ||
      startWarmUp(renderer, display, () => this.drawDisplayPixel(renderer))
    );
  }

  /** The display program on one pixel of the canvas rectangle (its warm-up). */
  private drawDisplayPixel(renderer: THREE.WebGLRenderer): void {
    const saved = renderer.getScissor(scratchScissor);
    renderer.setScissor(0, 0, 1, 1);
    drawFullscreen(renderer, displayProgram().material, { target: null });
    renderer.setScissor(saved);
  }

  /** Render the fast path (once per configuration). */
  renderFast(renderer: THREE.WebGLRenderer, scissor?: Rect): void {
    const s = this.state;
    if (!s || !this.fast) return;
    const { material, uniforms: u } = fastProgram(s);
    setSpheres(u, s);
    u.uDfgLut.value = getDfgLut(renderer, s.geometry);
    material.uniformsNeedUpdate = true;
    drawFullscreen(renderer, material, { target: this.fast, scissor });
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
   * pixels) in the theme's colours: its background behind, then one draw per panel.
   */
  composite(renderer: THREE.WebGLRenderer, width: number, height: number, layout: CanvasLayout, view: FurnaceViewMode, theme: CanvasTheme): void {
    const s = this.state;
    if (!s || !this.sums || !this.fast) return;
    renderer.setClearColor(this.background.set(theme.background), 1);
    renderer.clear(true, false, false);
    const scale = Math.min(width / layout.width, height / layout.height);
    const { material, uniforms: u } = displayProgram();
    DISPLAY.set(u, { uStops: theme.heat.stops });
    setGrid(u, s);
    u.uColumns.value = s.roughness.length;
    u.uView.value = FURNACE_VIEW_MODES.indexOf(view);
    u.uCellPx.value = scale;
    u.uPitch.value.set(layout.pitch.x * scale, layout.pitch.y * scale);
    const sources: [THREE.Texture, number][] = [
      [this.sums[this.current]!.texture, this.samples > 0 ? 1 / this.samples : 0],
      [this.fast.texture, 1],
    ];
    layout.panels.forEach((panel, k) => {
      const [texture, sourceScale] = sources[k]!;
      u.uSource.value = texture;
      u.uScale.value = sourceScale;
      // GL coordinates: y up from the bottom of the canvas rectangle.
      u.uPanelTopLeft.value.set(panel.cells.x * scale, height - panel.cells.y * scale);
      material.uniformsNeedUpdate = true;
      // Only the panel's cells are shaded: the rest of the canvas keeps the clear colour.
      const c = panel.cells;
      renderer.setScissor(Math.floor(c.x * scale), Math.floor(height - (c.y + c.h) * scale), Math.ceil(c.w * scale) + 1, Math.ceil(c.h * scale) + 1);
      drawFullscreen(renderer, material, { target: null }); // no clear: one (above) for both panels
    });
    renderer.setScissor(0, 0, width, height);
  }

  private disposeTargets(): void {
    for (const t of this.sums ?? []) t.dispose();
    this.fast?.dispose();
    this.sums = null;
    this.fast = null;
  }

  /** Give the float targets back; a later configure makes new ones. */
  dispose(): void {
    this.disposeTargets();
    this.size = null;
    this.state = null;
    this.samples = 0;
  }
}
