/**
 * The lesson pipeline as a Vite plugin: every lessons/NN-slug.md becomes a real HTML page at
 * /lessons/NN-slug.html, in dev (served per request, through Vite's HTML transforms, reloaded
 * when the lesson or a file it imports changes) and in build (one HTML entry per lesson, so
 * Vite bundles its scripts and styles). Math is typeset here, at build time; the browser gets
 * finished KaTeX HTML. The index page's `<!-- pbr:lessons -->` is replaced by the lesson list.
 *
 * Any lesson error (front matter, KaTeX, a missing code import) fails the build; in dev the page
 * answers 500 with the message, and the console shows it.
 */
import path from 'node:path';
import type { Plugin, ResolvedConfig, ViteDevServer } from 'vite';
import { listLessons, publishedLessons, renderLesson, type LessonMeta } from './lessons.ts';
import { escapeHtml } from '../format.ts';
import { renderLessonList } from './template.ts';
import { SITE_PAGES, type SitePage } from './pages.ts';

export interface LessonsPluginOptions {
  /** Lessons folder, relative to the Vite root. Default 'lessons'. */
  dir?: string;
}

const LIST_MARKER = '<!-- pbr:lessons -->';

export function lessonsPlugin(options: LessonsPluginOptions = {}): Plugin {
  const dirName = options.dir ?? 'lessons';
  let root = process.cwd();
  let lessonsDir = path.join(root, dirName);
  /** Files a dev page depends on -> reload when they change. */
  const watched = new Set<string>();

  const lessonFromId = (id: string): LessonMeta | undefined => {
    const abs = path.resolve(id.split('?')[0]!);
    if (path.dirname(abs) !== lessonsDir || !abs.endsWith('.html')) return undefined;
    const slug = path.basename(abs, '.html');
    return listLessons(lessonsDir, root).find((l) => l.slug === slug);
  };

  const sitePageFromId = (id: string): SitePage | undefined => {
    const abs = path.resolve(id.split('?')[0]!);
    return SITE_PAGES.find((p) => path.join(root, p.path) === abs);
  };

  const configureDev = (server: ViteDevServer) => {
    server.watcher.add(lessonsDir);
    // A lesson's own page reloads when it or a file it imports changes (Vite's client reloads
    // only the page whose path matches; it cannot target the index alone, so an edited title
    // shows in the index on the next manual reload); a lesson added or removed reloads all.
    const pageOf = (abs: string) => `/${dirName}/${path.basename(abs, '.md')}.html`;
    const reload = (file: string, structural: boolean) => {
      const abs = path.resolve(file);
      const isLesson = abs.startsWith(lessonsDir + path.sep) && abs.endsWith('.md');
      if (isLesson && structural) server.ws.send({ type: 'full-reload' });
      else if (isLesson) server.ws.send({ type: 'full-reload', path: pageOf(abs) });
      else if (watched.has(abs)) server.ws.send({ type: 'full-reload' });
    };
    server.watcher.on('change', (f) => reload(f, false));
    server.watcher.on('add', (f) => reload(f, true));
    server.watcher.on('unlink', (f) => reload(f, true));
    server.middlewares.use((req, res, next) => {
      const url = (req.url ?? '').split('?')[0]!;
      const site = SITE_PAGES.find((p) => `/${p.path}` === url);
      if (site) {
        void server.transformIndexHtml(url, site.render(), req.originalUrl).then((html) => {
          res.statusCode = 200;
          res.setHeader('Content-Type', 'text/html; charset=utf-8');
          res.end(html);
        }, next);
        return;
      }
      const m = /^\/lessons\/([^/]+)\.html$/.exec(url);
      if (!m) return next();
      void (async () => {
        try {
          const all = listLessons(lessonsDir, root);
          const meta = all.find((l) => l.slug === m[1]);
          if (!meta) return next();
          const page = renderLesson(meta, all, root);
          for (const dep of page.dependencies) {
            if (!watched.has(dep)) {
              watched.add(dep);
              server.watcher.add(dep);
            }
          }
          const html = await server.transformIndexHtml(url, page.html, req.originalUrl);
          res.statusCode = 200;
          res.setHeader('Content-Type', 'text/html; charset=utf-8');
          res.end(html);
        } catch (e) {
          const msg = e instanceof Error ? e.message : String(e);
          server.config.logger.error(`[pbr-lessons] ${msg}`);
          res.statusCode = 500;
          res.setHeader('Content-Type', 'text/html; charset=utf-8');
          res.end(
            `<!doctype html><html lang="en"><title>Lesson error</title><body><main><h1>Lesson error</h1><pre>${escapeHtml(msg)}</pre></main></body></html>`,
          );
        }
      })();
    });
  };

  return {
    name: 'pbr-lessons',
    enforce: 'pre',
    config(userConfig) {
      const r = path.resolve(userConfig.root ?? process.cwd());
      const dir = path.join(r, dirName);
      const input: Record<string, string> = { index: path.join(r, 'index.html') };
      // Drafts are served in dev (to write them) but never built: the site ships published lessons only.
      for (const l of publishedLessons(listLessons(dir, r))) input[`lessons/${l.slug}`] = path.join(dir, `${l.slug}.html`);
      for (const p of SITE_PAGES) input[p.path.replace(/\.html$/, '')] = path.join(r, p.path);
      return { build: { rolldownOptions: { input } } };
    },
    configResolved(config: ResolvedConfig) {
      root = config.root;
      lessonsDir = path.join(root, dirName);
    },
    configureServer: configureDev,
    resolveId(id) {
      const abs = id.startsWith(root) ? id : path.join(root, id);
      return lessonFromId(abs) || sitePageFromId(abs) ? abs : null;
    },
    load(id) {
      const site = sitePageFromId(id);
      if (site) return site.render();
      const meta = lessonFromId(id);
      if (!meta) return null;
      const page = renderLesson(meta, listLessons(lessonsDir, root), root);
      for (const dep of page.dependencies) this.addWatchFile(dep);
      return page.html;
    },
    transformIndexHtml: {
      order: 'pre',
      handler(html) {
        if (!html.includes(LIST_MARKER)) return html;
        return html.replace(LIST_MARKER, renderLessonList(publishedLessons(listLessons(lessonsDir, root))));
      },
    },
  };
}
