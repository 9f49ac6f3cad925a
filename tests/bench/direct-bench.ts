/**
 * The direct-lighting benchmark's in-page harness (tests/bench/direct.bench.spec.ts):
 * window.directBench renders a <pbr-material>'s scene (src/gl/material/view.ts: its sphere,
 * camera and lights at the widget's defaults) into a 512 x 512 RGBA32F target and measures
 *   prepare({ lights })                        the counted pixels and their float64 reference radiance
 *   ours({ variant, baseline, lights, timing }) one material variant: frame time and error
 *   peer({ kind, baseline, lights, timing })  three.js's MeshStandardMaterial / MeshPhysicalMaterial
 *                                              (or MeshLambertMaterial, the light-units check)
 * Frame time: `frames` draws then a 1-pixel readPixels (there is no timer query and gl.finish
 * returns at once), after `warmup` draws and a read-back so the pipeline compile is excluded;
 * the median of `repeats` such runs, per frame, each run alternated with one of the baseline
 * (the default variant) for the ratio.
 */
import * as THREE from 'three';
import { srgbToLinear } from '../../src/color/srgb';
import { syncRead } from '../../src/gl/core/gpuSteps';
import { installShaderErrorReporting } from '../../src/gl/core/programs';
import { floatTarget } from '../../src/gl/core/targets';
import { materialFromParams, uniformsFromParams } from '../../src/gl/material/params';
import type { MaterialVariant } from '../../src/gl/material/variants';
import { FOV_DEG, MaterialView } from '../../src/gl/material/view';
import { MATERIAL_SCHEMA, type MaterialParams } from '../../src/state/material';
import { defaults } from '../../src/state/schema';
import { errorStats, lambertBrdf, median, radiance, referenceBrdf } from './direct-metrics';
import { type LookAtCamera, spherePixels, type SpherePixels } from './direct-pixels';

const SIZE = 512;
const renderer = new THREE.WebGLRenderer({ canvas: document.createElement('canvas'), antialias: false });
renderer.toneMapping = THREE.NoToneMapping;
const errors: string[] = [];
installShaderErrorReporting(renderer, (m) => errors.push(m));
const target = floatTarget(SIZE, SIZE, { name: 'bench/direct', depth: true });
const image = new Float32Array(SIZE * SIZE * 4);
const view = new MaterialView();

export interface Timing {
  warmup: number;
  frames: number;
  repeats: number;
}

/** The widget's parameters at their defaults, with `lights` lights and no tone mapping. */
function params(lights: number, exposure: number): MaterialParams {
  return { ...defaults(MATERIAL_SCHEMA), lights, exposure, toneMapping: 'none' };
}

interface Prepared {
  pixels: SpherePixels;
  reference: Float64Array;
  exposure: number;
}
const prepared = new Map<number, Prepared>();

function lookAt(): LookAtCamera {
  const p = view.camera.position;
  return { position: [p.x, p.y, p.z], fovDeg: FOV_DEG, aspect: 1 };
}

/**
 * The counted pixels of the light count's scene and their reference radiance; the exposure (a
 * whole number of EV, so the scale is exact) keeps the reference's brightest pixel at or under
 * half of 1.0, where the widget's shader clamps before its sRGB encoding.
 */
function prepare(o: { lights: number }) {
  const t0 = performance.now();
  const p = params(o.lights, 0);
  view.setCamera(p.cameraAzimuth, p.cameraElevation);
  view.camera.aspect = 1;
  view.camera.updateProjectionMatrix();
  const pixels = spherePixels(lookAt(), SIZE, SIZE);
  const { lights } = uniformsFromParams(p);
  const reference = radiance(pixels.hits, lights, referenceBrdf(materialFromParams(p)));
  const peak = reference.reduce((a, b) => Math.max(a, b), 0);
  const exposure = -(Math.ceil(Math.log2(peak)) + 1);
  prepared.set(o.lights, { pixels, reference, exposure });
  let sum = 0;
  for (const x of reference) sum += x;
  return { pixels: pixels.index.length, referenceMean: sum / reference.length, referencePeak: peak, exposure, ms: performance.now() - t0 };
}

/** Per-frame ms of `frames` draws of `draw` ended by a 1-pixel read-back (which waits for them all). */
function timedRun(draw: () => void, frames: number): number {
  const t0 = performance.now();
  for (let k = 0; k < frames; k++) draw();
  syncRead(renderer, target);
  return (performance.now() - t0) / frames;
}

/**
 * Frame time of `draw` against `baseline`, the two alternated in each repeat so that the
 * machine's drift (other work on its cores) hits both: each one's median ms and the median of
 * the per-repeat ratios draw / baseline. Both are drawn `warmup` times and read back first.
 */
function pairedFrameMs(draw: () => void, baseline: () => void, t: Timing) {
  for (let k = 0; k < t.warmup; k++) {
    baseline();
    draw();
  }
  syncRead(renderer, target);
  const samples: number[] = [];
  const baselineSamples: number[] = [];
  const ratios: number[] = [];
  for (let r = 0; r < t.repeats; r++) {
    baselineSamples.push(timedRun(baseline, t.frames));
    samples.push(timedRun(draw, t.frames));
    ratios.push(samples[r]! / baselineSamples[r]!);
  }
  return { ms: median(samples), baselineMs: median(baselineSamples), ratio: median(ratios), samples, baselineSamples };
}

