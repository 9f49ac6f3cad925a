import { defineConfig } from '@playwright/test';
import { chromiumPath } from './tests/chromium-path.mjs';

// One port per concurrent run (PBR_PORT), so two suites on one machine never share a server.
const port = Number(process.env.PBR_PORT ?? 5173);

export default defineConfig({
  testDir: 'tests',
  testMatch: ['gpu/**/*.spec.ts', 'e2e/**/*.spec.ts'],
  fullyParallel: false,
  workers: 1,
  retries: 0,
  timeout: 60_000,
  expect: { timeout: 15_000 },
  reporter: process.env.CI ? [['list']] : [['list']],
  use: {
    baseURL: `http://127.0.0.1:${port}`,
    viewport: { width: 1200, height: 900 },
    deviceScaleFactor: 1,
    launchOptions: { executablePath: chromiumPath() },
  },
  webServer: {
    command: `npx vite --port ${port} --strictPort --host 127.0.0.1`,
    url: `http://127.0.0.1:${port}/`,
    reuseExistingServer: false,
    env: { PBR_NO_HMR: '1' },
    timeout: 120_000,
    // Vite 8 keeps a dev-server lock; SIGINT lets it release so back-to-back runs work.
    gracefulShutdown: { signal: 'SIGINT', timeout: 2000 },
  },
});
