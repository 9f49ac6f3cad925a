/**
 * The GLSL loader: builds a GLSL ES 3.00 shader from an entry file under shaders/, resolving
 * `#include "brdf/D_GGX.glsl"` (paths relative to shaders/), and maps compile errors back to
 * the original file and line.
 *
 * Rules (each one fails loudly with a ShaderBuildError naming file:line):
 * - An include is a line of its own: `#include "path"`. Unknown paths, malformed lines and cycles
 *   (a.glsl -> b.glsl -> a.glsl) are errors.
 * - Include guards are the loader's: a file is emitted once per shader, at its first include
 *   (so shader files carry no #ifndef boilerplate and read cleanly in the lessons).
 *   Because of that, an #include inside #if/#ifdef is refused: a file first met in a disabled
 *   branch would be missing everywhere else.
 * - `#version 300 es` is written by the loader, never by a file.
 *
 * Output layout (BuiltShader.code):
 *   #version 300 es
 *   #line 1 1                  <- generated header: precision, constants, vocabulary, defines
 *   ...
 *   #line 1 <id of entry>      <- every file starts with #line 1 <its id>, and after an included
 *   ...                           file the includer resumes with #line <next line> <its id>
 * Source-string numbers are stable per file set: 0 = whatever precedes our code (the #version
 * line, or three.js's own prelude), 1 = the generated header, 2 + k = the k-th file of the sorted
 * file set. ANGLE (Chromium) and glslangValidator both report errors as "ERROR: <source>:<line>",
 * with #line setting the number of the following line (ESSL 3.00 sec. 3.4), so translation needs
 * no knowledge of what three.js or anyone else prepends.
 */
import { GLSL_CONSTANT_GROUPS } from './glslConstants';

/** Shader sources by path relative to shaders/ ('brdf/D_GGX.glsl'). */
export type ShaderFileSet = Readonly<Record<string, string>>;

export type ShaderStage = 'vertex' | 'fragment';
export type FloatPrecision = 'highp' | 'mediump';

export interface BuildOptions {
  stage: ShaderStage;
  /** Extra `#define NAME value` lines after the constants (variant defines, sample counts). */
  defines?: Readonly<Record<string, string>>;
  /**
   * New values for defines already written, generated constants included: for tests that
   * inject a deliberate error. Naming a define that is not written is an error.
   */
  overrides?: Readonly<Record<string, string>>;
  /** Default float precision of the stage; the vertex stage is always highp. Default 'highp'. */
  precision?: FloatPrecision;
  /** The file set to resolve from; default SHADER_FILES (everything under shaders/). */
  files?: ShaderFileSet;
}

export interface BuiltShader {
  entry: string;
  stage: ShaderStage;
  /** The complete source, `#version 300 es` first: for raw WebGL2 and glslangValidator. */
  code: string;
  /**
   * The same without the #version line: for three.js (RawShaderMaterial with glslVersion GLSL3
   * writes `#version 300 es` and two `#define SHADER_*` lines itself).
   */
  body: string;
  /** Files in the order they were emitted (entry first). */
  files: readonly string[];
  /** The file set it was built from (to translate its compile log). */
  fileSet: ShaderFileSet;
}

export const GLSL_VERSION_LINE = '#version 300 es';
/** First line of every generated header, followed by `<entry> (<stage>)`: how a log is recognised as ours. */
export const SHADER_HEADER_MARKER = '// pbr-lab shader:';
const PRELUDE_SOURCE = 0;
const HEADER_SOURCE = 1;
const FIRST_FILE_SOURCE = 2;

/** Every .glsl/.vert/.frag under shaders/, bundled by Vite (and by Vitest in Node). */
export const SHADER_FILES: ShaderFileSet = normaliseGlobKeys(
  import.meta.glob<string>('../../../shaders/**/*.{glsl,vert,frag}', { query: '?raw', import: 'default', eager: true }),
);

