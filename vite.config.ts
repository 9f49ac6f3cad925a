import { existsSync, readdirSync, readFileSync } from 'node:fs';
import { defineConfig, type Plugin } from 'vite';
import { VitePWA } from 'vite-plugin-pwa';
import { earlyModeScript } from './src/state/pageMode.ts';
import { lessonsPlugin } from './src/site/plugin.ts';

/**
 * The dev-server port of this run: PBR_PORT (what the Playwright config passes) or --port.
 * Several engineers run servers of this project at once; Vite 8 refuses a second dev server
 * that shares a cache directory (its command lock), so each port gets its own cache directory.
 */
function runPort(): string | undefined {
  if (process.env.PBR_PORT) return process.env.PBR_PORT;
  const i = process.argv.indexOf('--port');
  return i >= 0 ? process.argv[i + 1] : undefined;
}
const port = runPort();

/**
 * What the service worker precaches (dist/ relative): every page, script, stylesheet and data
 * file the site can ask for, so a lesson reloads with no network after one visit. The
 * environments are `assets/<name>-<hash>.exr` (exrFiles); `bin` the shipped tables; `hdr` and
 * `wasm` are listed for any environment or decoder shipped as a file. KaTeX's
 * fonts: only woff2, the format every browser with service workers loads first; its woff and ttf
 * fallbacks (1.2 MB) stay on the server. tests/e2e/offline.spec.ts holds the precache list equal
 * to these files of dist/.
 */
const PRECACHE_GLOBS = ['**/*.{html,js,css,json,woff2,svg,png,webp,exr,bin,hdr,wasm}'];
/** Above Workbox's 2 MiB default (files over it are skipped with only a warning), for any large chunk or map to come. */
const PRECACHE_MAX_BYTES = 8 * 1024 * 1024;

/** The service worker (dist/sw.js), registered by src/site/offline.ts in the built site only. */
function offlinePlugin(): Plugin[] {
  return VitePWA({
    // Registered by src/site/offline.ts (relative to the module, so any sub-path works), and no web
    // app manifest: the point is offline reading, not an installable app.
    injectRegister: false,
    manifest: false,
    registerType: 'autoUpdate',
    showMaximumFileSizeToCacheInBytesWarning: true,
    workbox: {
      globPatterns: PRECACHE_GLOBS,
      // public/screenshots/ holds the README's pictures of the site, not part of a lesson.
      globIgnores: ['screenshots/**'],
      maximumFileSizeToCacheInBytes: PRECACHE_MAX_BYTES,
      // Updating: each build writes a new sw.js (its precache list carries every file's revision);
      // the browser compares it on the next visit, installs it, and skipWaiting + clientsClaim make it
      // take over at once; the new precache replaces the old one (entries no longer listed are
      // deleted at activation, older Workbox caches by cleanupOutdatedCaches). The open page is
      // not reloaded: the next page load shows the new build.
      skipWaiting: true,
      clientsClaim: true,
      cleanupOutdatedCaches: true,
      // A multi-page site: an unknown URL is a 404 from the server, not the index page.
      navigateFallback: null,
      // `?projector` and other switches in a page's query still find the precached page.
      ignoreURLParametersMatching: [/.*/],
    },
  });
}

/** The widget folders (src/widgets/<noun>/element.ts defines <pbr-noun>), as src/widgets/on-demand.ts finds them. */
function widgetModules(): Map<string, string> {
  const folders = readdirSync('src/widgets', { withFileTypes: true }).filter((e) => e.isDirectory() && e.name !== 'base');
  return new Map(folders.filter((e) => existsSync(`src/widgets/${e.name}/element.ts`)).map((e) => [`pbr-${e.name}`, `/src/widgets/${e.name}/element.ts`]));
}

/**
 * Only the code a page uses: each page's HTML gets a module script for each widget tag it has
 * (before its own scripts, so they are defined when the page's entry runs), and no other widget's.
 * The build then gives each page the chunks of its widgets alone (a page of SVG plots has no
 * three.js), and the browser's load event waits for them, as it did for the one eager bundle.
 * Widgets added later (the embed page makes its widget from the link) are loaded by
 * src/widgets/on-demand.ts.
 */
export function widgetsOfPage(): Plugin {
  return {
    name: 'pbr-widgets-of-page',
    transformIndexHtml: {
      order: 'pre',
      handler(html) {
        const modules = widgetModules();
        const used = [...new Set([...html.matchAll(/<(pbr-[a-z0-9-]+)[\s>]/g)].map((m) => m[1]!))].filter((t) => modules.has(t));
        return used.map((tag) => ({ tag: 'script', attrs: { type: 'module', src: modules.get(tag)! }, injectTo: 'head-prepend' as const }));
      },
    },
  };
}

/**
 * Projector mode before the first paint: every page with the projector toggle gets, first in its
 * head, the classic script that sets the mode (src/state/pageMode.ts earlyModeScript); its module
 * scripts come too late on a slow connection.
 */
