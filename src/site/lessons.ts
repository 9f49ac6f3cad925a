/**
 * The lesson collection: lessons/NN-slug.md files with YAML front matter (title, order, summary,
 * optional draft), read with gray-matter, validated, ordered, and rendered into pages with
 * previous/next links. Node-side only (the Vite plugin calls it).
 */
import { readdirSync, readFileSync } from 'node:fs';
import path from 'node:path';
import matter from 'gray-matter';
import { LessonError, createMarkdown, renderMarkdown, type RenderEnv } from './markdown.ts';
import { renderLessonPage, type NavLink } from './template.ts';

export { lessonUrl } from './template.ts';

export interface LessonMeta {
  /** File name without .md: `03-microfacets`. */
  slug: string;
  /** Path from the repository root, for messages. */
  file: string;
  absolute: string;
  title: string;
  order: number;
  summary: string;
  /** Drafts are built but not listed in the index or in previous/next. */
  draft: boolean;
}

export interface RenderedLesson {
  meta: LessonMeta;
  html: string;
  /** Files the page depends on (the lesson and its code imports), to watch. */
  dependencies: string[];
}

const FILE_NAME = /^(\d{2})-[a-z0-9]+(?:-[a-z0-9]+)*\.md$/;

function readMeta(absolute: string, repoRoot: string): LessonMeta {
  const file = path.relative(repoRoot, absolute).split(path.sep).join('/');
  const name = path.basename(absolute);
  if (!FILE_NAME.test(name)) throw new LessonError(`${file}: lesson files are named NN-slug.md (two digits, lower-case words)`);
  const { data } = matter(readFileSync(absolute, 'utf8'));
  const need = (key: string, ok: boolean, what: string) => {
    if (!ok) throw new LessonError(`${file}: front matter "${key}" must be ${what} (got ${JSON.stringify(data[key])})`);
  };
  need('title', typeof data.title === 'string' && data.title.trim() !== '', 'a non-empty string');
  need('order', typeof data.order === 'number' && Number.isFinite(data.order), 'a number');
  need('summary', typeof data.summary === 'string' && data.summary.trim() !== '', 'one sentence');
  need('draft', data.draft === undefined || typeof data.draft === 'boolean', 'true or false');
  return {
    slug: name.slice(0, -3),
    file,
    absolute,
    title: String(data.title).trim(),
    order: data.order as number,
    summary: String(data.summary).trim(),
    draft: data.draft === true,
  };
}

/** Every lesson (drafts included), ordered by `order`; duplicate orders are an error. */
export function listLessons(lessonsDir: string, repoRoot: string): LessonMeta[] {
  let names: string[];
  try {
    names = readdirSync(lessonsDir).filter((n) => n.endsWith('.md'));
  } catch {
    return [];
  }
  const all = names.map((n) => readMeta(path.join(lessonsDir, n), repoRoot)).sort((a, b) => a.order - b.order || a.slug.localeCompare(b.slug));
  const seen = new Map<number, string>();
  for (const l of all) {
    if (l.draft) continue;
    const other = seen.get(l.order);
    if (other) throw new LessonError(`${l.file}: order ${l.order} is already taken by ${other}`);
    seen.set(l.order, l.file);
  }
  return all;
}

/** Lessons a reader sees: not drafts, in order. */
export function publishedLessons(all: readonly LessonMeta[]): LessonMeta[] {
  return all.filter((l) => !l.draft);
}

export function renderLesson(meta: LessonMeta, all: readonly LessonMeta[], repoRoot: string): RenderedLesson {
  const source = readFileSync(meta.absolute, 'utf8');
  const parsed = matter(source);
  // Lines before the body (front matter), so messages name the line in the file.
  const bodyStart = source.length - parsed.content.length;
  const lineOffset = source.slice(0, Math.max(0, bodyStart)).split('\n').length - 1;
  const env: RenderEnv = { file: meta.file, lineOffset, imports: [] };
  const body = renderMarkdown(createMarkdown(repoRoot), parsed.content, env);
  const published = publishedLessons(all);
  const index = published.findIndex((l) => l.slug === meta.slug);
  const link = (l: LessonMeta | undefined): NavLink | null => (l ? { href: `${l.slug}.html`, title: l.title } : null);
  const html = renderLessonPage({
    title: meta.title,
    summary: meta.summary,
    body,
    position: index >= 0 ? { index: index + 1, count: published.length } : null,
    prev: index > 0 ? link(published[index - 1]) : null,
    next: index >= 0 ? link(published[index + 1]) : null,
  });
  return { meta, html, dependencies: [meta.absolute, ...env.imports] };
}
