import { defineConfig } from 'vite';

/**
 * The embeddable widget bundle: `npm run build:widgets` writes dist/widgets/pbr-lab.js, one ES
 * module with three.js inside, that registers every <pbr-*> element. An author copies that file
 * and adds `<script type="module" src="pbr-lab.js"></script>` to their page.
 */
export default defineConfig({
  build: {
    target: 'es2022',
    outDir: 'dist/widgets',
    emptyOutDir: true,
    lib: { entry: 'src/widgets/index.ts', formats: ['es'], fileName: () => 'pbr-lab.js' },
    chunkSizeWarningLimit: 1200,
  },
});
