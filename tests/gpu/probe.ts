/**
 * The GPU probe: window.brdfProbe runs the GLSL twins on float render targets and reads the
 * floats back, for the Playwright specs in tests/gpu.
 *
 *   brdfProbe.evaluate(inputs, model?, precision?) -> Promise<{ diffuse, specular }[]>
 *     inputs = { material, n, v, l }[] exactly as the TS evaluateBrdf takes them; model = TS Model.
 *     One texel per input through shaders/probe/probe.frag, which calls the same evaluateBrdf /
 *     evaluateTerms (shaders/brdf/evaluateBrdf.glsl) as the site's material shader, built with
 *     the define set the site uses for that model. Four RGBA32F targets (MRT), float readback.
 *   brdfProbe.evaluateTerms(inputs, model?, precision?, switches?) -> the same plus valid, D, G,
 *     V, F, NdotH; `switches` turns the lessons' term switches and mistakes on.
 *   brdfProbe.splitSumLut({ size, samples, strategy, geometry }) -> (scale, bias) table from
 *     shaders/lut/dfgLut.frag, row j = roughness node, column i = n.v node.
 *   brdfProbe.compileFailure(...) -> the error message a broken shader produces (line mapping).
 *   brdfProbe.referenceTerms(inputs, model?) / referenceSplitSum(...) -> the TS reference, run
 *     here in the page (Vite bundles src/brdf with its data files), so a spec compares GPU and TS
 *     numbers computed in the same JavaScript engine.
 */
import * as THREE from 'three';
import type { GeometryModel, Material, Model, SamplingStrategy, Vec3 } from '../../src/brdf/index';
import {
  dominantDirectionMix,
  evaluateBlinnPhong,
  evaluateTerms,
  resolveModel,
  splitSum,
  splitSumMonteCarlo,
  tableNdotV,
  tableRoughness,
} from '../../src/brdf/index';
import { createEnergyTexture } from '../../src/gl/material/energyTexture';
import { linkProgram } from '../../src/gl/core/shaderLoader';
import { installShaderErrorReporting } from '../../src/gl/core/programs';
import { buildMaterialShaders } from '../../src/gl/material/programs';
import { makeVariant, type VariantPrecision } from '../../src/gl/material/variants';
import { buildDfgLutShaders, buildProbeShaders, type DfgLutOptions, type ProbeProgramSources, type ProbeSwitches } from './probePrograms';

export interface ProbeInput {
  material: Material;
  n: Vec3;
  v: Vec3;
  l: Vec3;
}
export interface ProbeOutput {
  diffuse: Vec3;
  specular: Vec3;
}
export interface ProbeTerms extends ProbeOutput {
  valid: boolean;
  D: number;
  G: number;
  V: number;
  F: Vec3;
  NdotH: number;
}
export interface LutResult {
  size: number;
  /** (scale, bias) interleaved, row j after row j - 1 */
  data: number[];
  /** the third channel: the fitted dominant-direction mix t, one per texel, same order */
  direction: number[];
  /** draw + readback, milliseconds (SwiftShader compiles on first draw: excluded by a warm-up) */
  ms: number;
}

const TARGETS = 4;
const MAX_WIDTH = 256;

class Probe {
  readonly gl: WebGL2RenderingContext;
  private readonly programs = new Map<string, WebGLProgram>();
  private readonly energy = new Map<GeometryModel, WebGLTexture>();

  constructor() {
    const canvas = document.createElement('canvas');
    canvas.width = 1;
    canvas.height = 1;
    const gl = canvas.getContext('webgl2', { antialias: false });
    if (!gl) throw new Error('WebGL2 is not available');
    if (!gl.getExtension('EXT_color_buffer_float')) throw new Error('EXT_color_buffer_float is not available: no RGBA32F render targets');
    this.gl = gl;
  }

  private program(sources: ProbeProgramSources): WebGLProgram {
    let program = this.programs.get(sources.key);
    if (!program) {
      program = linkProgram(this.gl, sources.vertex, sources.fragment);
      this.programs.set(sources.key, program);
    }
    return program;
  }

  private energyTexture(geometry: GeometryModel): WebGLTexture {
    let texture = this.energy.get(geometry);
    if (!texture) {
      texture = createEnergyTexture(this.gl, geometry);
      this.energy.set(geometry, texture);
    }
    return texture;
  }

