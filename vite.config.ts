import { defineConfig } from 'vite';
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

// lessons/*.md -> /lessons/<slug>.html in dev and build (src/site/plugin.ts).
export default defineConfig(({ command }) => ({
  // Built pages reference their assets relatively (../assets/...), so the site works from any path.
  base: command === 'build' ? './' : '/',
  plugins: [lessonsPlugin()],
  // Lit's production build in dev too: its development build warns in the console ("Lit is in
  // dev mode"), and every widget's console output is part of what the tests check.
  resolve: { conditions: ['module', 'browser', 'production'] },
  server: { host: '127.0.0.1' },
  cacheDir: port ? `node_modules/.vite/port-${port}` : 'node_modules/.vite',
  // Lesson pages are virtual HTML the dependency scanner cannot crawl: name their entries, so a
  // fresh cache optimises three.js at startup instead of mid-test (which reloads the page).
  optimizeDeps: {
    entries: ['index.html', 'src/site/*-page.ts', 'tests/**/*.html'],
    include: ['three'],
  },
  // three.js alone is ~600 kB minified; one shared chunk for every page is the point.
  build: { target: 'es2022', chunkSizeWarningLimit: 800 },
  // The environments' worker (src/gl/ibl/environment.worker.ts) as an ES module, so each EXR
  // stays a chunk of its own that the worker imports only when asked for it.
  worker: { format: 'es' },
}));
