/**
 * The npm package, used the way an author uses it: `npm pack` of the widget bundle
 * (dist/widgets, what `npm run pack:widgets` packs), then a fresh Vite project in a temporary
 * folder that installs the tarball with no network (`--offline`, and a registry that does not
 * exist), imports 'pbr-lab', uses the tags in its page and the typed API in its TypeScript, is
 * type-checked with the repository's tsc and built with the repository's Vite. The built app is
 * served by the test (page.route) and opened in Chromium: the tags must upgrade and draw, and
 * the typed code must reach the widget. The installed custom-elements.json must name exactly the
 * elements the bundle defines.
 */
import { execFileSync } from 'node:child_process';
import { existsSync, mkdirSync, mkdtempSync, readdirSync, readFileSync, rmSync, statSync, writeFileSync } from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { expect, test } from '@playwright/test';
import { captureConsole, expectRendered, waitIdle } from './helpers';

const ROOT = path.resolve(import.meta.dirname, '../..');
const BUNDLE = path.join(ROOT, 'dist/widgets');
const VITE = path.join(ROOT, 'node_modules/vite/bin/vite.js');
const TSC = path.join(ROOT, 'node_modules/typescript/bin/tsc');
const BASE = '/fresh-app/';

/** The fresh project: what `npm create vite` (vanilla-ts) gives, plus the widgets. */
const APP_FILES: Readonly<Record<string, string>> = {
  'package.json': JSON.stringify({ name: 'fresh-app', private: true, version: '0.0.0', type: 'module' }, null, 2),
  'tsconfig.json': JSON.stringify(
    {
      compilerOptions: {
        target: 'ES2022',
        module: 'ESNext',
        lib: ['ES2022', 'DOM', 'DOM.Iterable'],
        types: [],
        moduleResolution: 'bundler',
        verbatimModuleSyntax: true,
        noEmit: true,
        strict: true,
        // As create-vite's templates: the package's declarations name three.js's types, an optional peer.
        skipLibCheck: true,
      },
      include: ['src'],
    },
    null,
    2,
  ),
  'index.html': `<!doctype html>
<html lang="en"><head><meta charset="utf-8"><title>Fresh app</title>
<script type="module" src="/src/main.ts"></script></head>
<body><main>
<pbr-material id="sphere" metallic="1" albedo="#e0a66b"></pbr-material>
<pbr-lobe id="lobe" roughness="0.3" compare="geometry:smith-height-correlated"></pbr-lobe>
<pbr-ibl id="ibl" ground-truth-samples="64"></pbr-ibl>
</main></body></html>
`,
  'src/main.ts': `import 'pbr-lab';
import { drive } from './typed';

drive();
`,
  // The typed API: a wrong type must be an error (the @ts-expect-error lines fail the check if
  // the declarations were missing and everything were any).
  'src/typed.ts': `import type { ChangeDetail, MaterialReadout, PbrLobe, PbrMaterial } from 'pbr-lab';

export function drive(): void {
  const sphere = document.querySelector('pbr-material');
  if (!sphere) throw new Error('no <pbr-material>');
  const changes: ChangeDetail[] = [];
  sphere.addEventListener('change', (e) => changes.push((e as CustomEvent<ChangeDetail>).detail));
  sphere.roughness = 0.6;
  const readout: MaterialReadout = sphere.readout;
  const alpha: number = readout.alpha;
  const lobe: PbrLobe | null = document.querySelector('pbr-lobe');
  Object.assign(window, { fresh: { changes, alpha, compare: lobe?.compare ?? null } });
}

export function neverCalled(sphere: PbrMaterial): void {
  // @ts-expect-error roughness is a number
  sphere.roughness = 'rough';
  // @ts-expect-error geometry is one of the schema's options
  sphere.geometry = 'beckmann';
}
`,
};

let work = '';
let app = '';
let tarball = '';