  private floatTexture(width: number, height: number, data: Float32Array | null): WebGLTexture {
    const gl = this.gl;
    const texture = gl.createTexture()!;
    gl.bindTexture(gl.TEXTURE_2D, texture);
    gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA32F, width, height, 0, gl.RGBA, gl.FLOAT, data);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.NEAREST);
    gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.NEAREST);
    return texture;
  }

  /** Draw one full-viewport triangle into `count` RGBA32F targets and read them all back. */
  private drawAndRead(program: WebGLProgram, width: number, height: number, count: number, bind: () => void): Float32Array[] {
    const gl = this.gl;
    const targets = Array.from({ length: count }, () => this.floatTexture(width, height, null));
    const fbo = gl.createFramebuffer();
    gl.bindFramebuffer(gl.FRAMEBUFFER, fbo);
    targets.forEach((t, k) => {
      gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0 + k, gl.TEXTURE_2D, t, 0);
    });
    gl.drawBuffers(targets.map((_, k) => gl.COLOR_ATTACHMENT0 + k));
    const status = gl.checkFramebufferStatus(gl.FRAMEBUFFER);
    if (status !== gl.FRAMEBUFFER_COMPLETE) throw new Error(`float framebuffer incomplete: 0x${status.toString(16)}`);
    gl.viewport(0, 0, width, height);
    gl.disable(gl.BLEND);
    gl.disable(gl.DEPTH_TEST);
    gl.useProgram(program);
    bind();
    gl.drawArrays(gl.TRIANGLES, 0, 3);
    const out = targets.map((_, k) => {
      const pixels = new Float32Array(width * height * 4);
      gl.readBuffer(gl.COLOR_ATTACHMENT0 + k);
      gl.readPixels(0, 0, width, height, gl.RGBA, gl.FLOAT, pixels);
      return pixels;
    });
    gl.bindFramebuffer(gl.FRAMEBUFFER, null);
    gl.deleteFramebuffer(fbo);
    for (const t of targets) gl.deleteTexture(t);
    const error = gl.getError();
    if (error !== gl.NO_ERROR) throw new Error(`WebGL error 0x${error.toString(16)}`);
    return out;
  }

  evaluateTerms(inputs: readonly ProbeInput[], model: Model = {}, precision: VariantPrecision = 'highp', switches: ProbeSwitches = {}): ProbeTerms[] {
    const gl = this.gl;
    const resolved = resolveModel(model);
    const program = this.program(buildProbeShaders(resolved, precision, switches));
    const width = Math.max(1, Math.min(MAX_WIDTH, inputs.length));
    const rows = Math.max(1, Math.ceil(inputs.length / width));
    // Four stacked blocks of rows: (albedo, metallic), (n, roughness), (v, 0), (l, 0).
    const data = new Float32Array(width * rows * 4 * 4);
    inputs.forEach((input, k) => {
      const x = k % width;
      const y = Math.floor(k / width);
      const at = (block: number) => ((block * rows + y) * width + x) * 4;
      const { albedo, metallic, roughness } = input.material;
      data.set([albedo[0], albedo[1], albedo[2], metallic], at(0));
      data.set([input.n[0], input.n[1], input.n[2], roughness], at(1));
      data.set([input.v[0], input.v[1], input.v[2], 0], at(2));
      data.set([input.l[0], input.l[1], input.l[2], 0], at(3));
    });
    const inputTexture = this.floatTexture(width, rows * 4, data);
    const energy = resolved.multiScatter ? this.energyTexture(resolved.geometry) : null;
    const [diffuse, specular, dgv, f] = this.drawAndRead(program, width, rows, TARGETS, () => {
      gl.activeTexture(gl.TEXTURE0);
      gl.bindTexture(gl.TEXTURE_2D, inputTexture);
      gl.uniform1i(gl.getUniformLocation(program, 'uInputs'), 0);
      gl.uniform1i(gl.getUniformLocation(program, 'uRows'), rows);
      if (energy) {
        gl.activeTexture(gl.TEXTURE1);
        gl.bindTexture(gl.TEXTURE_2D, energy);
        gl.uniform1i(gl.getUniformLocation(program, 'uEnergyTable'), 1);
      }
    });
    gl.deleteTexture(inputTexture);
    const v3 = (a: Float32Array, k: number): Vec3 => [a[k * 4]!, a[k * 4 + 1]!, a[k * 4 + 2]!];
    return inputs.map((_, k) => ({
      diffuse: v3(diffuse!, k),
      specular: v3(specular!, k),
      valid: dgv![k * 4 + 3] === 1,
      D: dgv![k * 4]!,
      G: dgv![k * 4 + 1]!,
      V: dgv![k * 4 + 2]!,
      F: v3(f!, k),
      NdotH: f![k * 4 + 3]!,
    }));
  }

  evaluate(inputs: readonly ProbeInput[], model: Model = {}, precision: VariantPrecision = 'highp'): ProbeOutput[] {
    return this.evaluateTerms(inputs, model, precision).map(({ diffuse, specular }) => ({ diffuse, specular }));
  }

  splitSumLut(options: DfgLutOptions): LutResult {
    const program = this.program(buildDfgLutShaders(options));
    const run = () => this.drawAndRead(program, options.size, options.size, 1, () => {})[0]!;
    run(); // SwiftShader compiles the pipeline on its first draw; time the second
    const start = performance.now();
    const pixels = run();
    const ms = performance.now() - start;
    const data: number[] = [];
    const direction: number[] = [];
    for (let k = 0; k < options.size * options.size; k++) {
      data.push(pixels[k * 4]!, pixels[k * 4 + 1]!);
      direction.push(pixels[k * 4 + 2]!);
    }
    return { size: options.size, data, direction, ms };
  }

  /**
   * Compile the material fragment shader with one define replaced (a deliberate error) and
   * return the message the project's error path produces: 'raw' through compileShader,
   * 'three' through a THREE.WebGLRenderer with installShaderErrorReporting.
   */
  compileFailure(defines: Record<string, string>, via: 'raw' | 'three'): string {
    const { vertex, fragment } = buildMaterialShaders(makeVariant(), defines);
    if (via === 'raw') {
      try {
        linkProgram(this.gl, vertex, fragment);
      } catch (e) {
        return (e as Error).message;
      }
      return '';
    }
    const canvas = document.createElement('canvas');
    canvas.width = 4;
    canvas.height = 4;
    const renderer = new THREE.WebGLRenderer({ canvas });
    const messages: string[] = [];
    installShaderErrorReporting(renderer, (m) => messages.push(m));
    const material = new THREE.RawShaderMaterial({ glslVersion: THREE.GLSL3, vertexShader: vertex.body, fragmentShader: fragment.body });
    const scene = new THREE.Scene();
    scene.add(new THREE.Mesh(new THREE.PlaneGeometry(1, 1), material));
    renderer.render(scene, new THREE.PerspectiveCamera());
    renderer.dispose();
    renderer.forceContextLoss();
    return messages.join('\n');
  }
}

