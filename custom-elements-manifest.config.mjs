/**
 * `cem analyze` (@custom-elements-manifest/analyzer) writes dist/widgets/custom-elements.json,
 * the manifest of the widget bundle; `npm run build:widgets` runs it after the bundle. The
 * plugin and the module list are TypeScript (src/site/reference-manifest.ts, shared with the
 * reference page), loaded here through Vite's module runner, which also loads the schemas they
 * import: the widgets' attributes and properties exist only as schemas, not as class members.
 */
import { runnerImport } from 'vite';

const root = import.meta.dirname;
const { module: reference } = await runnerImport(`${root}/src/site/reference-manifest.ts`, { configFile: false, logLevel: 'error', root });

export default {
  globs: reference.widgetModules(root),
  outdir: 'dist/widgets',
  // The manifest is named by the package's own package.json ("customElements"); never edit it here.
  packagejson: false,
  plugins: [reference.pbrWidgetsPlugin()],
};
