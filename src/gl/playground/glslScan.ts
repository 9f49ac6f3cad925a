/**
 * Just enough of GLSL's lexical structure for the playground: comments and preprocessor lines
 * blanked out (same length, newlines kept, so every offset and line stays where it was),
 * top-level function definitions with their signatures, and the loops whose conditions the
 * playground bounds. No full parse: the reader's text is compiled by the driver anyway, and a
 * text this scanner misreads fails to compile with the driver's message at the reader's line.
 */

/** The text with // and block comments, and preprocessor lines, replaced by spaces (newlines kept). */
export function blankCommentsAndDirectives(text: string): string {
  const out = text.split('');
  let i = 0;
  let lineStart = true;
  while (i < text.length) {
    const c = text[i]!;
    if (c === '/' && text[i + 1] === '/') {
      while (i < text.length && text[i] !== '\n') out[i++] = ' ';
      continue;
    }
    if (c === '/' && text[i + 1] === '*') {
      const end = text.indexOf('*/', i + 2);
      const stop = end < 0 ? text.length : end + 2;
      for (; i < stop; i++) if (text[i] !== '\n') out[i] = ' ';
      continue;
    }
    if (lineStart && c === '#') {
      // A directive runs to the end of its line (backslash continuations are not used in shaders/).
      while (i < text.length && text[i] !== '\n') out[i++] = ' ';
      continue;
    }
    if (c === '\n') lineStart = true;
    else if (c !== ' ' && c !== '\t' && c !== '\r') lineStart = false;
    i++;
  }
  return out.join('');
}

/** 1-based line of an offset. */
export function lineOf(text: string, offset: number): number {
  let line = 1;
  for (let i = 0; i < offset && i < text.length; i++) if (text[i] === '\n') line++;
  return line;
}

/** Offset of the bracket that closes the one at `open` (`(` or `{`), or -1. */
export function matchingBracket(text: string, open: number): number {
  const opener = text[open];
  const closer = opener === '(' ? ')' : opener === '{' ? '}' : opener === '[' ? ']' : undefined;
  if (closer === undefined) return -1;
  let depth = 0;
  for (let i = open; i < text.length; i++) {
    if (text[i] === opener) depth++;
    else if (text[i] === closer && --depth === 0) return i;
  }
  return -1;
}

export interface FunctionDefinition {
  name: string;
  returnType: string;
  /** Parameter types as GLSL matches overloads: qualifiers out/inout kept, names and in/const/precision dropped. */
  parameterTypes: string[];
  /** `name(type, type)`: what identifies an overload. */
  signature: string;
  /** The declaration as written, for prototypes and messages: `float D_GGX(float NdotH, float NxH2, float alpha)`. */
  declaration: string;
  /** Offsets of the definition in the text: from the return type to the closing brace (exclusive end). */
  start: number;
  end: number;
  /** 1-based line of the name. */
  line: number;
  /** false where the definition sits inside #if/#ifdef (then it cannot be swapped out). */
  unconditional: boolean;
}

const DEFINITION_HEAD = /\b([A-Za-z_]\w*)\s+([A-Za-z_]\w*)\s*\(/g;
const KEYWORDS_NOT_TYPES = new Set(['return', 'else', 'if', 'for', 'while', 'do', 'switch', 'case', 'uniform', 'in', 'out', 'inout', 'const', 'struct']);
const DROPPED_QUALIFIERS = new Set(['in', 'const', 'highp', 'mediump', 'lowp', 'precise']);

/** Overload-relevant type of one parameter declaration (`in highp float x` -> `float`, `out vec3 c[2]` -> `out vec3[2]`). */
export function parameterType(declaration: string): string {
  const arrays = declaration.match(/\[[^\]]*\]/g)?.join('') ?? '';
  const words = declaration
    .replace(/\[[^\]]*\]/g, ' ')
    .trim()
    .split(/\s+/)
    .filter((w) => w && !DROPPED_QUALIFIERS.has(w));
  // The last word is the name when there are two or more (a prototype may omit names).
  const typeWords = words.length > 1 ? words.slice(0, -1) : words;
  return `${typeWords.join(' ')}${arrays}`;
}

function splitParameters(list: string): string[] {
  const trimmed = list.trim();
  if (trimmed === '' || trimmed === 'void') return [];
  return trimmed.split(',').map(parameterType);
}

