/**
 * The reader's GLSL inside the library: a file set in which the reader's functions take the
 * place of the library's, so any entry built from it (material.frag, a probe) uses them.
 *
 *   const { files } = composeReaderFiles(readerText);
 *   const fragment = buildShader('material.frag', { stage: 'fragment', defines, files });
 *   ... compile; on failure: readerDiagnostics(infoLog, files) -> errors at the reader's lines
 *
 * How: each library term file (under brdf/) that defines a function with the signature of one
 * of the reader's (name and parameter types, as GLSL matches overloads) is rewritten: the
 * reader's functions are cut out of it, and at the place of the first one it includes the
 * library files those functions needed, the loop cap and READER_FILE. The loader emits a file
 * once, at its first include, so the reader's text lands where the first overridden function
 * was, the file's other functions keep working (prototypes of those after that point are
 * declared before it, so the reader may call them), and the reader's own #include of the
 * library resolves like any file's. Errors come back through the loader's #line mapping: the
 * reader's file is a file of the set like any other (parseShaderLog).
 *
 * Loops: every for/while/do-while condition of the reader's text is guarded by pgLoopTick(),
 * a per-invocation budget of READER_LOOP_CAP iterations in all, so no reader shader can keep a
 * GPU busy for long. The guard is inserted on the loop's own line (no line moves).
 */
import type { ShaderFileSet } from '../core/shaderLoader';
import { parseShaderLog, SHADER_FILES } from '../core/shaderLoader';
import { glslInt } from '../core/glslLiterals';
import { type FunctionDefinition, applyInsertions, functionDefinitions, loopGuardInsertions } from './glslScan';
import { hintFor } from './hints';

export const READER_FILE = 'playground/reader.glsl';
/** The loop budget's counter and tick, included before the reader's text. */
export const LOOP_CAP_FILE = 'playground/loopCap.glsl';
/**
 * Loop iterations allowed per shader invocation, all the reader's loops together. A BRDF term
 * needs none (or a handful, for a series); 256 per pixel bounds a 512 x 512 sphere at 67 M
 * iterations, under a second on SwiftShader, where an unbounded loop would hang the page.
 */
export const READER_LOOP_CAP = 256;
/** The folder of the library term files a reader may override. */
export const LIBRARY_PREFIX = 'brdf/';

const LOOP_GUARD = 'pgLoopTick()';
/** Marks the closing parenthesis the guard adds, so columns can be read in the reader's own text. */
const GUARD_CLOSE_MARK = '/*pgLoopCap*/';
const INCLUDE = /^\s*#\s*include\s+"([^"\n]+)"/;

export interface ComposedFiles {
  files: ShaderFileSet;
  /** The library files rewritten to include the reader's text, sorted. */
  overridden: string[];
  /** Names of the functions the reader's text defines, in order (each once). */
  readerFunctions: string[];
  /** The reader's definitions that replace a library function (their signatures). */
  replaced: string[];
  /**
   * Reader functions named like a library function whose parameters match none of its
   * overloads: the library's stays in use. Each with the library's declarations.
   */
  mismatched: { line: number; declaration: string; expected: string[] }[];
}

export interface ReaderDiagnostic {
  /** 1-based line of the reader's text */
  line: number;
  /** 1-based column (the quoted token's, else the line's first character) */
  column: number;
  message: string;
  hint?: string;
}

function loopCapSource(): string {
  return [
    `// The reader's loop budget (src/gl/playground/compose.ts): READER_LOOP_CAP iterations per invocation.`,
    'int pgLoopIterations = 0;',
    'bool pgLoopTick() {',
    '  pgLoopIterations++;',
    `  return pgLoopIterations <= ${glslInt(READER_LOOP_CAP)};`,
    '}',
  ].join('\n');
}

function includesOf(source: string): string[] {
  const out: string[] = [];
  for (const line of source.split('\n')) {
    const target = INCLUDE.exec(line)?.[1];
    if (target !== undefined) out.push(target);
  }
  return out;
}

/** Every file `path` includes, directly or not. */
function transitiveIncludes(path: string, files: ShaderFileSet, seen = new Set<string>()): Set<string> {
  for (const target of includesOf(files[path] ?? '')) {
    if (seen.has(target)) continue;
    seen.add(target);
    transitiveIncludes(target, files, seen);
  }
  return seen;
}

