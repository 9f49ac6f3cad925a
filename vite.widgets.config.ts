import { execFileSync } from 'node:child_process';
import { copyFileSync, mkdirSync, readdirSync, readFileSync, writeFileSync } from 'node:fs';
import path from 'node:path';
import { defineConfig, type Plugin } from 'vite';

const OUT_DIR = 'dist/widgets';
/** The analyzer's CLI (`cem analyze`). */
const CEM = 'node_modules/@custom-elements-manifest/analyzer/cem.js';

/** The root package.json's version and description, which the widget package carries. */
function rootPackage(): { version: string; description: string } {
  return JSON.parse(readFileSync('package.json', 'utf8')) as { version: string; description: string };
}

/**
 * The folder's package.json: dist/widgets is the package (`npm run pack:widgets` packs it), so
 * it has no dependencies (three.js and Lit are inside pbr-lab.js) and a fresh project installs
 * its tarball offline. Its declarations carry Lit's (vendorLitTypes) and name three.js's, an
 * optional peer for projects that type-check libraries (`skipLibCheck: false`).
 */
function widgetPackageJson(root: { version: string; description: string }): Record<string, unknown> {
  return {
    name: 'pbr-lab',
    version: root.version,
    description: root.description,
    type: 'module',
    sideEffects: true,
    module: './pbr-lab.js',
    types: './pbr-lab.d.ts',
    exports: {
      '.': { types: './pbr-lab.d.ts', import: './pbr-lab.js' },
      './custom-elements.json': './custom-elements.json',
      './package.json': './package.json',
    },
    customElements: 'custom-elements.json',
    files: ['*.js', 'pbr-lab.d.ts', 'types/', 'assets/', 'custom-elements.json'],
    peerDependencies: { '@types/three': '>=0.187' },
    peerDependenciesMeta: { '@types/three': { optional: true } },
  };
}

/** Lit's declarations that the package's own declarations name (ReactiveElement, its controllers, CSSResult). */
const LIT_TYPES = {
  from: 'node_modules/@lit/reactive-element',
  files: ['development/reactive-element.d.ts', 'development/css-tag.d.ts', 'development/reactive-controller.d.ts', 'LICENSE'],
};
const LIT_VENDOR = `${OUT_DIR}/types/vendor/lit-reactive-element`;

/**
 * Make the declarations stand alone for Lit: the widget classes extend Lit's ReactiveElement,
 * and a project that has not installed Lit (it need not: Lit is inside pbr-lab.js) would see
 * them as classes without HTMLElement's members (no addEventListener). So the package carries
 * Lit's declarations (the version bundled, with its licence) and its .d.ts files import them by
 * relative path. three.js's types stay an optional peer: the API names them only in a few
 * internal signatures, which are `any` without them under skipLibCheck.
 */
function vendorLitTypes(): void {
  mkdirSync(LIT_VENDOR, { recursive: true });
  for (const f of LIT_TYPES.files) copyFileSync(`${LIT_TYPES.from}/${f}`, `${LIT_VENDOR}/${path.basename(f)}`);
  const declarations = readdirSync(`${OUT_DIR}/types`, { recursive: true, withFileTypes: true })
    .filter((e) => e.isFile() && e.name.endsWith('.d.ts') && !path.join(e.parentPath, e.name).startsWith(LIT_VENDOR))
    .map((e) => path.join(e.parentPath, e.name));
  for (const file of declarations) {
    const text = readFileSync(file, 'utf8');
    let rel = path.relative(path.dirname(file), LIT_VENDOR).split(path.sep).join('/');
    if (!rel.startsWith('.')) rel = `./${rel}`;
    const rewritten = text.replace(/(['"])@lit\/reactive-element\1/g, `$1${rel}/reactive-element.js$1`);
    if (rewritten !== text) writeFileSync(file, rewritten);
  }
}

/**
 * After the bundle: TypeScript declarations (tsconfig.widgets.json -> dist/widgets/types), an
 * entry `pbr-lab.d.ts` beside `pbr-lab.js`, the custom-elements.json manifest
 * (custom-elements-manifest.config.mjs, through the analyzer's CLI), and the package.json that
 * makes the folder the `pbr-lab` package, so a project that installs it (or maps the folder)
 * can `import 'pbr-lab'` and `import { PbrMaterial } from 'pbr-lab'`.
 */
function declarations(): Plugin {
  return {
    name: 'pbr-lab-declarations',
    apply: 'build',
    closeBundle() {
      execFileSync(process.execPath, ['node_modules/typescript/bin/tsc', '-p', 'tsconfig.widgets.json'], { stdio: 'inherit' });
      vendorLitTypes();
      writeFileSync(`${OUT_DIR}/pbr-lab.d.ts`, "export * from './types/widgets/index';\n");
      execFileSync(process.execPath, [CEM, 'analyze', '--quiet', '--config', 'custom-elements-manifest.config.mjs'], { stdio: 'inherit' });
      writeFileSync(`${OUT_DIR}/package.json`, `${JSON.stringify(widgetPackageJson(rootPackage()), null, 2)}\n`);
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
  // The worker an ES module, as the site's (vite.config.ts), but one file with every EXR inside:
  // an app that bundles the package (Vite, for one) copies the worker as an asset under a new
  // name and does not follow its imports, so chunks beside it would not be found
  // (tests/e2e/package.spec.ts). The page's side keeps each EXR its own chunk.
  worker: { format: 'es', rolldownOptions: { output: { codeSplitting: false } } },
});
