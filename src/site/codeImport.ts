/**
 * `<<< path[#region]` code imports: a lesson shows code from a real repository file, never a
 * pasted copy, so the listing cannot drift from the code. A region is the text between
 * `// #region name` and `// #endregion name` (the VS Code / VitePress convention; `#` comments
 * and `<!-- -->` work too). A missing file or region is an error: the build fails loudly.
 */
import { existsSync, readFileSync, statSync } from 'node:fs';
import path from 'node:path';

export class CodeImportError extends Error {
  override name = 'CodeImportError';
}

export interface CodeImport {
  /** Path from the repository root, as written. */
  file: string;
  region: string | null;
  /** Absolute path read. */
  absolute: string;
  /** The listing (dedented, without the region markers). */
  code: string;
  /** Language name for the fence, from the extension. */
  lang: string;
}

const LANG_BY_EXT: Readonly<Record<string, string>> = {
  '.glsl': 'glsl',
  '.vert': 'glsl',
  '.frag': 'glsl',
  '.ts': 'ts',
  '.js': 'js',
  '.mjs': 'js',
  '.css': 'css',
  '.html': 'html',
  '.json': 'json',
  '.md': 'md',
};

/** Parse the argument of `<<<`: `shaders/brdf/D_GGX.glsl#D_GGX` -> file and region. */
export function parseImportSpec(spec: string): { file: string; region: string | null } {
  const s = spec.trim();
  const hash = s.indexOf('#');
  if (hash < 0) return { file: s, region: null };
  return { file: s.slice(0, hash), region: s.slice(hash + 1) || null };
}

const MARKER = (kind: 'region' | 'endregion') => new RegExp(String.raw`^\s*(?://|#|<!--|/\*)\s*#${kind}\b\s*([\w.-]*)`);
const START = MARKER('region');
const END = MARKER('endregion');

/** Lines strictly between the region markers named `region` (markers of other regions dropped). */
export function extractRegion(text: string, region: string, where: string): string {
  const lines = text.split(/\r?\n/);
  const start = lines.findIndex((l) => START.exec(l)?.[1] === region);
  if (start < 0) throw new CodeImportError(`${where}: no "// #region ${region}" in the file`);
  let end = -1;
  for (let i = start + 1; i < lines.length; i++) {
    const m = END.exec(lines[i]!);
    if (m && (m[1] === region || m[1] === '')) {
      end = i;
      break;
    }
  }
  if (end < 0) throw new CodeImportError(`${where}: region "${region}" has no "// #endregion ${region}"`);
  const body = lines.slice(start + 1, end).filter((l) => !START.test(l) && !END.test(l));
  return dedent(body).join('\n');
}

function dedent(lines: string[]): string[] {
  const indents = lines.filter((l) => l.trim()).map((l) => /^\s*/.exec(l)![0].length);
  const cut = indents.length ? Math.min(...indents) : 0;
  return lines.map((l) => l.slice(cut));
}

/** Whole file without region markers, trailing blank lines trimmed. */
function wholeFile(text: string): string {
  const lines = text.split(/\r?\n/).filter((l) => !START.test(l) && !END.test(l));
  while (lines.length && !lines[lines.length - 1]!.trim()) lines.pop();
  return lines.join('\n');
}

/**
 * Resolve and read an import. `where` names the lesson line for error messages
 * (`lessons/03-d.md:41`). Paths must stay inside the repository.
 */
export function readCodeImport(spec: string, repoRoot: string, where: string): CodeImport {
  const { file, region } = parseImportSpec(spec);
  if (!file) throw new CodeImportError(`${where}: "<<<" needs a path, e.g. <<< shaders/brdf/D_GGX.glsl#D_GGX`);
  const root = path.resolve(repoRoot);
  const absolute = path.resolve(root, file.replace(/^\/+/, ''));
  if (absolute !== root && !absolute.startsWith(root + path.sep)) {
    throw new CodeImportError(`${where}: ${file} is outside the repository`);
  }
  if (!existsSync(absolute) || !statSync(absolute).isFile()) {
    throw new CodeImportError(`${where}: imported file ${file} does not exist`);
  }
  const text = readFileSync(absolute, 'utf8');
  const code = region ? extractRegion(text, region, `${where}: ${file}`) : wholeFile(text);
  const lang = LANG_BY_EXT[path.extname(absolute)] ?? '';
  return { file, region, absolute, code, lang };
}
