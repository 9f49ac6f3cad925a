/**
 * A lesson page of plots alone, built as the site builds its pages (the site's widget scripts per
 * page, three.js by module, the lesson entry): tests/unit/budget.test.ts holds it to its budget.
 * No lesson is plots alone yet, so this page stands for one.
 */
import { fileURLToPath } from 'node:url';
import { defineConfig } from 'vite';
import { THREE_BY_MODULE, widgetsOfPage } from '../../../vite.config';

export const PLOTS_OUT = fileURLToPath(new URL('../../../node_modules/.cache/pbr-budget-plots', import.meta.url));

export default defineConfig({
  root: fileURLToPath(new URL('../../..', import.meta.url)),
  base: './',
  publicDir: false,
  logLevel: 'warn',
  plugins: [widgetsOfPage()],
  resolve: { conditions: ['module', 'browser', 'production'], alias: THREE_BY_MODULE },
  build: { target: 'es2022', outDir: PLOTS_OUT, emptyOutDir: true, manifest: true, rolldownOptions: { input: 'tests/unit/budget/plots-page.html' } },
});
