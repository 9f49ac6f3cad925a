/**
 * The playground's GPU probe: the reader's functions (composed into the library by compose.ts)
 * evaluated over many inputs, one per texel of RGBA32F targets, read back as floats, for the
 * checks of checks.ts. Raw WebGL2 on the page's one context: every piece of GL state it changes
 * is saved before and restored after each run (the three.js renderer's state cache stays true),
 * and everything it creates is deleted (dispose). Learnt from tests/gpu/probe.ts.
 *
 *   const probe = new PlaygroundProbe(gl, composeReaderFiles(text).files);
 *   await probe.compile();          // KHR_parallel_shader_compile where there is one
 *   const terms = await probe.terms([{ NdotV, NdotL, NdotH, NxH2, VdotH, alpha, F0, F90 }]);
 *   const f = await probe.brdf([{ material, n, v, l }]);
 *   probe.dispose();
 */
import type { Material, Vec3 } from '../../brdf/index';
import type { BuiltShader, ShaderFileSet } from '../core/shaderLoader';
import { buildShader, shaderCompileError } from '../core/shaderLoader';
import { DEFAULT_VARIANT, variantBuildOptions } from '../material/variants';
import { gpuDone } from './fence';

/** Scalar arguments of the terms, as the reference signatures take them (shaders/brdf/*.glsl). */
export interface TermArgs {
  NdotV: number;
  NdotL: number;
  NdotH: number;
  /** |n x h|^2 */
  NxH2: number;
  VdotH: number;
  alpha: number;
  F0: number;
  F90: number;
}

/** The reader's (or the library's) terms at one TermArgs. */
export interface TermValues {
  D_GGX: number;
  /** F_Schlick(VdotH, F0, F90) */
  F_Schlick: number;
  /** F_Schlick(VdotH, vec3(F0)).r, the overload the material shader calls (F90 = 1) */
  F_SchlickRGB: number;
  G_SchlickGGX: number;
  V_SchlickGGX: number;
}

/** One BRDF evaluation: directions need not be unit length (the shader normalises). */
export interface BrdfSample {
  material: Material;
  n: Vec3;
  v: Vec3;
  l: Vec3;
}

export interface BrdfSampleValue {
  /** false where f_r is zero by definition (below the horizon, l = -v) */
  valid: boolean;
  diffuse: Vec3;
  specular: Vec3;
}

/** What the checks need evaluated: the GPU probe here, or the TS reference (checks.ts) for tests. */
export interface ProbeEvaluator {
  terms(args: readonly TermArgs[]): Promise<TermValues[]>;
  brdf(samples: readonly BrdfSample[]): Promise<BrdfSampleValue[]>;
}

const PROBE_ENTRY = 'playground/probe.frag';
const VERTEX_ENTRY = 'fullscreen.vert';
/** Texels per row of the input and output textures (rows as many as needed). */
const MAX_WIDTH = 256;
/** Milliseconds between polls of KHR_parallel_shader_compile's completion status. */
const COMPILE_POLL_MS = 4;

type Mode = 'terms' | 'brdf';

/** The probe's shaders for a file set, in one mode. */
export function buildPlaygroundProbeShaders(files: ShaderFileSet, mode: Mode): { vertex: BuiltShader; fragment: BuiltShader } {
  const { defines, precision } = variantBuildOptions(DEFAULT_VARIANT);
  return {
    vertex: buildShader(VERTEX_ENTRY, { stage: 'vertex', files }),
    fragment: buildShader(PROBE_ENTRY, {
      stage: 'fragment',
      precision,
      files,
      defines: { ...defines, PLAYGROUND_PROBE_TERMS: mode === 'terms' ? '1' : '0' },
    }),
  };
}

export class PlaygroundProbe implements ProbeEvaluator {
  private readonly programs = new Map<Mode, Promise<WebGLProgram>>();
  private readonly created: WebGLProgram[] = [];
  private disposed = false;

