/**
 * The reader's sphere program: shaders/playground/sphere.frag built from the reader's file set
 * (./compose.ts), checked by the driver before three.js ever sees it, so a broken text never
 * reaches the page renderer (its error reporting, its program cache, the other widgets).
 *
 *   const build = buildReaderShaders(text);              // never throws
 *   if (build.ok) { const r = await checkCompile(gl, build.vertex, build.fragment); ... }
 *
 * checkCompile compiles and links with raw WebGL2 on the shared context and, where the browser
 * has KHR_parallel_shader_compile, waits for the driver without blocking (it polls
 * COMPLETION_STATUS_KHR once a frame), so typing never stalls the page. It only creates and
 * deletes its own shader and program objects: the bindings three.js caches are untouched.
 */
import type { BuiltShader } from '../core/shaderLoader';
import { buildShader } from '../core/shaderLoader';
import { DEFAULT_VARIANT, type MaterialVariant, variantBuildOptions } from '../material/variants';
import { type ComposedFiles, composeReaderFiles, type ReaderDiagnostic, readerDiagnostics } from './compose';

export const SPHERE_ENTRY = 'playground/sphere.frag';
const VERTEX_ENTRY = 'material.vert';

/**
 * The models the sphere is shaded with: the reference's (DEFAULT_VARIANT), except that a text
 * which replaces a geometry or diffuse model's function is shown with that model, so its
 * function is the one drawn. Both spheres use the same variant.
 */
export function variantForReader(replaced: readonly string[]): MaterialVariant {
  const names = new Set(replaced.map((s) => s.slice(0, s.indexOf('('))));
  const has = (...n: string[]) => n.some((x) => names.has(x));
  const geometry = has('V_SmithGGXCorrelated', 'G_SmithHeightCorrelated', 'Lambda_GGX')
    ? 'smith-height-correlated'
    : has('G_SmithSeparable', 'V_SmithSeparable', 'G1_Smith')
      ? 'smith-separable'
      : 'schlick-ggx';
  return { ...DEFAULT_VARIANT, geometry, diffuse: has('Fd_Burley') ? 'burley' : 'lambert', multiScatter: false };
}

export type ReaderBuild =
  | { ok: true; composed: ComposedFiles; variant: MaterialVariant; vertex: BuiltShader; fragment: BuiltShader }
  | { ok: false; composed: ComposedFiles; diagnostics: ReaderDiagnostic[] };

/** Both stages of an entry for a variant, from a file set. */
export function buildSphereShaders(variant: MaterialVariant, files: ComposedFiles['files']): { vertex: BuiltShader; fragment: BuiltShader } {
  const { defines, precision } = variantBuildOptions(variant);
  return {
    vertex: buildShader(VERTEX_ENTRY, { stage: 'vertex', files }),
    fragment: buildShader(SPHERE_ENTRY, { stage: 'fragment', precision, defines, files }),
  };
}

/** The sphere's shaders with the reader's text in them; a text the loader cannot assemble gives diagnostics. */
export function buildReaderShaders(readerText: string): ReaderBuild {
  const composed = composeReaderFiles(readerText);
  const variant = variantForReader(composed.replaced);
  try {
    return { ok: true, composed, variant, ...buildSphereShaders(variant, composed.files) };
  } catch (error) {
    return { ok: false, composed, diagnostics: readerDiagnostics(error instanceof Error ? error.message : String(error), composed.files) };
  }
}

export type CompileCheck = { ok: true } | { ok: false; log: string };

/** COMPLETION_STATUS_KHR of KHR_parallel_shader_compile (the extension object carries it too). */
const COMPLETION_STATUS_KHR = 0x91b1;

/** Wait until the driver is done with `object` (a shader or program), a frame at a time, where it can say so. */
async function driverDone(gl: WebGL2RenderingContext, parallel: boolean, query: () => unknown): Promise<void> {
  if (!parallel) return;
  while (!gl.isContextLost() && query() !== true) await new Promise<void>((resolve) => requestAnimationFrame(() => resolve()));
}

/**
 * Compile and link the pair on `gl`: ok, or the failing stage's info log (fragment first: the
 * reader's text is there). The objects are deleted either way; three.js builds its own.
 */
export async function checkCompile(gl: WebGL2RenderingContext, vertex: BuiltShader, fragment: BuiltShader): Promise<CompileCheck> {
  const parallel = gl.getExtension('KHR_parallel_shader_compile') !== null;
  const vs = gl.createShader(gl.VERTEX_SHADER);
  const fs = gl.createShader(gl.FRAGMENT_SHADER);
  const program = gl.createProgram();
  if (!vs || !fs || !program) return { ok: false, log: 'the graphics context is lost' };
  try {
    gl.shaderSource(vs, vertex.code);
    gl.shaderSource(fs, fragment.code);
    gl.compileShader(vs);
    gl.compileShader(fs);
    gl.attachShader(program, vs);
    gl.attachShader(program, fs);
    gl.linkProgram(program);
    await driverDone(gl, parallel, () => gl.getProgramParameter(program, COMPLETION_STATUS_KHR));
    if (gl.isContextLost()) return { ok: false, log: 'the graphics context was lost' };
    if (!gl.getShaderParameter(fs, gl.COMPILE_STATUS)) return { ok: false, log: gl.getShaderInfoLog(fs) ?? '' };
    if (!gl.getShaderParameter(vs, gl.COMPILE_STATUS)) return { ok: false, log: gl.getShaderInfoLog(vs) ?? '' };
    if (!gl.getProgramParameter(program, gl.LINK_STATUS)) return { ok: false, log: gl.getProgramInfoLog(program) ?? 'the program did not link' };
    return { ok: true };
  } finally {
    gl.deleteProgram(program);
    gl.deleteShader(vs);
    gl.deleteShader(fs);
  }
}