/** Newest modification time of the files under `dir`, in ms. */
function newest(dir: string): number {
  return readdirSync(dir, { recursive: true, withFileTypes: true })
    .filter((e) => e.isFile())
    .reduce((t, e) => Math.max(t, statSync(path.join(e.parentPath, e.name)).mtimeMs), 0);
}

/** Build the bundle (with its manifest) unless it is newer than everything it is made from. */
function ensureBundle(): void {
  const made = path.join(BUNDLE, 'custom-elements.json');
  const inputs = [path.join(ROOT, 'vite.widgets.config.ts'), path.join(ROOT, 'custom-elements-manifest.config.mjs')].map((f) => statSync(f).mtimeMs);
  const since = Math.max(newest(path.join(ROOT, 'src')), newest(path.join(ROOT, 'shaders')), ...inputs);
  if (existsSync(made) && statSync(made).mtimeMs >= since) return;
  execFileSync(process.execPath, [VITE, 'build', '--config', 'vite.widgets.config.ts'], { cwd: ROOT, stdio: 'inherit' });
}

/** The environment of a child npm: this run's npm_* settings (npm test sets them) left out. */
function cleanEnv(): NodeJS.ProcessEnv {
  return Object.fromEntries(Object.entries(process.env).filter(([k]) => !k.toLowerCase().startsWith('npm_')));
}

/** Run a command; a failure throws with what it printed (tsc prints its errors on stdout). */
function run(cmd: string, args: string[], cwd: string): string {
  try {
    return execFileSync(cmd, args, { cwd, env: cleanEnv(), encoding: 'utf8', stdio: ['ignore', 'pipe', 'pipe'] });
  } catch (e) {
    const { stdout, stderr } = e as { stdout?: string; stderr?: string };
    throw new Error(`${path.basename(args[0] ?? cmd)} ${args.slice(1).join(' ')} failed:\n${stdout ?? ''}${stderr ?? ''}`);
  }
}

test.beforeAll(() => {
  test.setTimeout(300_000);
  ensureBundle();
  work = mkdtempSync(path.join(os.tmpdir(), 'pbr-package-'));
  const packed = JSON.parse(run('npm', ['pack', BUNDLE, '--pack-destination', work, '--json'], ROOT)) as { filename: string }[];
  tarball = path.join(work, packed[0]!.filename);
  app = path.join(work, 'fresh-app');
  for (const [name, text] of Object.entries(APP_FILES)) {
    mkdirSync(path.dirname(path.join(app, name)), { recursive: true });
    writeFileSync(path.join(app, name), text);
  }
  // No network: offline, a registry nobody listens on, and its own empty cache.
  run('npm', ['install', '--offline', '--registry', 'http://127.0.0.1:9/', '--cache', path.join(work, 'npm-cache'), '--no-audit', '--no-fund', tarball], app);
});

test.afterAll(() => {
  if (work) rmSync(work, { recursive: true, force: true });
});

test('the tarball holds the bundle, its declarations and its manifest, and needs nothing else', () => {
  const installed = path.join(app, 'node_modules/pbr-lab');
  const pkg = JSON.parse(readFileSync(path.join(installed, 'package.json'), 'utf8')) as Record<string, unknown>;
  expect(pkg.dependencies ?? {}).toEqual({});
  expect(pkg.exports).toMatchObject({ '.': { types: './pbr-lab.d.ts', import: './pbr-lab.js' } });
  for (const file of ['pbr-lab.js', 'pbr-lab.d.ts', 'types/widgets/index.d.ts', pkg.customElements as string]) {
    expect(existsSync(path.join(installed, file)), file).toBe(true);
  }
  // Nothing but the fresh project's own package was installed.
  expect(readdirSync(path.join(app, 'node_modules')).filter((n) => !n.startsWith('.'))).toEqual(['pbr-lab']);
});