  constructor(
    readonly gl: WebGL2RenderingContext,
    readonly files: ShaderFileSet,
  ) {}

  /** Compile both programs; rejects with a ShaderCompileError whose log maps to the reader's lines. */
  async compile(): Promise<void> {
    await Promise.all([this.program('terms'), this.program('brdf')]);
  }

  async terms(args: readonly TermArgs[]): Promise<TermValues[]> {
    const program = await this.program('terms');
    const [a, b] = await this.run(program, args.length, 2, (put) => {
      args.forEach((x, k) => {
        put(0, k, x.NdotV, x.NdotL, x.NdotH, x.NxH2);
        put(1, k, x.VdotH, x.alpha, x.F0, x.F90);
      });
    });
    return args.map((_, k) => ({
      D_GGX: a![k * 4]!,
      F_Schlick: a![k * 4 + 1]!,
      F_SchlickRGB: a![k * 4 + 2]!,
      G_SchlickGGX: b![k * 4]!,
      V_SchlickGGX: b![k * 4 + 1]!,
    }));
  }

  async brdf(samples: readonly BrdfSample[]): Promise<BrdfSampleValue[]> {
    const program = await this.program('brdf');
    const [a, b] = await this.run(program, samples.length, 4, (put) => {
      samples.forEach(({ material: m, n, v, l }, k) => {
        put(0, k, m.albedo[0], m.albedo[1], m.albedo[2], m.metallic);
        put(1, k, n[0], n[1], n[2], m.roughness);
        put(2, k, v[0], v[1], v[2], 0);
        put(3, k, l[0], l[1], l[2], 0);
      });
    });
    const v3 = (x: Float32Array, k: number): Vec3 => [x[k * 4]!, x[k * 4 + 1]!, x[k * 4 + 2]!];
    return samples.map((_, k) => ({ valid: a![k * 4 + 3] === 1, diffuse: v3(a!, k), specular: v3(b!, k) }));
  }

  /** Delete the programs. The probe cannot be used after. */
  dispose(): void {
    this.disposed = true;
    for (const p of this.created) this.gl.deleteProgram(p);
    this.created.length = 0;
    this.programs.clear();
  }

  private program(mode: Mode): Promise<WebGLProgram> {
    if (this.disposed) return Promise.reject(new Error('the playground probe was disposed'));
    let p = this.programs.get(mode);
    if (!p) {
      const { vertex, fragment } = buildPlaygroundProbeShaders(this.files, mode);
      p = linkProgramAsync(this.gl, vertex, fragment).then((program) => {
        this.created.push(program);
        return program;
      });
      this.programs.set(mode, p);
    }
    return p;
  }

  /**
   * One draw: `count` inputs packed into `blocks` stacked row blocks of an RGBA32F texture by
   * `fill`, two RGBA32F outputs read back. The read-back waits for a fence after the draw (polled
   * between tasks, never blocking): a program's first draw is where SwiftShader builds its
   * pipeline (up to a second here), and a read-back straight after it would hold the page's
   * thread for all of that. The GL state is restored after the draw and after the read-back.
   */
  private async run(
    program: WebGLProgram,
    count: number,
    blocks: number,
    fill: (put: (block: number, k: number, x: number, y: number, z: number, w: number) => void) => void,
  ): Promise<Float32Array[]> {
    if (this.disposed) throw new Error('the playground probe was disposed');
    const gl = this.gl;
    const width = Math.max(1, Math.min(MAX_WIDTH, count));
    const rows = Math.max(1, Math.ceil(count / width));
    const data = new Float32Array(width * rows * blocks * 4);
    fill((block, k, x, y, z, w) => {
      const at = ((block * rows + Math.floor(k / width)) * width + (k % width)) * 4;
      data[at] = x;
      data[at + 1] = y;
      data[at + 2] = z;
      data[at + 3] = w;
    });
    const made: { textures: WebGLTexture[]; fbo: WebGLFramebuffer | null; vao: WebGLVertexArrayObject | null } = { textures: [], fbo: null, vao: null };
    try {
      this.draw(program, width, rows, blocks, data, made);
      await gpuDone(gl);
      if (gl.isContextLost()) throw new Error('the graphics context was lost');
      return this.readOutputs(made.fbo, width, rows);
    } finally {
      if (made.fbo) gl.deleteFramebuffer(made.fbo);
      if (made.vao) gl.deleteVertexArray(made.vao);
      for (const t of made.textures) gl.deleteTexture(t);
    }
  }

