import { defineConfig } from 'vite';

/**
 * The embeddable widget bundle: `npm run build:widgets` writes dist/widgets/: pbr-lab.js, the ES
 * module (three.js inside) that registers every <pbr-*> element, and the chunks it loads on
 * demand (the IBL engine and each environment, fetched only by a page with a <pbr-ibl>). An
 * author copies the folder and adds `<script type="module" src="pbr-lab.js"></script>` to their
 * page. The site's public/ files (the benchmark page) are not part of it.
 */
export default defineConfig({
  publicDir: false,
  build: {
    target: 'es2022',
    outDir: 'dist/widgets',
    emptyOutDir: true,
    lib: { entry: 'src/widgets/index.ts', formats: ['es'], fileName: () => 'pbr-lab.js' },
    chunkSizeWarningLimit: 1200,
  },
});