/** Preprocessor #if depth at each line start (1-based line -> depth), from the raw text. */
function conditionalDepths(text: string): number[] {
  const depths = [0];
  let depth = 0;
  for (const line of text.split('\n')) {
    const directive = /^\s*#\s*(\w+)/.exec(line)?.[1];
    if (directive === 'if' || directive === 'ifdef' || directive === 'ifndef') {
      depths.push(depth);
      depth++;
    } else if (directive === 'endif') {
      depth--;
      depths.push(depth);
    } else depths.push(depth);
  }
  return depths;
}

/** Every function definition at the top level (brace depth 0) of a GLSL text, in order. */
export function functionDefinitions(text: string): FunctionDefinition[] {
  const code = blankCommentsAndDirectives(text);
  const depths = conditionalDepths(text);
  const found: FunctionDefinition[] = [];
  let braceDepth = 0;
  let scanned = 0;
  DEFINITION_HEAD.lastIndex = 0;
  for (let m = DEFINITION_HEAD.exec(code); m; m = DEFINITION_HEAD.exec(code)) {
    for (; scanned < m.index; scanned++) {
      if (code[scanned] === '{') braceDepth++;
      else if (code[scanned] === '}') braceDepth--;
    }
    const [, returnType, name] = m as unknown as [string, string, string];
    if (braceDepth !== 0 || KEYWORDS_NOT_TYPES.has(returnType)) continue;
    const open = m.index + m[0].length - 1;
    const close = matchingBracket(code, open);
    if (close < 0) continue;
    const after = /^\s*\{/.exec(code.slice(close + 1));
    if (!after) continue; // a prototype or a call
    const bodyOpen = close + after[0].length;
    const bodyClose = matchingBracket(code, bodyOpen);
    if (bodyClose < 0) continue;
    const parameterTypes = splitParameters(code.slice(open + 1, close));
    const line = lineOf(text, m.index + m[0].lastIndexOf(name));
    found.push({
      name,
      returnType,
      parameterTypes,
      signature: `${name}(${parameterTypes.join(', ')})`,
      declaration: code.slice(m.index, close + 1).replace(/\s+/g, ' '),
      start: m.index,
      end: bodyClose + 1,
      line,
      unconditional: (depths[line] ?? 0) === 0,
    });
    DEFINITION_HEAD.lastIndex = bodyClose + 1;
    scanned = m.index;
  }
  return found;
}

export interface Insertion {
  offset: number;
  text: string;
}

/**
 * Where to insert `guard` so that every for/while/do-while loop of the text also stops when
 * guard is false: `for (a; c; s)` -> `for (a; guard && (c); s)`, `for (;;)` -> `for (; guard;)`,
 * `while (c)` -> `while (guard && (c))` (do-while's trailing while is the same token). Only
 * text is inserted, never a newline, so every line keeps its number.
 */
export function loopGuardInsertions(text: string, guard: string, closeMark: string): Insertion[] {
  const code = blankCommentsAndDirectives(text);
  const out: Insertion[] = [];
  const loop = /\b(for|while)\s*\(/g;
  for (let m = loop.exec(code); m; m = loop.exec(code)) {
    const open = m.index + m[0].length - 1;
    const close = matchingBracket(code, open);
    if (close < 0) continue;
    if (m[1] === 'while') {
      out.push({ offset: open + 1, text: `${guard} && (` }, { offset: close, text: `)${closeMark}` });
      continue;
    }
    const semicolons: number[] = [];
    let depth = 0;
    for (let i = open + 1; i < close; i++) {
      const c = code[i];
      if (c === '(' || c === '[' || c === '{') depth++;
      else if (c === ')' || c === ']' || c === '}') depth--;
      else if (c === ';' && depth === 0) semicolons.push(i);
    }
    if (semicolons.length !== 2) continue; // malformed: the compiler says so at the reader's line
    const [first, second] = semicolons as [number, number];
    if (code.slice(first + 1, second).trim() === '') out.push({ offset: first + 1, text: ` ${guard}` });
    else out.push({ offset: first + 1, text: ` ${guard} && (` }, { offset: second, text: `)${closeMark}` });
  }
  return out;
}

/** The text with the insertions made (any order given). */
export function applyInsertions(text: string, insertions: readonly Insertion[]): string {
  const sorted = [...insertions].sort((a, b) => b.offset - a.offset);
  let out = text;
  for (const { offset, text: inserted } of sorted) out = out.slice(0, offset) + inserted + out.slice(offset);
  return out;
}
