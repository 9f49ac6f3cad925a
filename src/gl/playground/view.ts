/**
 * The picture of one <pbr-playground>: the reader's sphere and the reference sphere, each
 * rendered as linear radiance into a float target (shaders/playground/sphere.frag), then put
 * side by side on the widget's canvas by one composite pass (shaders/playground/composite.frag:
 * tone mapping, the NaN / negative overlays, the false-colour difference).
 *
 * The reader's material is the widget's own (made only from a text the driver compiled,
 * ./program.ts); the reference's and the composite's are shared page-wide through the program
 * cache. After each draw the two targets are read back to count what the overlays mark and the
 * largest difference (`measures`), for the readout and the scale.
 */
import * as THREE from 'three';
import type { Vec3 } from '../../brdf/index';
import { drawFullscreen } from '../core/fullscreenPass';
import { createProgram, programCache } from '../core/programs';
import { floatDataTexture, floatTarget } from '../core/targets';
import { toneMappingId, type ToneMapping } from '../core/toneMapping';
import { defineUniforms, float, int, texture, vec2, vec3, vec3Array } from '../core/uniforms';
import { canvasTheme } from '../core/canvasTheme';
import { ERROR_RAMP } from '../../color/colorMaps';
import { hexToSrgb } from '../../color/srgb';
import { buildShader } from '../core/shaderLoader';
import { CAMERA_DISTANCE, directionFromAngles, FOV_DEG } from '../material/view';
import { type MaterialVariant, variantKey } from '../material/variants';
import { composeReaderFiles } from './compose';
import { ENERGY_GAIN_LIMIT, ENERGY_TABLE_SIZE, gainsEnergy } from './energy-lookup';
import { gpuDone } from './fence';
import { buildSphereShaders } from './program';

export const SPHERE_UNIFORMS = defineUniforms({
  uAlbedo: vec3(),
  uMetallic: float(),
  uRoughness: float(),
  uLightDirection: vec3(0, 0, 1),
  uLightIrradiance: vec3(),
});

const COMPOSITE_UNIFORMS = defineUniforms({
  uYours: texture(),
  uReference: texture(),
  uSize: vec2(1, 1),
  uExposure: float(),
  uToneMapping: int(),
  uShowDifference: int(),
  uOverlay: int(1),
  uDifferenceScale: float(1),
  uEnergyTable: texture(),
  uEnergyReady: int(0),
  uEnergyLimit: float(ENERGY_GAIN_LIMIT),
  uBackground: vec3(),
  uRamp: vec3Array(ERROR_RAMP.stops.length), // DISPLAY_RAMP_STOPS; every mode's error map has as many
});

/** A value of one of the reader's own uniforms (an annotated slider, colour or toggle). */
export type ReaderUniformValue = number | boolean | Vec3;

export interface PlaygroundValues {
  albedo: Vec3;
  metallic: number;
  roughness: number;
  lightAzimuth: number;
  lightElevation: number;
  /** colour x intensity of the one light (irradiance at normal incidence) */
  lightIntensity: number;
  exposure: number;
  toneMapping: ToneMapping;
  showDifference: boolean;
  overlay: boolean;
  /** The summed |difference| at the top of the false-colour scale. */
  differenceScale: number;
  readerUniforms: Readonly<Record<string, ReaderUniformValue>>;
}

export interface PictureMeasures {
  /** Surface pixels of the reader's sphere. */
  pixels: number;
  nonFinite: number;
  negative: number;
  /** Surface pixels whose n.v reflects more than arrives (the energy table's overlay; 0 without a table). */
  energyGain: number;
  /** Largest summed |yours - reference| over the surface (NaN pixels left out). */
  maxDifference: number;
}

let sphere: THREE.SphereGeometry | null = null;
/** The playground's sphere mesh, the same tessellation as <pbr-material>'s. */
function sphereGeometry(): THREE.SphereGeometry {
  sphere ??= new THREE.SphereGeometry(1, 96, 64);
  return sphere;
}

/** The reference sphere's material of a variant: the sphere entry with no reader text, shared by every playground. */
function referenceMaterial(variant: MaterialVariant): THREE.RawShaderMaterial {
  return programCache.get(`pbr-playground reference ${variantKey(variant)}`, (name) =>
    createProgram(name, { ...buildSphereShaders(variant, composeReaderFiles('').files), uniforms: SPHERE_UNIFORMS }),
  ).material;
}

function compositeMaterial(): THREE.RawShaderMaterial {
  return programCache.get('pbr-playground composite', (name) =>
    createProgram(name, {
      vertex: buildShader('fullscreen.vert', { stage: 'vertex' }),
      fragment: buildShader('playground/composite.frag', { stage: 'fragment' }),
      uniforms: COMPOSITE_UNIFORMS,
      pass: true,
    }),
  ).material;
}

