/**
 * The pictures of <pbr-ibl>, each one display pass (shaders/ibl/iblDisplay.frag) into the widget's
 * rectangle of the page canvas: the shared renderer has already set the viewport. Radiance goes
 * through exposure, tone mapping and sRGB; differences through the heat-map ramp.
 */
import * as THREE from 'three';
import type { Vec3 } from '../../brdf/index';
import { compileFullscreen, drawFullscreen } from '../core/fullscreenPass';
import { startWarmUp } from '../core/gpuSteps';
import { toneMappingId, type ToneMapping } from '../core/toneMapping';
import { canvasTheme } from '../core/canvasTheme';
import type { DisplayMode, IblScene } from './constants';
import { displayModeId, displayProgram, type IblProgramOf } from './programs';
import { setSceneUniforms } from './scene';

export interface DisplayOptions {
  width: number;
  height: number;
  /** the scene the comparison images show (its silhouette is traced at display resolution) */
  scene: IblScene;
  /** EV, already including the environment's own exposure */
  exposure: number;
  toneMapping: ToneMapping;
}

/** The canvas theme's background, as sRGB values for the shader (THREE.Color keeps the linear working space). */
const background = new THREE.Color();
const backgroundSrgb = { r: 0, g: 0, b: 0 };

type Display = IblProgramOf<'display'>;

function setup(mode: DisplayMode, o: DisplayOptions): Display {
  const p = displayProgram(mode);
  const u = p.uniforms;
  u.uMode.value = displayModeId(mode);
  setSceneUniforms(u, o.scene, o.width, o.height);
  const theme = canvasTheme();
  background.set(theme.background).getRGB(backgroundSrgb, THREE.SRGBColorSpace);
  u.uBackground.value.set(backgroundSrgb.r, backgroundSrgb.g, backgroundSrgb.b);
  theme.error.stops.forEach((c, i) => {
    u.uRamp.value[i]!.set(c[0], c[1], c[2]);
  });
  u.uExposure.value = o.exposure;
  u.uToneMapping.value = toneMappingId(o.toneMapping);
  return p;
}

let warming = false;
const savedScissor = new THREE.Vector4();

/**
 * Draw a mode's program over the view, or, the first times a program is used, warm it up
 * instead (src/gl/core/gpuSteps.ts: compiled, then drawn on one pixel, each waited for on a
 * fence): the picture is then not drawn, and takeWarming() says so.
 */
function draw(renderer: THREE.WebGLRenderer, p: Display): void {
  const onePixel = () => {
    renderer.getScissor(savedScissor);
    renderer.setScissor(0, 0, 1, 1);
    drawFullscreen(renderer, p.material, { target: null });
    renderer.setScissor(savedScissor);
  };
  if (startWarmUp(renderer, p.material, onePixel, () => compileFullscreen(renderer, p.material, { target: null }))) {
    warming = true;
    return;
  }
  drawFullscreen(renderer, p.material, { target: null });
}

/** Whether a draw since the last call warmed a program up instead of drawing: draw the view again later. */
export function takeWarming(): boolean {
  const w = warming;
  warming = false;
  return w;
}

export interface ImagePair {
  a: THREE.Texture;
  scaleA: number;
  b: THREE.Texture;
  scaleB: number;
  /** alpha >= 0.5 marks the surface */
  mask: THREE.Texture;
}

/** A left of the split line, B right of it (split in [0, 1]; 0 or 1 shows one image alone). */
export function drawCompare(renderer: THREE.WebGLRenderer, o: DisplayOptions, p: ImagePair, split: number): void {
  const d = setup('compare', o);
  setPair(d, p);
  d.uniforms.uSplit.value = split;
  draw(renderer, d);
}

/** max over RGB of |A - B| through the ramp, heatMax at the top. */
export function drawHeat(renderer: THREE.WebGLRenderer, o: DisplayOptions, p: ImagePair, heatMax: number): void {
  const d = setup('heat', o);
  setPair(d, p);
  d.uniforms.uHeatMax.value = heatMax > 0 ? heatMax : 1;
  draw(renderer, d);
}

function setPair(d: Display, p: ImagePair): void {
  const u = d.uniforms;
  u.uImageA.value = p.a;
  u.uScaleA.value = p.scaleA;
  u.uImageB.value = p.b;
  u.uScaleB.value = p.scaleB;
  u.uMask.value = p.mask;
}

/** A cube map at one mip level as a latitude-longitude image (v up, u = three.js's equirectUv). */
export function drawCube(renderer: THREE.WebGLRenderer, o: DisplayOptions, cube: THREE.CubeTexture, lod: number): void {
  const d = setup('cube', o);
  d.uniforms.uCube.value = cube;
  d.uniforms.uLod.value = lod;
  draw(renderer, d);
}

export type IrradianceView = 'sh' | 'convolution' | 'difference';

/** Irradiance / pi, from SH or from the convolved cube, or |SH - convolution| / pi on the ramp. */
export function drawIrradiance(
  renderer: THREE.WebGLRenderer,
  o: DisplayOptions,
  view: IrradianceView,
  sh: readonly Vec3[],
  cube: THREE.CubeTexture,
  heatMax: number,
): void {
  const mode: DisplayMode = view === 'sh' ? 'sh' : view === 'convolution' ? 'cube-irradiance' : 'irradiance-difference';
  const d = setup(mode, o);
  const u = d.uniforms;
  sh.forEach((c, k) => {
    u.uSH.value[k]!.set(c[0], c[1], c[2]);
  });
  u.uCube.value = cube;
  u.uHeatMax.value = heatMax > 0 ? heatMax : 1;
  draw(renderer, d);
}

export function drawEquirect(renderer: THREE.WebGLRenderer, o: DisplayOptions, equirect: THREE.Texture): void {
  const d = setup('equirect', o);
  d.uniforms.uEquirect.value = equirect;
  draw(renderer, d);
}

/** The DFG LUT: scale in red, bias in green, n.v along x, roughness up y (no tone mapping). */
export function drawLut(renderer: THREE.WebGLRenderer, o: DisplayOptions, lut: THREE.Texture, size: number): void {
  const d = setup('lut', o);
  d.uniforms.uLut.value = lut;
  d.uniforms.uLutSize.value = size;
  draw(renderer, d);
}

/** Nothing to show yet: the background. */
export function drawBlank(renderer: THREE.WebGLRenderer): void {
  const previous = renderer.getClearColor(new THREE.Color());
  const alpha = renderer.getClearAlpha();
  renderer.setClearColor(background, 1);
  renderer.clear(true, false, false);
  renderer.setClearColor(previous, alpha);
}
