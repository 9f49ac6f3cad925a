/**
 * Page chrome: the HTML around a lesson body, and the lesson list of the index. Links are
 * relative, so the built site works under any base path.
 */
import type { LessonMeta } from './lessons.ts';
import { escapeHtml } from '../format.ts';

export interface NavLink {
  href: string;
  title: string;
}

export interface LessonPage {
  title: string;
  summary: string;
  /** Rendered Markdown. */
  body: string;
  /** 1-based place among published lessons; null for drafts. */
  position: { index: number; count: number } | null;
  prev: NavLink | null;
  next: NavLink | null;
}

/** The header's projector-mode switch (wired by src/site/projector.ts; also in index.html). */
export const PROJECTOR_TOGGLE = '<button type="button" class="projector-toggle" aria-pressed="false">Projector mode</button>';

/** A lesson's page, relative to the site root (the index page). */
export function lessonUrl(slug: string): string {
  return `lessons/${slug}.html`;
}

function navLink(kind: 'prev' | 'next', link: NavLink | null): string {
  if (!link) return `<span class="nav-${kind} nav-empty"></span>`;
  const label = kind === 'prev' ? 'Previous lesson' : 'Next lesson';
  const arrow = kind === 'prev' ? '← ' : '';
  const after = kind === 'next' ? ' →' : '';
  return (
    `<a class="nav-${kind}" href="${escapeHtml(link.href)}" rel="${kind}"><span class="nav-label">${label}</span>` +
    `<span class="nav-title">${arrow}${escapeHtml(link.title)}${after}</span></a>`
  );
}

/**
 * The <head> every generated page shares, opening <body>: its title (" · PBR Lab" added),
 * description, module script and body class, escaped here.
 */
export function pageHead(p: { title: string; description: string; script: string; bodyClass: string }): string {
  return `<!doctype html>
<html lang="en">
<head>
<meta charset="utf-8">
<meta name="viewport" content="width=device-width, initial-scale=1">
<link rel="icon" href="data:,">
<title>${escapeHtml(p.title)}</title>
<meta name="description" content="${escapeHtml(p.description)}">
<script type="module" src="${escapeHtml(p.script)}"></script>
</head>
<body class="${escapeHtml(p.bodyClass)}">`;
}

export function renderLessonPage(p: LessonPage): string {
  const where = p.position ? `Lesson ${p.position.index} of ${p.position.count}` : 'Draft (not listed)';
  return `${pageHead({ title: `${p.title} · PBR Lab`, description: p.summary, script: '/src/site/lesson-page.ts', bodyClass: 'lesson-page' })}
<a class="skip-link" href="#main">Skip to the lesson</a>
<header class="site-header">
<a class="site-name" href="../index.html">PBR Lab</a>
<span class="site-where">${where}</span>
${PROJECTOR_TOGGLE}
</header>
<main id="main">
<article class="lesson">
<h1>${escapeHtml(p.title)}</h1>
<p class="lesson-summary">${escapeHtml(p.summary)}</p>
${p.body}
</article>
</main>
<nav class="lesson-nav" aria-label="Previous and next lesson">
${navLink('prev', p.prev)}
<a class="nav-index" href="../index.html">All lessons</a>
${navLink('next', p.next)}
</nav>
<footer class="site-footer"><p>PBR Lab: every number on this page comes from the reference BRDF in <code>src/brdf</code> or from the shaders tested against it.</p></footer>
</body>
</html>
`;
}

/** The ordered list of lessons for the index page. */
export function renderLessonList(lessons: readonly LessonMeta[]): string {
  if (!lessons.length) return '<p class="lesson-list-empty">No lessons yet.</p>';
  const items = lessons.map((l) => `<li><a href="${escapeHtml(lessonUrl(l.slug))}">${escapeHtml(l.title)}</a><p>${escapeHtml(l.summary)}</p></li>`);
  return `<ol class="lesson-list">\n${items.join('\n')}\n</ol>`;
}
