import { execFileSync } from 'node:child_process';
import { writeFileSync } from 'node:fs';
import { defineConfig, type Plugin } from 'vite';

const OUT_DIR = 'dist/widgets';

/**
 * After the bundle: TypeScript declarations (tsconfig.widgets.json -> dist/widgets/types), an
 * entry `pbr-lab.d.ts` beside `pbr-lab.js`, and a package.json naming the folder `pbr-lab`, so
 * a TypeScript project that installs or maps the folder can `import { PbrMaterial } from 'pbr-lab'`.
 */
function declarations(): Plugin {
  return {
    name: 'pbr-lab-declarations',
    apply: 'build',
    closeBundle() {
      execFileSync(process.execPath, ['node_modules/typescript/bin/tsc', '-p', 'tsconfig.widgets.json'], { stdio: 'inherit' });
      writeFileSync(`${OUT_DIR}/pbr-lab.d.ts`, "export * from './types/widgets/index';\n");
      const pkg = {
        name: 'pbr-lab',
        type: 'module',
        sideEffects: true,
        exports: { '.': { types: './pbr-lab.d.ts', import: './pbr-lab.js' } },
        // The declarations name three.js's and Lit's types (both are bundled in pbr-lab.js).
        peerDependencies: { '@types/three': '>=0.187', '@lit/reactive-element': '^2.1' },
        peerDependenciesMeta: { '@types/three': { optional: true }, '@lit/reactive-element': { optional: true } },
      };
      writeFileSync(`${OUT_DIR}/package.json`, `${JSON.stringify(pkg, null, 2)}\n`);
    },
  };
}

/**
 * The embeddable widget bundle: `npm run build:widgets` writes dist/widgets/: pbr-lab.js, the ES
 * module (three.js inside) that registers every <pbr-*> element, and the chunks it loads on
 * demand (the IBL engine and each environment, fetched only by a page with a <pbr-ibl>), with
 * its type declarations. An author copies the folder and adds
 * `<script type="module" src="pbr-lab.js"></script>` to their page. The site's public/ files
 * (the benchmark page) are not part of it.
 */
export default defineConfig({
  publicDir: false,
  // Asset URLs (the environments' worker) relative to the module that names them, so the folder works wherever it is copied.
  base: './',
  // Lit's production build (its development build warns in the console).
  resolve: { conditions: ['module', 'browser', 'production'] },
  plugins: [declarations()],
  build: {
    target: 'es2022',
    outDir: OUT_DIR,
    emptyOutDir: true,
    lib: { entry: 'src/widgets/index.ts', formats: ['es'], fileName: () => 'pbr-lab.js' },
    chunkSizeWarningLimit: 1200,
  },
  // As the site's (vite.config.ts): the worker an ES module, each EXR its own chunk.
  worker: { format: 'es' },
});
