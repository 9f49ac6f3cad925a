import { defineConfig } from 'vitest/config';

// Unit tests only: the Playwright specs (tests/gpu, tests/e2e: *.spec.ts) must not be collected here.
export default defineConfig({
  test: {
    include: ['tests/unit/**/*.test.ts'],
    environment: 'node',
    // Quadrature-heavy physics tests take seconds on 2 shared cores; a hang still fails.
    testTimeout: 120_000,
  },
});
