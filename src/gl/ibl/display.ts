/**
 * The pictures of <pbr-ibl>, each one display pass (shaders/ibl/display.frag) into the widget's
 * rectangle of the page canvas: the shared renderer has already set the viewport. Radiance goes
 * through exposure, tone mapping and sRGB; differences through the heat-map ramp.
 */
import * as THREE from 'three';
import type { Vec3 } from '../../brdf/index';
import { BACKGROUND } from '../material/view';
import { TONE_MAPPINGS, type ToneMapping } from '../material/programs';
import { displayModeId, drawPass, iblMaterial, type DisplayMode } from './programs';
import { setSceneUniforms, type IblScene } from './scene';

export interface DisplayOptions {
  width: number;
  height: number;
  /** the scene the comparison images show (its silhouette is traced at display resolution) */
  scene: IblScene;
  /** EV, already including the environment's own exposure */
  exposure: number;
  toneMapping: ToneMapping;
}

/** The canvas background: a THREE.Color (linear working space) for clears, sRGB values for the shader. */
const background = new THREE.Color(BACKGROUND);
const backgroundSrgb = background.getRGB({ r: 0, g: 0, b: 0 }, THREE.SRGBColorSpace);

function setup(mode: DisplayMode, o: DisplayOptions): THREE.RawShaderMaterial {
  const m = iblMaterial('display', 'schlick-ggx');
  const u = m.uniforms;
  u.uMode!.value = displayModeId(mode);
  setSceneUniforms(u, o.scene, o.width, o.height);
  (u.uBackground!.value as THREE.Vector3).set(backgroundSrgb.r, backgroundSrgb.g, backgroundSrgb.b);
  u.uExposure!.value = o.exposure;
  u.uToneMapping!.value = TONE_MAPPINGS.indexOf(o.toneMapping);
  return m;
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
  const m = setup('compare', o);
  setPair(m, p);
  m.uniforms.uSplit!.value = split;
  drawPass(renderer, m, { target: null });
}

/** max over RGB of |A - B| through the ramp, heatMax at the top. */
export function drawHeat(renderer: THREE.WebGLRenderer, o: DisplayOptions, p: ImagePair, heatMax: number): void {
  const m = setup('heat', o);
  setPair(m, p);
  m.uniforms.uHeatMax!.value = heatMax > 0 ? heatMax : 1;
  drawPass(renderer, m, { target: null });
}

function setPair(m: THREE.RawShaderMaterial, p: ImagePair): void {
  const u = m.uniforms;
  u.uImageA!.value = p.a;
  u.uScaleA!.value = p.scaleA;
  u.uImageB!.value = p.b;
  u.uScaleB!.value = p.scaleB;
  u.uMask!.value = p.mask;
}

/** A cube map at one mip level as a latitude-longitude image (v up, u = three.js's equirectUv). */
export function drawCube(renderer: THREE.WebGLRenderer, o: DisplayOptions, cube: THREE.CubeTexture, lod: number): void {
  const m = setup('cube', o);
  m.uniforms.uCube!.value = cube;
  m.uniforms.uLod!.value = lod;
  drawPass(renderer, m, { target: null });
}

export type IrradianceView = 'sh' | 'convolution' | 'difference';

/** Irradiance / pi, from SH or from the convolved cube, or |SH - convolution| / pi on the ramp. */
export function drawIrradiance(renderer: THREE.WebGLRenderer, o: DisplayOptions, view: IrradianceView, sh: readonly Vec3[], cube: THREE.CubeTexture, heatMax: number): void {
  const mode: DisplayMode = view === 'sh' ? 'sh' : view === 'convolution' ? 'cube-irradiance' : 'irradiance-difference';
  const m = setup(mode, o);
  const u = m.uniforms;
  const coefficients = u.uSH!.value as THREE.Vector3[];
  sh.forEach((c, k) => coefficients[k]!.set(c[0], c[1], c[2]));
  u.uCube!.value = cube;
  u.uHeatMax!.value = heatMax > 0 ? heatMax : 1;
  drawPass(renderer, m, { target: null });
}

export function drawEquirect(renderer: THREE.WebGLRenderer, o: DisplayOptions, equirect: THREE.Texture): void {
  const m = setup('equirect', o);
  m.uniforms.uEquirect!.value = equirect;
  drawPass(renderer, m, { target: null });
}

/** The DFG LUT: scale in red, bias in green, n.v along x, roughness up y (no tone mapping). */
export function drawLut(renderer: THREE.WebGLRenderer, o: DisplayOptions, lut: THREE.Texture, size: number): void {
  const m = setup('lut', o);
  m.uniforms.uLut!.value = lut;
  m.uniforms.uLutSize!.value = size;
  drawPass(renderer, m, { target: null });
}

/** Nothing to show yet: the background. */
export function drawBlank(renderer: THREE.WebGLRenderer): void {
  const previous = renderer.getClearColor(new THREE.Color());
  const alpha = renderer.getClearAlpha();
  renderer.setClearColor(background, 1);
  renderer.clear(true, false, false);
  renderer.setClearColor(previous, alpha);
}
