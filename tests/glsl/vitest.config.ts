import { fileURLToPath } from 'node:url';
import { defineConfig } from 'vitest/config';

// The glslangValidator check of every shader variant (npm run test:glsl), kept out of the unit
// suite so that it runs as its own step before the browser tests.
export default defineConfig({
  root: fileURLToPath(new URL('../..', import.meta.url)),
  test: {
    include: ['tests/glsl/**/*.test.ts'],
    environment: 'node',
    testTimeout: 120_000,
  },
});