  /** The draw of run(), into two float outputs attached to `made.fbo`; the GL state is restored after it. */
  private draw(
    program: WebGLProgram,
    width: number,
    rows: number,
    blocks: number,
    data: Float32Array,
    made: { textures: WebGLTexture[]; fbo: WebGLFramebuffer | null; vao: WebGLVertexArrayObject | null },
  ): void {
    const gl = this.gl;
    const saved = saveState(gl);
    try {
      setNeutralState(gl);
      const input = floatTexture(gl, width, rows * blocks, data);
      const outputs = [floatTexture(gl, width, rows, null), floatTexture(gl, width, rows, null)];
      made.textures.push(input, ...outputs);
      made.fbo = gl.createFramebuffer();
      gl.bindFramebuffer(gl.FRAMEBUFFER, made.fbo);
      outputs.forEach((t, k) => {
        gl.framebufferTexture2D(gl.FRAMEBUFFER, gl.COLOR_ATTACHMENT0 + k, gl.TEXTURE_2D, t, 0);
      });
      gl.drawBuffers(outputs.map((_, k) => gl.COLOR_ATTACHMENT0 + k));
      const status = gl.checkFramebufferStatus(gl.FRAMEBUFFER);
      if (status !== gl.FRAMEBUFFER_COMPLETE) throw new Error(`float framebuffer incomplete: 0x${status.toString(16)}`);
      made.vao = gl.createVertexArray();
      gl.bindVertexArray(made.vao);
      gl.viewport(0, 0, width, rows);
      gl.useProgram(program);
      gl.activeTexture(gl.TEXTURE0);
      gl.bindTexture(gl.TEXTURE_2D, input);
      gl.uniform1i(gl.getUniformLocation(program, 'uInputs'), 0);
      gl.uniform1i(gl.getUniformLocation(program, 'uRows'), rows);
      gl.drawArrays(gl.TRIANGLES, 0, 3);
    } finally {
      restoreState(gl, saved);
    }
  }

  /** The two outputs of `fbo`, read back (the GL state restored after). */
  private readOutputs(fbo: WebGLFramebuffer | null, width: number, rows: number): Float32Array[] {
    const gl = this.gl;
    const saved = saveState(gl);
    try {
      setNeutralState(gl);
      gl.bindFramebuffer(gl.READ_FRAMEBUFFER, fbo);
      return [0, 1].map((k) => {
        const pixels = new Float32Array(width * rows * 4);
        gl.readBuffer(gl.COLOR_ATTACHMENT0 + k);
        gl.readPixels(0, 0, width, rows, gl.RGBA, gl.FLOAT, pixels);
        return pixels;
      });
    } finally {
      restoreState(gl, saved);
    }
  }
}

function floatTexture(gl: WebGL2RenderingContext, width: number, height: number, data: Float32Array | null): WebGLTexture {
  const texture = gl.createTexture();
  if (!texture) throw new Error('gl.createTexture returned null (context lost?)');
  gl.bindTexture(gl.TEXTURE_2D, texture);
  gl.texImage2D(gl.TEXTURE_2D, 0, gl.RGBA32F, width, height, 0, gl.RGBA, gl.FLOAT, data);
  gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MIN_FILTER, gl.NEAREST);
  gl.texParameteri(gl.TEXTURE_2D, gl.TEXTURE_MAG_FILTER, gl.NEAREST);
  return texture;
}

// ---------------------------------------------------------------------------------------------
// Compiling without blocking the page