/** A material for the reader's sphere from shaders the driver accepted, with the reader's own uniforms added. */
export function readerMaterial(
  name: string,
  shaders: ReturnType<typeof buildSphereShaders>,
  own: Readonly<Record<string, ReaderUniformValue>>,
): THREE.RawShaderMaterial {
  const material = createProgram(name, { ...shaders, uniforms: SPHERE_UNIFORMS }).material;
  for (const [key, value] of Object.entries(own)) material.uniforms[key] = { value: uniformValue(value) };
  return material;
}

function uniformValue(value: ReaderUniformValue): number | boolean | THREE.Vector3 {
  return typeof value === 'object' ? new THREE.Vector3(value[0], value[1], value[2]) : value;
}

export class PlaygroundView {
  private readonly scene = new THREE.Scene();
  private readonly camera = new THREE.PerspectiveCamera(FOV_DEG, 1, 0.1, 20);
  private readonly mesh = new THREE.Mesh(sphereGeometry());
  private reader: THREE.RawShaderMaterial | null = null;
  private variant: MaterialVariant | null = null;
  private values: PlaygroundValues | null = null;
  private targets: { yours: THREE.WebGLRenderTarget; reference: THREE.WebGLRenderTarget } | null = null;
  private readback: Float32Array = new Float32Array(0);
  /** The directional albedo over n.v of the reader's current program and sliders (energy-table.ts), or null. */
  private energy: { table: Float32Array; texture: THREE.DataTexture } | null = null;
  measures: PictureMeasures | null = null;

  constructor() {
    this.mesh.frustumCulled = false;
    this.scene.add(this.mesh);
  }

  /** Show the reader's material (null: the reference on both sides); the previous one is disposed. */
  setReader(material: THREE.RawShaderMaterial | null, variant: MaterialVariant): void {
    if (this.reader && this.reader !== material) this.reader.dispose();
    this.reader = material;
    this.variant = variant;
  }

  /** The energy-gain overlay's table for the current reader and sliders (null: none yet, nothing marked). */
  setEnergyTable(table: Float32Array | null): void {
    this.energy?.texture.dispose();
    this.energy = null;
    if (!table) return;
    const data = new Float32Array(ENERGY_TABLE_SIZE * 4);
    table.forEach((E, k) => {
      data[k * 4] = E;
    });
    this.energy = { table, texture: floatDataTexture(data, ENERGY_TABLE_SIZE, 1, THREE.RGBAFormat, { name: 'pbr-playground energy table' }) };
  }

  /** The energy table in use (a copy), or null. */
  get energyTable(): number[] | null {
    return this.energy ? Array.from(this.energy.table) : null;
  }

  get hasReader(): boolean {
    return this.reader !== null;
  }

  setValues(values: PlaygroundValues): void {
    this.values = values;
    const [x, y, z] = directionFromAngles(0, 0);
    this.camera.position.set(x * CAMERA_DISTANCE, y * CAMERA_DISTANCE, z * CAMERA_DISTANCE);
    this.camera.lookAt(0, 0, 0);
    this.camera.updateMatrixWorld();
  }

  /** RenderClient.draw: both spheres into their targets, then the composite onto the canvas rectangle. */
  draw(renderer: THREE.WebGLRenderer, width: number, height: number): void {
    const v = this.values;
    if (!v || !this.variant) return;
    const paneWidth = Math.max(1, Math.floor(width / 2));
    const targets = this.ensureTargets(paneWidth, height);
    if (this.camera.aspect !== paneWidth / height) {
      this.camera.aspect = paneWidth / height;
      this.camera.updateProjectionMatrix();
    }
    const reference = referenceMaterial(this.variant);
    this.renderSphere(renderer, this.reader ?? reference, targets.yours, v);
    this.renderSphere(renderer, reference, targets.reference, v);
    const composite = compositeMaterial();
    const theme = canvasTheme();
    COMPOSITE_UNIFORMS.set(COMPOSITE_UNIFORMS.of(composite), {
      uYours: targets.yours.texture,
      uReference: targets.reference.texture,
      uSize: [width, height],
      uExposure: v.exposure,
      uToneMapping: toneMappingId(v.toneMapping),
      uShowDifference: v.showDifference ? 1 : 0,
      uOverlay: v.overlay ? 1 : 0,
      uDifferenceScale: v.differenceScale,
      uEnergyTable: this.energy?.texture ?? null,
      uEnergyReady: this.energy ? 1 : 0,
      uBackground: hexToSrgb(theme.background),
      uRamp: theme.error.stops,
    });
    composite.uniformsNeedUpdate = true;
    drawFullscreen(renderer, composite, { target: null });
    this.measures = this.measure(renderer, targets, paneWidth, height);
  }

