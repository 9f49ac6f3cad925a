import { fileURLToPath } from 'node:url';
import { defineConfig } from 'vite';

/**
 * The benchmark's dev server: the repository root, no HMR and no file watching, so a file saved
 * elsewhere in the tree (several people work in it at once) cannot reload the page in the middle
 * of a measurement. Its own cache directory per port, as the main config does.
 */
const port = process.env.PBR_PORT ?? '5185';

export default defineConfig({
  root: fileURLToPath(new URL('../..', import.meta.url)),
  server: { host: '127.0.0.1', hmr: false, watch: null },
  cacheDir: `node_modules/.vite/bench-${port}`,
  optimizeDeps: { entries: ['tests/bench/*.html'], include: ['three'] },
});