/**
 * Compile and link, waiting for KHR_parallel_shader_compile's COMPLETION_STATUS_KHR (polled
 * between tasks) where the browser has it, so a slow compile never blocks the page; without
 * the extension the status query itself waits. Rejects with a ShaderCompileError (the loader's
 * file:line mapping, so the reader's lines) on a compile error.
 */
export async function linkProgramAsync(gl: WebGL2RenderingContext, vertex: BuiltShader, fragment: BuiltShader): Promise<WebGLProgram> {
  const parallel = gl.getExtension('KHR_parallel_shader_compile') as { COMPLETION_STATUS_KHR: number } | null;
  const shaders = [vertex, fragment].map((built) => {
    const shader = gl.createShader(built.stage === 'vertex' ? gl.VERTEX_SHADER : gl.FRAGMENT_SHADER);
    if (!shader) throw new Error('gl.createShader returned null (context lost?)');
    gl.shaderSource(shader, built.code);
    gl.compileShader(shader);
    return { built, shader };
  });
  const program = gl.createProgram();
  if (!program) throw new Error('gl.createProgram returned null (context lost?)');
  for (const { shader } of shaders) gl.attachShader(program, shader);
  gl.linkProgram(program);
  if (parallel) while (!gl.getProgramParameter(program, parallel.COMPLETION_STATUS_KHR)) await new Promise((r) => setTimeout(r, COMPILE_POLL_MS));
  try {
    for (const { built, shader } of shaders)
      if (!gl.getShaderParameter(shader, gl.COMPILE_STATUS))
        throw shaderCompileError(`${built.entry} (${built.stage})`, gl.getShaderInfoLog(shader) ?? '', built.fileSet);
    if (!gl.getProgramParameter(program, gl.LINK_STATUS))
      throw new Error(`${vertex.entry} + ${fragment.entry} failed to link:\n${gl.getProgramInfoLog(program) ?? ''}`);
  } catch (e) {
    gl.deleteProgram(program);
    throw e;
  } finally {
    for (const { shader } of shaders) gl.deleteShader(shader);
  }
  return program;
}

// ---------------------------------------------------------------------------------------------
// The GL state a run changes, saved and restored

const CAPABILITIES = [
  'BLEND',
  'CULL_FACE',
  'DEPTH_TEST',
  'DITHER',
  'POLYGON_OFFSET_FILL',
  'RASTERIZER_DISCARD',
  'SAMPLE_ALPHA_TO_COVERAGE',
  'SAMPLE_COVERAGE',
  'SCISSOR_TEST',
  'STENCIL_TEST',
] as const;

/** Pixel-store parameters: the page's renderer sets some (three.js: flip Y, alignment) and keeps them. */
const PIXEL_STORE = [
  'UNPACK_FLIP_Y_WEBGL',
  'UNPACK_PREMULTIPLY_ALPHA_WEBGL',
  'UNPACK_ALIGNMENT',
  'UNPACK_ROW_LENGTH',
  'UNPACK_SKIP_ROWS',
  'UNPACK_SKIP_PIXELS',
  'PACK_ALIGNMENT',
  'PACK_ROW_LENGTH',
  'PACK_SKIP_ROWS',
  'PACK_SKIP_PIXELS',
] as const;

/** The neutral values of PIXEL_STORE for tightly packed float data. */
const PIXEL_STORE_NEUTRAL: Record<(typeof PIXEL_STORE)[number], number | boolean> = {
  UNPACK_FLIP_Y_WEBGL: false,
  UNPACK_PREMULTIPLY_ALPHA_WEBGL: false,
  UNPACK_ALIGNMENT: 4,
  UNPACK_ROW_LENGTH: 0,
  UNPACK_SKIP_ROWS: 0,
  UNPACK_SKIP_PIXELS: 0,
  PACK_ALIGNMENT: 4,
  PACK_ROW_LENGTH: 0,
  PACK_SKIP_ROWS: 0,
  PACK_SKIP_PIXELS: 0,
};