/** The TS evaluateTerms in the same shape as the GPU's (valid = false where TS returns null). */
export interface ReferenceTerms extends ProbeTerms {
  NdotV: number;
  NdotL: number;
  VdotH: number;
  F0: Vec3;
}

function referenceTerms(inputs: readonly ProbeInput[], model: Model = {}): ReferenceTerms[] {
  const zero: Vec3 = [0, 0, 0];
  return inputs.map(({ material, n, v, l }) => {
    const t = evaluateTerms(material, n, v, l, model);
    if (!t) return { valid: false, diffuse: zero, specular: zero, D: 0, G: 0, V: 0, F: zero, NdotH: 0, NdotV: 0, NdotL: 0, VdotH: 0, F0: zero };
    return {
      valid: true,
      diffuse: t.diffuse,
      specular: t.specular,
      D: t.D,
      G: t.G,
      V: t.V,
      F: t.F,
      NdotH: t.NdotH,
      NdotV: t.NdotV,
      NdotL: t.NdotL,
      VdotH: t.VdotH,
      F0: t.F0,
    };
  });
}

/** A size x size (scale, bias) table from TS at the LUT's nodes: exact quadrature or Monte Carlo. */
function referenceSplitSum(o: { size: number; geometry: GeometryModel; strategy: 'quadrature' | SamplingStrategy; samples: number }): number[] {
  const out: number[] = [];
  for (let j = 0; j < o.size; j++)
    for (let i = 0; i < o.size; i++) {
      const mu = tableNdotV(i, o.size);
      const r = tableRoughness(j, o.size);
      const s =
        o.strategy === 'quadrature' ? splitSum(mu, r, { geometry: o.geometry }) : splitSumMonteCarlo(mu, r, o.samples, o.strategy, { geometry: o.geometry });
      out.push(s.scale, s.bias);
    }
  return out;
}

/** dominantDirectionMix at the LUT's nodes, row j after row j - 1. */
function referenceDominantDirection(o: { size: number; geometry: GeometryModel }): number[] {
  const out: number[] = [];
  for (let j = 0; j < o.size; j++)
    for (let i = 0; i < o.size; i++) out.push(dominantDirectionMix(tableNdotV(i, o.size), tableRoughness(j, o.size), { geometry: o.geometry }));
  return out;
}

let probe: Probe | undefined;
const get = (): Probe => (probe ??= new Probe());

const api = {
  evaluate: async (inputs: ProbeInput[], model?: Model, precision?: VariantPrecision) => get().evaluate(inputs, model, precision),
  evaluateTerms: async (inputs: ProbeInput[], model?: Model, precision?: VariantPrecision, switches?: ProbeSwitches) =>
    get().evaluateTerms(inputs, model, precision, switches),
  splitSumLut: async (options: DfgLutOptions) => get().splitSumLut(options),
  compileFailure: async (defines: Record<string, string>, via: 'raw' | 'three') => get().compileFailure(defines, via),
  referenceTerms: async (inputs: ProbeInput[], model?: Model) => referenceTerms(inputs, model),
  referenceBlinnPhong: async (inputs: ProbeInput[]) => inputs.map(({ material, n, v, l }) => evaluateBlinnPhong(material, n, v, l)),
  referenceSplitSum: async (o: Parameters<typeof referenceSplitSum>[0]) => referenceSplitSum(o),
  referenceDominantDirection: async (o: Parameters<typeof referenceDominantDirection>[0]) => referenceDominantDirection(o),
  renderer: () => {
    const gl = get().gl;
    return String(gl.getParameter(gl.RENDERER));
  },
};

declare global {
  interface Window {
    brdfProbe: typeof api;
  }
}
window.brdfProbe = api;
document.body.dataset.probe = 'ready';