function lineStart(text: string, offset: number): number {
  return text.lastIndexOf('\n', offset - 1) + 1;
}

/** One library file with the reader's functions cut out and READER_FILE included where the first was. */
function rewriteLibraryFile(source: string, defs: readonly FunctionDefinition[], replacedSigs: ReadonlySet<string>, prelude: readonly string[]): string {
  const cut = defs.filter((d) => replacedSigs.has(d.signature));
  const first = cut[0]!;
  const keptAfter = defs.filter((d) => d.start > first.start && !replacedSigs.has(d.signature));
  let out = '';
  let from = 0;
  cut.forEach((d, k) => {
    out += source.slice(from, lineStart(source, d.start));
    if (k === 0) {
      out += [
        `// ${cut.map((c) => c.signature).join(', ')}: the reader's (src/gl/playground/compose.ts)`,
        ...prelude.map((p) => `#include "${p}"`),
        ...keptAfter.map((f) => `${f.declaration};`),
        `#include "${LOOP_CAP_FILE}"`,
        `#include "${READER_FILE}"`,
      ].join('\n');
    } else out += `// ${d.signature}: the reader's`;
    from = d.end;
  });
  return out + source.slice(from);
}

/** The reader's text with its loops guarded and its #include of overridden files turned into comments (same lines). */
function prepareReaderText(readerText: string, overridden: ReadonlySet<string>): string {
  const guarded = applyInsertions(readerText, loopGuardInsertions(readerText, LOOP_GUARD, GUARD_CLOSE_MARK));
  return guarded
    .split('\n')
    .map((line) => {
      const target = INCLUDE.exec(line)?.[1];
      return target !== undefined && overridden.has(target) ? `// ${line.trim()} (this text defines its functions)` : line;
    })
    .join('\n');
}

/**
 * The library file set with the reader's text in it: every library term file whose functions the
 * reader defines is replaced so that it includes READER_FILE instead (the loader emits a file
 * once, at its first include), so any entry (material.frag, probe/probe.frag, ...) built with
 * buildShader(entry, { files }) uses the reader's functions, #include of the library works from
 * the reader's text, and compile errors map to READER_FILE lines via the loader's #line mapping
 * (parseShaderLog). Every loop of the reader's text is bounded (READER_LOOP_CAP).
 */
export function composeReaderFiles(readerText: string, base: ShaderFileSet = SHADER_FILES): ComposedFiles {
  const readerDefs = functionDefinitions(readerText);
  const readerSigs = new Set(readerDefs.map((d) => d.signature));
  const library = Object.keys(base)
    .filter((p) => p.startsWith(LIBRARY_PREFIX) && p !== READER_FILE)
    .sort();
  const defsByFile = new Map(library.map((p) => [p, functionDefinitions(base[p]!)]));
  const replaced = new Set<string>();
  const overridden: string[] = [];
  for (const [path, defs] of defsByFile) {
    const hits = defs.filter((d) => d.unconditional && readerSigs.has(d.signature));
    if (hits.length === 0) continue;
    overridden.push(path);
    for (const d of hits) replaced.add(d.signature);
  }
  const overriddenSet = new Set(overridden);
  // What the reader's functions may need: the other includes of the files they came from, less
  // any that lead back to an overridden file (that would be an include cycle).
  const prelude = [...new Set(overridden.flatMap((p) => includesOf(base[p]!)))].filter(
    (dep) => !overriddenSet.has(dep) && ![...transitiveIncludes(dep, base)].some((t) => overriddenSet.has(t)),
  );
  const files: Record<string, string> = { ...base };
  for (const path of overridden) files[path] = rewriteLibraryFile(base[path]!, defsByFile.get(path)!, replaced, prelude);
  files[LOOP_CAP_FILE] = loopCapSource();
  files[READER_FILE] = prepareReaderText(readerText, overriddenSet);

  const libraryByName = new Map<string, FunctionDefinition[]>();
  for (const defs of defsByFile.values()) for (const d of defs) libraryByName.set(d.name, [...(libraryByName.get(d.name) ?? []), d]);
  const mismatched = readerDefs
    .filter((d) => !replaced.has(d.signature) && libraryByName.has(d.name))
    .map((d) => ({ line: d.line, declaration: d.declaration, expected: libraryByName.get(d.name)!.map((l) => l.declaration) }));
  return {
    files: Object.freeze(files),
    overridden,
    readerFunctions: [...new Set(readerDefs.map((d) => d.name))],
    replaced: readerDefs.filter((d) => replaced.has(d.signature)).map((d) => d.signature),
    mismatched,
  };
}