interface SavedState {
  drawFramebuffer: WebGLFramebuffer | null;
  readFramebuffer: WebGLFramebuffer | null;
  viewport: Int32Array;
  program: WebGLProgram | null;
  vao: WebGLVertexArrayObject | null;
  activeTexture: number;
  texture0: WebGLTexture | null;
  sampler0: WebGLSampler | null;
  unpackBuffer: WebGLBuffer | null;
  packBuffer: WebGLBuffer | null;
  colorMask: boolean[];
  capabilities: boolean[];
  pixelStore: (number | boolean)[];
}

export function saveState(gl: WebGL2RenderingContext): SavedState {
  const activeTexture = gl.getParameter(gl.ACTIVE_TEXTURE) as number;
  gl.activeTexture(gl.TEXTURE0);
  const texture0 = gl.getParameter(gl.TEXTURE_BINDING_2D) as WebGLTexture | null;
  const sampler0 = gl.getParameter(gl.SAMPLER_BINDING) as WebGLSampler | null;
  gl.activeTexture(activeTexture);
  return {
    drawFramebuffer: gl.getParameter(gl.DRAW_FRAMEBUFFER_BINDING),
    readFramebuffer: gl.getParameter(gl.READ_FRAMEBUFFER_BINDING),
    viewport: gl.getParameter(gl.VIEWPORT),
    program: gl.getParameter(gl.CURRENT_PROGRAM),
    vao: gl.getParameter(gl.VERTEX_ARRAY_BINDING),
    activeTexture,
    texture0,
    sampler0,
    unpackBuffer: gl.getParameter(gl.PIXEL_UNPACK_BUFFER_BINDING),
    packBuffer: gl.getParameter(gl.PIXEL_PACK_BUFFER_BINDING),
    colorMask: gl.getParameter(gl.COLOR_WRITEMASK),
    capabilities: CAPABILITIES.map((c) => gl.isEnabled(gl[c])),
    pixelStore: PIXEL_STORE.map((p) => gl.getParameter(gl[p])),
  };
}

function setNeutralState(gl: WebGL2RenderingContext): void {
  for (const c of CAPABILITIES) gl.disable(gl[c]);
  gl.colorMask(true, true, true, true);
  gl.bindBuffer(gl.PIXEL_UNPACK_BUFFER, null);
  gl.bindBuffer(gl.PIXEL_PACK_BUFFER, null);
  gl.activeTexture(gl.TEXTURE0);
  gl.bindSampler(0, null);
  for (const p of PIXEL_STORE) gl.pixelStorei(gl[p], Number(PIXEL_STORE_NEUTRAL[p]));
}

export function restoreState(gl: WebGL2RenderingContext, s: SavedState): void {
  CAPABILITIES.forEach((c, k) => {
    if (s.capabilities[k]) gl.enable(gl[c]);
    else gl.disable(gl[c]);
  });
  PIXEL_STORE.forEach((p, k) => {
    gl.pixelStorei(gl[p], Number(s.pixelStore[k]));
  });
  const [r, g, b, a] = s.colorMask;
  gl.colorMask(Boolean(r), Boolean(g), Boolean(b), Boolean(a));
  gl.bindBuffer(gl.PIXEL_UNPACK_BUFFER, s.unpackBuffer);
  gl.bindBuffer(gl.PIXEL_PACK_BUFFER, s.packBuffer);
  gl.activeTexture(gl.TEXTURE0);
  gl.bindTexture(gl.TEXTURE_2D, s.texture0);
  gl.bindSampler(0, s.sampler0);
  gl.activeTexture(s.activeTexture);
  gl.bindVertexArray(s.vao);
  gl.useProgram(s.program);
  gl.bindFramebuffer(gl.DRAW_FRAMEBUFFER, s.drawFramebuffer);
  gl.bindFramebuffer(gl.READ_FRAMEBUFFER, s.readFramebuffer);
  gl.viewport(s.viewport[0]!, s.viewport[1]!, s.viewport[2]!, s.viewport[3]!);
}