  /**
   * Draw `material` once, into the reader's own target (a 1 x 1 one before the first draw), and
   * wait (without blocking) until the GPU is past it: SwiftShader builds a program's pipeline at
   * its first draw (about a second for the reader's sphere here), and the draw that reads the
   * picture back right after would hold the page for all of it. A 1 x 1 target of the same format
   * left about a quarter of that to the real draw (measured: 236 ms, against 194 ms after a
   * warm-up into the real target), so the real target is used where there is one. Called before
   * a new reader material is shown.
   */
  async warm(renderer: THREE.WebGLRenderer, material: THREE.RawShaderMaterial): Promise<void> {
    const v = this.values;
    if (!v) return;
    // Into the reader's own target where there is one (the next draw writes it again before anything reads it).
    const own = this.targets?.yours ?? null;
    const target = own ?? floatTarget(1, 1, { name: 'pbr-playground warm-up', filter: 'nearest', depth: true });
    try {
      this.renderSphere(renderer, material, target, v);
      await gpuDone(renderer.getContext() as WebGL2RenderingContext);
    } finally {
      if (target !== own) target.dispose();
    }
  }

  /** Free the targets (the widget left the page). */
  dispose(): void {
    this.targets?.yours.dispose();
    this.targets?.reference.dispose();
    this.targets = null;
    this.reader?.dispose();
    this.reader = null;
    this.setEnergyTable(null);
  }

  private renderSphere(renderer: THREE.WebGLRenderer, material: THREE.RawShaderMaterial, target: THREE.WebGLRenderTarget, v: PlaygroundValues): void {
    const u = SPHERE_UNIFORMS.of(material);
    SPHERE_UNIFORMS.set(u, {
      uAlbedo: v.albedo,
      uMetallic: v.metallic,
      uRoughness: v.roughness,
      uLightDirection: directionFromAngles(v.lightAzimuth, v.lightElevation),
      uLightIrradiance: [v.lightIntensity, v.lightIntensity, v.lightIntensity],
    });
    if (material === this.reader)
      for (const [key, value] of Object.entries(v.readerUniforms)) {
        const slot = material.uniforms[key];
        if (slot) slot.value = uniformValue(value);
      }
    material.uniformsNeedUpdate = true;
    this.mesh.material = material;
    const previous = renderer.getRenderTarget();
    const clear = renderer.getClearColor(new THREE.Color());
    const clearAlpha = renderer.getClearAlpha();
    renderer.setRenderTarget(target);
    renderer.setClearColor(0x000000, 0);
    renderer.clear(true, true, false);
    renderer.render(this.scene, this.camera);
    renderer.setClearColor(clear, clearAlpha);
    renderer.setRenderTarget(previous);
  }

  private ensureTargets(width: number, height: number): { yours: THREE.WebGLRenderTarget; reference: THREE.WebGLRenderTarget } {
    if (this.targets && this.targets.yours.width === width && this.targets.yours.height === height) return this.targets;
    this.targets?.yours.dispose();
    this.targets?.reference.dispose();
    const make = (name: string) => floatTarget(width, height, { name, filter: 'nearest', depth: true });
    this.targets = { yours: make('pbr-playground yours'), reference: make('pbr-playground reference') };
    return this.targets;
  }

  private measure(renderer: THREE.WebGLRenderer, targets: NonNullable<PlaygroundView['targets']>, width: number, height: number): PictureMeasures {
    const n = width * height * 4;
    if (this.readback.length !== 2 * n) this.readback = new Float32Array(2 * n);
    const yours = this.readback.subarray(0, n);
    const reference = this.readback.subarray(n);
    renderer.readRenderTargetPixels(targets.yours, 0, 0, width, height, yours);
    renderer.readRenderTargetPixels(targets.reference, 0, 0, width, height, reference);
    return measurePixels(yours, reference, this.energy?.table ?? null);
  }
}

/** Counts over two RGBA float pictures of the same size (alpha 1 + n.v = surface), with the energy table if there is one. */
export function measurePixels(yours: Float32Array, reference: Float32Array, energy: ArrayLike<number> | null = null): PictureMeasures {
  const m: PictureMeasures = { pixels: 0, nonFinite: 0, negative: 0, energyGain: 0, maxDifference: 0 };
  for (let i = 0; i < yours.length; i += 4) {
    if (!(yours[i + 3]! > 0.5)) continue;
    m.pixels++;
    const r = yours[i]!;
    const g = yours[i + 1]!;
    const b = yours[i + 2]!;
    if (!Number.isFinite(r) || !Number.isFinite(g) || !Number.isFinite(b)) {
      m.nonFinite++;
      continue;
    }
    if (r < 0 || g < 0 || b < 0) m.negative++;
    else if (energy && gainsEnergy(energy, yours[i + 3]! - 1)) m.energyGain++;
    const d = Math.abs(r - reference[i]!) + Math.abs(g - reference[i + 1]!) + Math.abs(b - reference[i + 2]!);
    if (d > m.maxDifference) m.maxDifference = d;
  }
  return m;
}