test("the fresh project's TypeScript type-checks against the package's declarations", () => {
  const check = () => run(process.execPath, [TSC, '-p', 'tsconfig.json'], app);
  expect(check).not.toThrow();
  // The check can fail: an unknown export of 'pbr-lab' is an error.
  const broken = path.join(app, 'src/broken.ts');
  writeFileSync(broken, "import { PbrNothing } from 'pbr-lab';\nexport const x = PbrNothing;\n");
  try {
    expect(check).toThrow(/PbrNothing/);
  } finally {
    rmSync(broken);
  }
});

test("the fresh project's build: the tags upgrade, draw and take the typed code's values", async ({ page }) => {
  test.setTimeout(180_000);
  run(process.execPath, [VITE, 'build', '--base', BASE, '--logLevel', 'warn'], app);
  const dist = path.join(app, 'dist');
  await page.route(`**${BASE}**`, (route) => {
    const name = new URL(route.request().url()).pathname.slice(BASE.length) || 'index.html';
    const file = path.join(dist, path.normalize(name));
    if (!file.startsWith(dist + path.sep) || !existsSync(file)) return route.fulfill({ status: 404, body: '' });
    const type = name.endsWith('.html')
      ? 'text/html'
      : name.endsWith('.js')
        ? 'text/javascript'
        : name.endsWith('.css')
          ? 'text/css'
          : 'application/octet-stream';
    return route.fulfill({ body: readFileSync(file), contentType: type });
  });
  const log = captureConsole(page);
  await page.goto(`${BASE}index.html`);
  await page.waitForFunction(() => customElements.get('pbr-material') !== undefined && 'fresh' in window, null, { timeout: 15_000 });
  await waitIdle(page);
  await expectRendered(page, '#sphere');
  const fresh = await page.evaluate(() => (window as unknown as { fresh: unknown }).fresh);
  expect(fresh).toEqual({
    changes: [{ name: 'roughness', value: 0.6, source: 'property' }],
    alpha: expect.closeTo(0.36, 6),
    compare: 'geometry:smith-height-correlated',
  });
  // The lobe drew its plot (SVG paths in its shadow root).
  expect(await page.locator('#lobe').locator('svg path').count()).toBeGreaterThan(0);
  // <pbr-ibl> loads its engine, an environment and the decoding worker on demand: the chunks and
  // the worker the app's bundler copied from the package resolve, and the worker decoded the
  // environment (the page's thread did not: no 'EXR decode' measure there).
  await page.locator('#ibl').scrollIntoViewIfNeeded();
  const environment = () => page.evaluate(() => (document.querySelector('pbr-ibl') as unknown as { readout: { environment: unknown } }).readout.environment);
  const settled = async () => {
    const e = (await environment()) as { loaded: boolean; error: string | null };
    return e.loaded || e.error !== null;
  };
  await expect.poll(settled, { timeout: 90_000 }).toBe(true);
  expect(await environment()).toMatchObject({ loaded: true, error: null });
  expect(await page.evaluate(() => performance.getEntriesByType('measure').filter((m) => m.name.includes('EXR decode')).length)).toBe(0);
  // The manifest the package names lists exactly the elements its bundle defines.
  const installed = path.join(app, 'node_modules/pbr-lab');
  const manifestFile = (JSON.parse(readFileSync(path.join(installed, 'package.json'), 'utf8')) as { customElements: string }).customElements;
  const manifest = JSON.parse(readFileSync(path.join(installed, manifestFile), 'utf8')) as { modules: { declarations: { tagName?: string }[] }[] };
  const tags = manifest.modules.flatMap((m) => m.declarations.flatMap((d) => (d.tagName ? [d.tagName] : [])));
  expect(tags).toEqual(expect.arrayContaining(['pbr-material', 'pbr-lobe', 'pbr-energy', 'pbr-furnace', 'pbr-ibl']));
  expect(await page.evaluate((names) => names.filter((n) => customElements.get(n) === undefined), tags)).toEqual([]);
  expect(log.errors).toEqual([]);
});