export function projectorEarly(): Plugin {
  return {
    name: 'pbr-projector-early',
    transformIndexHtml: {
      order: 'pre',
      handler(html) {
        if (!html.includes('class="projector-toggle"')) return [];
        return [{ tag: 'script', children: earlyModeScript(), injectTo: 'head-prepend' as const }];
      },
    },
  };
}

/** An @pmndrs/assets environment module: `export default 'data:application/exr;base64,...'`. */
const EXR_MODULE = /[\\/]@pmndrs[\\/]assets[\\/]hdri[\\/]([\w-]+)\.exr\.js$/;

/**
 * The environment maps as binary files of the build (assets/<name>-<hash>.exr, fetched by the
 * environments' worker), not base64 inside JavaScript chunks (a third larger, and parsed as
 * script): each @pmndrs/assets module becomes one that exports the file's URL.
 */
export function exrFiles(): Plugin {
  return {
    name: 'pbr-exr-files',
    apply: 'build',
    enforce: 'pre',
    load(id) {
      const name = EXR_MODULE.exec(id)?.[1];
      if (!name) return null;
      const base64 = /;base64,([A-Za-z0-9+/=]+)/.exec(readFileSync(id, 'utf8'))?.[1];
      if (!base64) throw new Error(`${id}: expected a base64 data URL`);
      const ref = this.emitFile({ type: 'asset', name: `${name}.exr`, source: Buffer.from(base64, 'base64') });
      return `export default import.meta.ROLLUP_FILE_URL_${ref};`;
    },
  };
}

/**
 * A note at the top of dist/ for the teacher who copies the folder: the pages are ES modules and
 * a service worker, which browsers refuse from file://, so it must be served (any static server).
 */
function openingNote(): Plugin {
  return {
    name: 'pbr-offline-note',
    apply: 'build',
    generateBundle() {
      this.emitFile({
        type: 'asset',
        fileName: 'HOW-TO-OPEN.txt',
        source: [
          'PBR Lab, the whole site in one folder.',
          '',
          'Copy this folder anywhere (a USB stick, a course server, an LMS that serves files) and open',
          'index.html through a web server, at any path. Double-clicking index.html (file://) does not',
          'work: browsers do not run module scripts or service workers from files. Any static server will do:',
          '',
          '  python3 -m http.server 8000        (then open http://localhost:8000/)',
          '  npx serve .',
          '',
          'After one visit the browser keeps every lesson, the widgets and the environment maps,',
          'and the site works without a network.',
          '',
        ].join('\n'),
      });
    },
  };
}

/**
 * three.js from its source modules (three/src/Three.js, one module per class) instead of its
 * build (three.core.js, one module of every class): a chunk then holds the classes its own code
 * uses, so the material widget's chunk has no PMREM, loaders or helpers, which only <pbr-ibl> and
 * the 3D lobe fetch. The types are @types/three's either way.
 */
export const THREE_BY_MODULE = [{ find: /^three$/, replacement: 'three/src/Three.js' }];

// lessons/*.md -> /lessons/<slug>.html in dev and build (src/site/plugin.ts).
export default defineConfig(({ command }) => ({
  // Built pages reference their assets relatively (../assets/...), so the site works from any path.
  base: command === 'build' ? './' : '/',
  plugins: [lessonsPlugin(), projectorEarly(), widgetsOfPage(), exrFiles(), ...offlinePlugin(), openingNote()],
  // Lit's production build in dev too: its development build warns in the console ("Lit is in
  // dev mode"), and every widget's console output is part of what the tests check.
  resolve: { conditions: ['module', 'browser', 'production'], alias: THREE_BY_MODULE },
  // Under test (PBR_NO_HMR, set by playwright.config.ts) no hot reload: a file saved while a
  // suite runs must not reload the page a test is reading.
  server: { host: '127.0.0.1', hmr: process.env.PBR_NO_HMR ? false : undefined },
  cacheDir: port ? `node_modules/.vite/port-${port}` : 'node_modules/.vite',
  // Lesson pages are virtual HTML the dependency scanner cannot crawl: name their entries, so a
  // fresh cache optimises three.js at startup instead of mid-test (which reloads the page).
  optimizeDeps: {
    entries: ['index.html', 'src/site/*-page.ts', 'tests/**/*.html'],
    include: ['three'],
  },
  // The manifest (dist/.vite/manifest.json: each chunk, its imports and dynamic imports) is what
  // tests/unit/budget.test.ts reads to add up the JavaScript each page loads.
  build: { target: 'es2022', manifest: true },
  // The environments' worker (src/gl/ibl/environment.worker.ts) as an ES module; it fetches each
  // EXR, a file of its own (exrFiles), only when asked for it.
  worker: { format: 'es', plugins: () => [exrFiles()] },
}));
