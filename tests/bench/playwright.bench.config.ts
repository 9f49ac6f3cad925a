import { defineConfig } from '@playwright/test';
import { chromiumPath } from '../chromium-path.mjs';

// The benchmark (npm run bench): its own config, so `npm test` never runs it. One port per
// concurrent run (PBR_PORT), as in the main config.
const port = Number(process.env.PBR_PORT ?? 5185);

export default defineConfig({
  testDir: '.',
  testMatch: ['**/*.bench.spec.ts'],
  fullyParallel: false,
  workers: 1,
  retries: 0,
  // Minutes of SwiftShader work: every strategy, sample count and LUT size, and the sphere runs.
  timeout: 40 * 60_000,
  reporter: [['list']],
  use: {
    baseURL: `http://127.0.0.1:${port}`,
    launchOptions: { executablePath: chromiumPath() },
  },
  webServer: {
    // No HMR, no watcher (tests/bench/vite.bench.config.ts): nothing may reload the page mid-run.
    command: `npx vite --config tests/bench/vite.bench.config.ts --port ${port} --strictPort`,
    cwd: '../..',
    url: `http://127.0.0.1:${port}/tests/bench/ibl-bench.html`,
    reuseExistingServer: false,
    timeout: 120_000,
    gracefulShutdown: { signal: 'SIGINT', timeout: 2000 },
  },
});
