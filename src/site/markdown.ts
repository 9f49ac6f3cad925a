/**
 * Lesson Markdown -> HTML, at build time (and per request in dev):
 * markdown-it with raw HTML (widget tags), KaTeX via @vscode/markdown-it-katex with `trust`
 * limited to \htmlData{term=...}, `::: try` and `::: answer Question` containers, and
 * `<<< path[#region]` code imports from real files. Every error is thrown with the lesson file
 * and line, so a bad lesson fails the build instead of shipping.
 */
import markdownIt, { type MarkdownIt, type StateBlock, type Token } from 'markdown-it';
import containerPlugin from 'markdown-it-container';
import katexPlugin from '@vscode/markdown-it-katex';
import katex, { type KatexOptions, type TrustContext } from 'katex';
import { LINKABLE_TERMS } from '../state/material.ts';
import { CodeImportError, readCodeImport } from './codeImport.ts';
import { escapeHtml } from '../format.ts';

export class LessonError extends Error {
  override name = 'LessonError';
}

/** Per-render context: which lesson is being rendered and which files it pulled in. */
export interface RenderEnv {
  [key: string | symbol]: unknown;
  /** Lesson path for messages, e.g. lessons/03-d.md. */
  file: string;
  /** Line of the body's first line in the file (front matter shifts it). */
  lineOffset: number;
  /** Absolute paths of imported code files (watched in dev, addWatchFile in build). */
  imports: string[];
}

const TERMS: readonly string[] = LINKABLE_TERMS;

/** markdown-it-container, typed against markdown-it 15's own types (its @types target the old ones). */
interface ContainerOptions {
  validate(params: string): boolean;
  render(tokens: Token[], idx: number, options: unknown, env: RenderEnv): string;
}
const container = containerPlugin as unknown as (md: MarkdownIt, name: string, opts: ContainerOptions) => void;
type KatexPlugin = (md: MarkdownIt, options: KatexOptions) => void;
/** The package is CommonJS with `exports.default`: under Node's ESM interop the default import is the module object. */
const katexMarkdown = ((katexPlugin as unknown as { default?: KatexPlugin }).default ?? katexPlugin) as unknown as KatexPlugin;

/**
 * KaTeX trust: only \htmlData, and only `term=<one of the linkable terms>`. Anything else is an
 * error (not a silent red "unsupported command"), so a typo in a lesson fails the build.
 */
function trustOnlyTermData(context: TrustContext): boolean {
  if (context.command !== '\\htmlData') {
    throw new LessonError(`${context.command} is not allowed in lessons; only \\htmlData{term=...} is`);
  }
  const attrs = (context as { attributes?: Record<string, string> }).attributes ?? {};
  const keys = Object.keys(attrs);
  const term = attrs['data-term'];
  if (keys.length !== 1 || term === undefined || !TERMS.includes(term)) {
    throw new LessonError(`\\htmlData{${keys.map((k) => `${k.slice(5)}=${attrs[k]}`).join(',')}}: expected term=one of ${TERMS.join(', ')}`);
  }
  return true;
}

/** Formula errors of one markdown instance (the KaTeX plugin logs and swallows them; we do not). */
const katexErrors = new WeakMap<MarkdownIt, string[]>();

/** katex with renderToString recording every error, so renderMarkdown can fail the page. */
function recordingKatex(errors: string[]): typeof katex {
  return {
    ...katex,
    renderToString(tex: string, options?: KatexOptions): string {
      try {
        return katex.renderToString(tex, options);
      } catch (e) {
        errors.push(`${e instanceof Error ? e.message : String(e)} in $${tex.trim()}$`);
        throw e;
      }
    },
  };
}

const KATEX_OPTIONS: KatexOptions = {
  // The markdown plugin catches KaTeX's exception and only logs it: recordingKatex keeps it.
  throwOnError: true,
  output: 'htmlAndMathml',
  trust: trustOnlyTermData,
  // \htmlData is an "HTML extension" that strict mode reports; everything else stays an error.
  strict: (code: string) => (code === 'htmlExtension' ? 'ignore' : 'error'),
};

function where(env: RenderEnv, line0: number): string {
  return `${env.file}:${line0 + 1 + env.lineOffset}`;
}

/** Block rule for a line `<<< path[#region]`. */
function codeImportRule(root: string) {
  return (state: StateBlock, startLine: number, _endLine: number, silent: boolean): boolean => {
    if (state.sCount[startLine]! - state.blkIndent >= 4) return false;
    const pos = state.bMarks[startLine]! + state.tShift[startLine]!;
    const max = state.eMarks[startLine]!;
    const line = state.src.slice(pos, max);
    if (!line.startsWith('<<<')) return false;
    if (silent) return true;
    const env = state.env as unknown as RenderEnv;
    const imp = readCodeImport(line.slice(3), root, where(env, startLine));
    env.imports.push(imp.absolute);
    const token = state.push('code_import', 'figure', 0);
    token.content = imp.code;
    token.info = imp.lang;
    token.meta = { file: imp.file, region: imp.region };
    token.map = [startLine, startLine + 1];
    token.block = true;
    state.line = startLine + 1;
    return true;
  };
}