function readImage(): Float32Array {
  renderer.readRenderTargetPixels(target, 0, 0, SIZE, SIZE, image);
  return image;
}

function need(lights: number): Prepared {
  const p = prepared.get(lights);
  if (!p) throw new Error(`directBench: prepare({ lights: ${lights} }) first`);
  return p;
}

function throwOnShaderErrors(): void {
  if (errors.length) throw new Error(`shader errors: ${errors.splice(0).join('\n')}`);
}

/** A draw of the widget's scene with `variant` (into the float target). */
function oursDraw(variant: MaterialVariant): () => void {
  return () => {
    view.setVariant(variant);
    renderer.setRenderTarget(target);
    view.draw(renderer, SIZE, SIZE);
    renderer.setRenderTarget(null);
  };
}

function setOurUniforms(lights: number): void {
  view.setUniforms(uniformsFromParams(params(lights, need(lights).exposure)));
}

function ours(o: { variant: MaterialVariant; baseline: MaterialVariant; lights: number; timing: Timing }) {
  const { pixels, reference, exposure } = need(o.lights);
  setOurUniforms(o.lights);
  const draw = oursDraw(o.variant);
  const time = pairedFrameMs(draw, oursDraw(o.baseline), o.timing);
  draw();
  const img = readImage();
  throwOnShaderErrors();
  // The shader writes sRGB-encoded 2^EV L, clamped at 1: decode, then undo the exposure.
  const scale = 2 ** -exposure;
  let clipped = 0;
  for (const i of pixels.index) for (let c = 0; c < 3; c++) if (img[4 * i + c]! >= 1) clipped++;
  return { ...time, clipped, ...errorStats(img, reference, pixels.index, (x) => srgbToLinear(x) * scale) };
}

export type PeerKind = 'standard' | 'physical' | 'lambert';

/** The geometry <pbr-material> draws (MaterialView's shared sphere), so the peers draw the same triangles. */
function sphereGeometry(): THREE.BufferGeometry {
  const mesh = view.scene.children.find((o): o is THREE.Mesh => (o as THREE.Mesh).isMesh);
  if (!mesh) throw new Error('MaterialView has no mesh');
  return mesh.geometry;
}

function peerMaterial(kind: PeerKind, p: MaterialParams): THREE.Material {
  const m = materialFromParams(p);
  const material =
    kind === 'lambert'
      ? new THREE.MeshLambertMaterial()
      : new (kind === 'standard' ? THREE.MeshStandardMaterial : THREE.MeshPhysicalMaterial)({ metalness: m.metallic, roughness: m.roughness });
  material.color.setRGB(m.albedo[0], m.albedo[1], m.albedo[2], THREE.LinearSRGBColorSpace);
  return material;
}

/**
 * three.js's scene of the same sphere, camera and lights. Light units: since r165 (no legacy
 * lights) a DirectionalLight's uniform is color x intensity and RE_Direct_Physical takes
 * irradiance = (n.l) color x intensity, diffuse = irradiance x BRDF_Lambert = albedo / pi: the
 * same E as ours (irradiance at normal incidence), so intensity passes through unchanged, no
 * factor pi. The Lambert peer checks exactly that against lambertBrdf.
 */
function peerScene(kind: PeerKind, p: MaterialParams): { scene: THREE.Scene; dispose: () => void } {
  const scene = new THREE.Scene();
  scene.background = view.scene.background; // the widget's backdrop, the same clear
  const material = peerMaterial(kind, p);
  scene.add(new THREE.Mesh(sphereGeometry(), material));
  for (const l of uniformsFromParams(p).lights) {
    const light = new THREE.DirectionalLight(new THREE.Color().setRGB(l.color[0], l.color[1], l.color[2], THREE.LinearSRGBColorSpace), l.intensity);
    light.position.set(l.direction[0], l.direction[1], l.direction[2]);
    scene.add(light);
  }
  return { scene, dispose: () => material.dispose() };
}

function peer(o: { kind: PeerKind; baseline: MaterialVariant; lights: number; timing: Timing }) {
  const { pixels, reference } = need(o.lights);
  const p = params(o.lights, 0);
  const { scene, dispose } = peerScene(o.kind, p);
  setOurUniforms(o.lights);
  const draw = () => {
    renderer.setRenderTarget(target);
    renderer.render(scene, view.camera);
    renderer.setRenderTarget(null);
  };
  const time = pairedFrameMs(draw, oursDraw(o.baseline), o.timing);
  draw();
  const img = readImage();
  throwOnShaderErrors();
  dispose();
  const against = o.kind === 'lambert' ? radiance(pixels.hits, uniformsFromParams(p).lights, lambertBrdf(materialFromParams(p).albedo)) : reference;
  return { ...time, clipped: 0, ...errorStats(img, against, pixels.index) };
}

function rendererName(): string {
  const gl = renderer.getContext();
  const info = gl.getExtension('WEBGL_debug_renderer_info');
  return String(gl.getParameter(info ? info.UNMASKED_RENDERER_WEBGL : gl.RENDERER));
}

declare global {
  interface Window {
    directBench: { prepare: typeof prepare; ours: typeof ours; peer: typeof peer; renderer: string; size: number };
  }
}

window.directBench = { prepare, ours, peer, renderer: rendererName(), size: SIZE };