/** A line of the reader's text as the reader wrote it (the loop guards taken out). */
function readerLine(files: ShaderFileSet, line: number): string {
  const text = files[READER_FILE]?.split('\n')[line - 1] ?? '';
  return text
    .replaceAll(` ${LOOP_GUARD} && (`, '')
    .replaceAll(`${LOOP_GUARD} && (`, '')
    .replaceAll(` ${LOOP_GUARD}`, '')
    .replaceAll(`)${GUARD_CLOSE_MARK}`, '');
}

/** Column of the token a message quotes ('foo' : ...) on the line, else of the line's first character. */
function columnFor(lineText: string, message: string): number {
  const token = /'([^']+)'/.exec(message)?.[1];
  if (token !== undefined) {
    const word = /^\w+$/.test(token) ? new RegExp(`\\b${token}\\b`).exec(lineText)?.index : lineText.indexOf(token);
    if (word !== undefined && word >= 0) return word + 1;
  }
  const first = lineText.search(/\S/);
  return first < 0 ? 1 : first + 1;
}

/** Reader line of a library function the reader's text defines and the library line calls, if any. */
function readerDefinitionCalledBy(libraryLine: string, files: ShaderFileSet): { line: number; name: string } | undefined {
  for (const d of functionDefinitions(files[READER_FILE] ?? '')) if (new RegExp(`\\b${d.name}\\s*\\(`).test(libraryLine)) return { line: d.line, name: d.name };
  return undefined;
}

const BUILD_ERROR = /shaders\/([^\s:]+):(\d+): (.*)/;
const IGNORED_MESSAGES = /compilation terminated|^\s*$/;

function located(files: ShaderFileSet, file: string, line: number, message: string): ReaderDiagnostic {
  if (file === `shaders/${READER_FILE}`) {
    const text = readerLine(files, line);
    const hint = hintFor(message);
    return { line, column: columnFor(text, message), message, ...(hint ? { hint } : {}) };
  }
  const path = file.replace(/^shaders\//, '');
  const libraryText = files[path]?.split('\n')[line - 1] ?? '';
  const caller = readerDefinitionCalledBy(libraryText, files);
  const where = file.startsWith('shaders/') ? `${file}:${line}` : file;
  const hint = hintFor(message) ?? (caller ? `the library calls your ${caller.name} here: keep the library's return type and parameters` : undefined);
  const target = caller?.line ?? 1;
  return {
    line: target,
    column: columnFor(readerLine(files, target), caller?.name ? `'${caller.name}'` : ''),
    message: `${where}: ${message}`,
    ...(hint ? { hint } : {}),
  };
}

/**
 * Every error of a compile log (ANGLE or glslangValidator format) or of a ShaderBuildError's
 * message, in the reader's lines and columns, with plain-language hints for the common GLSL ES
 * 3.00 mistakes. Errors outside the reader's text are put at the reader's definition of the
 * function the failing library line calls (else at line 1), the library place named.
 */
export function readerDiagnostics(log: string, files: ShaderFileSet): ReaderDiagnostic[] {
  const parsed = parseShaderLog(log, files).filter((d) => d.severity === 'ERROR' && !IGNORED_MESSAGES.test(d.message));
  const out: ReaderDiagnostic[] = [];
  if (parsed.length > 0) for (const d of parsed) out.push(located(files, d.file, d.line, d.message.trim()));
  else {
    const m = BUILD_ERROR.exec(log);
    if (m) out.push(located(files, `shaders/${m[1]}`, Number(m[2]), m[3]!.trim()));
    else if (log.trim()) out.push({ line: 1, column: 1, message: log.trim() });
  }
  const seen = new Set<string>();
  return out.filter((d) => {
    const key = `${d.line}:${d.column}:${d.message}`;
    if (seen.has(key)) return false;
    seen.add(key);
    return true;
  });
}