function renderCodeImport(tokens: Token[], idx: number): string {
  const t = tokens[idx]!;
  const meta = t.meta as { file: string; region: string | null };
  const label = meta.region ? `${meta.file}, region ${meta.region}` : meta.file;
  const cls = t.info ? ` class="language-${t.info}"` : '';
  return (
    `<figure class="code-listing"><figcaption>From <code>${escapeHtml(meta.file)}</code>${
      meta.region ? ` (region <code>${escapeHtml(meta.region)}</code>)` : ''
    }</figcaption>` + `<pre tabindex="0" aria-label="Code from ${escapeHtml(label)}"><code${cls}>${escapeHtml(t.content)}\n</code></pre></figure>\n`
  );
}

function slugify(text: string): string {
  return text
    .toLowerCase()
    .replace(/<[^>]*>/g, '')
    .replace(/[^\p{L}\p{N}]+/gu, '-')
    .replace(/^-|-$/g, '');
}

/** ids on h2-h4 so sections can be linked. */
function headingIds(md: MarkdownIt): void {
  md.core.ruler.push('heading_ids', (state) => {
    const used = new Set<string>();
    const tokens = state.tokens;
    for (let i = 0; i < tokens.length; i++) {
      const t = tokens[i]!;
      if (t.type !== 'heading_open' || t.attrGet('id')) continue;
      const inline = tokens[i + 1];
      let id = slugify(inline?.content ?? '') || 'section';
      while (used.has(id)) id += '-';
      used.add(id);
      t.attrSet('id', id);
    }
  });
}

/**
 * A table in a box that scrolls sideways, so a wide table never widens the page on a phone. The box
 * is focusable and named, as a scrolling region must be for keyboard readers (WCAG 2.1.1).
 */
function scrollingTables(md: MarkdownIt): void {
  md.renderer.rules['table_open'] = () =>
    '<div class="table-scroll" tabindex="0" role="region" aria-label="Table (scrolls sideways on a narrow screen)"><table>\n';
  md.renderer.rules['table_close'] = () => '</table></div>\n';
}

function containers(md: MarkdownIt): void {
  md.use(container, 'try', {
    validate: (params: string) => /^try\s*$/.test(params.trim()),
    render: (tokens: Token[], idx: number) => (tokens[idx]!.nesting === 1 ? '<div class="callout try"><p class="callout-title">Try this</p>\n' : '</div>\n'),
  });
  md.use(container, 'answer', {
    validate: (params: string) => /^answer(\s|$)/.test(params.trim()),
    render: (tokens: Token[], idx: number, _opts: unknown, env: RenderEnv) => {
      const t = tokens[idx]!;
      if (t.nesting !== 1) return '</div></details>\n';
      const question = t.info.trim().replace(/^answer\s*/, '');
      if (!question) throw new LessonError(`${where(env, t.map?.[0] ?? 0)}: "::: answer" needs the question on the same line`);
      return `<details class="answer"><summary>${md.renderInline(question, env)}</summary><div class="answer-body">\n`;
    },
  });
}

export function createMarkdown(repoRoot: string): MarkdownIt {
  const md = markdownIt({ html: true, linkify: false, typographer: true });
  const errors: string[] = [];
  katexErrors.set(md, errors);
  md.use(katexMarkdown, { ...KATEX_OPTIONS, katex: recordingKatex(errors) } as KatexOptions);
  md.block.ruler.before('fence', 'code_import', codeImportRule(repoRoot), { alt: ['paragraph'] });
  md.renderer.rules['code_import'] = renderCodeImport;
  containers(md);
  scrollingTables(md);
  headingIds(md);
  return md;
}

/** A `<p>` holding nothing but one widget tag is unwrapped, so the widget lays out as a block. */
function unwrapWidgets(html: string): string {
  return html.replace(/<p>\s*(<(pbr-[a-z-]+)\b[^>]*>[\s\S]*?<\/\2>)\s*<\/p>/g, '$1');
}

/** Lines of `:::` that no container claimed (an unknown container name, a missing close). */
function checkLeftoverContainers(html: string, env: RenderEnv): void {
  const m = /<p>:::([^<\n]*)/.exec(html);
  if (m) throw new LessonError(`${env.file}: unknown or unclosed container ":::${m[1]}" (use "::: try" or "::: answer Question")`);
}

export function renderMarkdown(md: MarkdownIt, body: string, env: RenderEnv): string {
  let html: string;
  const errors = katexErrors.get(md) ?? [];
  errors.length = 0;
  try {
    html = md.render(body, env);
  } catch (e) {
    if (e instanceof CodeImportError || e instanceof LessonError) throw e;
    const msg = e instanceof Error ? e.message : String(e);
    throw new LessonError(`${env.file}: ${msg}`);
  }
  if (errors.length) throw new LessonError(`${env.file}: ${errors.join('; ')}`);
  checkLeftoverContainers(html, env);
  return unwrapWidgets(html);
}