function normaliseGlobKeys(raw: Record<string, string>): ShaderFileSet {
  const out: Record<string, string> = {};
  for (const [key, source] of Object.entries(raw)) out[key.replace(/^.*?\/shaders\//, '')] = source;
  return Object.freeze(out);
}

/** A shader that cannot be assembled: unknown include, cycle, malformed directive, bad define. */
export class ShaderBuildError extends Error {
  override name = 'ShaderBuildError';
}

/** Source-string number of each file of a set (sorted, so numbers do not depend on build order). */
export function sourceNumbers(files: ShaderFileSet): Map<string, number> {
  const sorted = Object.keys(files).sort();
  return new Map(sorted.map((path, k) => [path, FIRST_FILE_SOURCE + k]));
}

/** Name of a source-string number as it should appear in a message. */
export function sourceName(id: number, files: ShaderFileSet = SHADER_FILES): string {
  if (id === PRELUDE_SOURCE) return '<prelude>';
  if (id === HEADER_SOURCE) return '<generated header>';
  const path = Object.keys(files).sort()[id - FIRST_FILE_SOURCE];
  return path === undefined ? `<unknown source ${id}>` : `shaders/${path}`;
}

const INCLUDE_LINE = /^\s*#\s*include\s+"([^"\n]+)"\s*(?:\/\/.*)?$/;
const DIRECTIVE = /^\s*#\s*(\w+)/;
const DEFINE_NAME = /^[A-Za-z_][A-Za-z0-9_]*$/;

/** Build one shader stage from an entry file. */
export function buildShader(entry: string, options: BuildOptions): BuiltShader {
  const files = options.files ?? SHADER_FILES;
  const ids = sourceNumbers(files);
  if (!(entry in files)) throw new ShaderBuildError(`unknown shader entry "${entry}" (known: ${Object.keys(files).sort().join(', ')})`);
  const emitted: string[] = [];
  const out: string[] = [];
  const emit = (path: string, stack: readonly string[]): void => {
    emitted.push(path);
    const id = ids.get(path)!;
    out.push(`#line 1 ${id}`);
    const lines = files[path]!.replace(/\r\n?/g, '\n').split('\n');
    if (lines.length > 0 && lines[lines.length - 1] === '') lines.pop();
    let depth = 0;
    lines.forEach((text, index) => {
      const where = `shaders/${path}:${index + 1}`;
      const directive = DIRECTIVE.exec(text)?.[1];
      if (directive === 'if' || directive === 'ifdef' || directive === 'ifndef') depth++;
      else if (directive === 'endif') depth--;
      else if (directive === 'version') throw new ShaderBuildError(`${where}: #version is written by the loader; remove it from the file`);
      if (directive !== 'include') {
        out.push(text);
        return;
      }
      const target = INCLUDE_LINE.exec(text)?.[1];
      if (target === undefined) throw new ShaderBuildError(`${where}: malformed #include (expected #include "path/relative/to/shaders.glsl"): ${text.trim()}`);
      if (depth > 0)
        throw new ShaderBuildError(
          `${where}: #include "${target}" inside #if: includes must be unconditional (each file is emitted once, at its first include)`,
        );
      if (!(target in files)) throw new ShaderBuildError(`${where}: unknown include "${target}"`);
      if (stack.includes(target)) throw new ShaderBuildError(`${where}: include cycle ${[...stack, target].map((p) => `shaders/${p}`).join(' -> ')}`);
      if (emitted.includes(target)) {
        out.push(`// #include "${target}" (already included)`);
        return;
      }
      emit(target, [...stack, target]);
      out.push(`#line ${index + 2} ${id}`);
    });
  };
  emit(entry, [entry]);
  const header = generatedHeader(entry, options);
  const body = `${[`#line 1 ${HEADER_SOURCE}`, ...header, ...out].join('\n')}\n`;
  return { entry, stage: options.stage, code: `${GLSL_VERSION_LINE}\n${body}`, body, files: emitted, fileSet: files };
}

function generatedHeader(entry: string, options: BuildOptions): string[] {
  const precision = options.stage === 'vertex' ? 'highp' : (options.precision ?? 'highp');
  const lines = [
    `${SHADER_HEADER_MARKER} ${entry} (${options.stage})`,
    '// generated by src/gl/core/shaderLoader.ts: precision, constants (src/gl/core/glslConstants.ts), defines',
    `precision ${precision} float;`,
    'precision highp int;',
    'precision highp sampler2D;',
  ];
  const defines = new Map<string, string>([
    [`SHADER_STAGE_${options.stage.toUpperCase()}`, '1'],
    ['BRDF_MEDIUMP', precision === 'mediump' ? '1' : '0'],
  ]);
  const origins = new Map<string, string>();
  const push = (name: string, value: string, origin: string): void => {
    if (!DEFINE_NAME.test(name)) throw new ShaderBuildError(`${origin}: "${name}" is not a valid macro name`);
    if (/[\n\r]/.test(value)) throw new ShaderBuildError(`${origin}: the value of ${name} spans lines`);
    if (defines.has(name))
      throw new ShaderBuildError(`${origin}: ${name} is already defined by the loader${origins.has(name) ? ` (${origins.get(name)})` : ''}`);
    defines.set(name, value);
    origins.set(name, origin);
  };
  for (const group of GLSL_CONSTANT_GROUPS) for (const [name, value] of Object.entries(group.defines)) push(name, value, group.origin);
  for (const [name, value] of Object.entries(options.defines ?? {})) push(name, value, 'build defines');
  for (const [name, value] of Object.entries(options.overrides ?? {})) {
    if (!defines.has(name)) throw new ShaderBuildError(`override of ${name}: no such define`);
    if (/[\n\r]/.test(value)) throw new ShaderBuildError(`override of ${name}: the value spans lines`);
    defines.set(name, value);
  }
  let origin: string | undefined;
  for (const [name, value] of defines) {
    if (origins.get(name) !== origin) {
      origin = origins.get(name);
      lines.push(`// ${origin}`);
    }
    lines.push(`#define ${name} ${value}`);
  }
  return lines;
}

// ---------------------------------------------------------------------------------------------
// Compile errors, mapped back to files

export interface ShaderDiagnostic {
  severity: 'ERROR' | 'WARNING';
  /** 'shaders/brdf/D_GGX.glsl', '<generated header>' or '<prelude>' */
  file: string;
  line: number;
  message: string;
}

const LOG_LINE = /^(ERROR|WARNING): (\d+):(\d+): ?(.*)$/;

/** Parse a GLSL info log (ANGLE or glslangValidator format) into diagnostics with file names. */
export function parseShaderLog(log: string, files: ShaderFileSet = SHADER_FILES): ShaderDiagnostic[] {
  const out: ShaderDiagnostic[] = [];
  for (const raw of log.split('\n')) {
    const m = LOG_LINE.exec(raw.trim());
    if (!m) continue;
    out.push({ severity: m[1] as 'ERROR' | 'WARNING', file: sourceName(Number(m[2]), files), line: Number(m[3]), message: m[4]! });
  }
  return out;
}

/** The same log with every "ERROR: 5:12:" rewritten as "ERROR: shaders/brdf/D_GGX.glsl:12:". */
export function translateShaderLog(log: string, files: ShaderFileSet = SHADER_FILES): string {
  return log.replace(/(ERROR|WARNING): (\d+):(\d+):/g, (_m, sev: string, src: string, line: string) => `${sev}: ${sourceName(Number(src), files)}:${line}:`);
}

/** A shader that the GLSL compiler refused, with the log mapped to files and the offending lines quoted. */
export class ShaderCompileError extends Error {
  override name = 'ShaderCompileError';
  constructor(
    readonly label: string,
    readonly diagnostics: readonly ShaderDiagnostic[],
    readonly translatedLog: string,
    files: ShaderFileSet = SHADER_FILES,
  ) {
    super(`${label} failed to compile:\n${translatedLog.trim()}${quoteLines(diagnostics, files)}`);
  }
}

function quoteLines(diagnostics: readonly ShaderDiagnostic[], files: ShaderFileSet): string {
  const quoted: string[] = [];
  for (const d of diagnostics) {
    if (d.severity !== 'ERROR' || !d.file.startsWith('shaders/')) continue;
    const text = files[d.file.slice('shaders/'.length)]?.split('\n')[d.line - 1];
    if (text !== undefined) quoted.push(`  ${d.file}:${d.line}: ${text.trim()}`);
  }
  return quoted.length ? `\n${[...new Set(quoted)].join('\n')}` : '';
}

/** Throw a ShaderCompileError for a failed compile log; `label` names the entry (and stage). */
export function shaderCompileError(label: string, log: string, files: ShaderFileSet = SHADER_FILES): ShaderCompileError {
  return new ShaderCompileError(label, parseShaderLog(log, files), translateShaderLog(log, files), files);
}

// ---------------------------------------------------------------------------------------------
// Raw WebGL2 helpers (the GPU tests' probe, tests/gpu/probe.ts); three.js programs go through src/gl/core/programs.ts.

/** Compile a built shader; on failure throw a ShaderCompileError naming the original file:line. */
export function compileShader(gl: WebGL2RenderingContext, built: BuiltShader): WebGLShader {
  const shader = gl.createShader(built.stage === 'vertex' ? gl.VERTEX_SHADER : gl.FRAGMENT_SHADER);
  if (!shader) throw new Error('gl.createShader returned null (context lost?)');
  gl.shaderSource(shader, built.code);
  gl.compileShader(shader);
  if (!gl.getShaderParameter(shader, gl.COMPILE_STATUS)) {
    const log = gl.getShaderInfoLog(shader) ?? '';
    gl.deleteShader(shader);
    throw shaderCompileError(`${built.entry} (${built.stage})`, log, built.fileSet);
  }
  return shader;
}

/** Compile and link a vertex + fragment pair. */
export function linkProgram(gl: WebGL2RenderingContext, vertex: BuiltShader, fragment: BuiltShader): WebGLProgram {
  const vs = compileShader(gl, vertex);
  const fs = compileShader(gl, fragment);
  const program = gl.createProgram();
  if (!program) throw new Error('gl.createProgram returned null (context lost?)');
  gl.attachShader(program, vs);
  gl.attachShader(program, fs);
  gl.linkProgram(program);
  gl.deleteShader(vs);
  gl.deleteShader(fs);
  if (!gl.getProgramParameter(program, gl.LINK_STATUS)) {
    const log = gl.getProgramInfoLog(program) ?? '';
    gl.deleteProgram(program);
    throw new Error(`${vertex.entry} + ${fragment.entry} failed to link:\n${translateShaderLog(log)}`);
  }
  return program;
}
