/**
 * The built site for the tests that read or serve a production build (tests/e2e/offline.spec.ts,
 * tests/unit/budget.test.ts): one copy, built when it is older than any source. Not dist/: the
 * suite's other specs build dist/widgets there, and `npm run build` empties it.
 */
import { execFileSync } from 'node:child_process';
import { existsSync, readdirSync, statSync } from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

export const ROOT = fileURLToPath(new URL('../..', import.meta.url));
export const SITE = path.join(ROOT, 'node_modules/.cache/pbr-offline-site');

/** Newest modification time of the files under `p` (a file or a folder), in ms. */
function newest(p: string): number {
  if (!existsSync(p)) return 0;
  if (statSync(p).isFile()) return statSync(p).mtimeMs;
  return readdirSync(p, { recursive: true, withFileTypes: true })
    .filter((e) => e.isFile())
    .reduce((t, e) => Math.max(t, statSync(path.join(e.parentPath, e.name)).mtimeMs), 0);
}

/**
 * The environment of a production build whoever starts it: under Vitest NODE_ENV is "test", and
 * vite-plugin-pwa then writes its development service worker (unminified, another precache format).
 */
export const PRODUCTION_ENV: NodeJS.ProcessEnv = { ...process.env, NODE_ENV: 'production' };

/** Everything the site build reads. */
const SOURCES = ['src', 'shaders', 'lessons', 'public', 'index.html', 'embed.html', 'vite.config.ts', 'package-lock.json'];

/** Build the site into SITE unless the copy there is newer than every source (a build takes ~20 s here). */
export function buildSite(): void {
  const stamp = path.join(SITE, 'sw.js');
  if (existsSync(stamp) && statSync(stamp).mtimeMs > Math.max(...SOURCES.map((s) => newest(path.join(ROOT, s))))) return;
  execFileSync(process.execPath, [path.join(ROOT, 'node_modules/vite/bin/vite.js'), 'build', '--outDir', SITE, '--emptyOutDir', '--logLevel', 'warn'], {
    cwd: ROOT,
    stdio: 'inherit',
    env: PRODUCTION_ENV,
  });
}
