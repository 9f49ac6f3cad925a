/**
 * JavaScript budgets of the built site (issue 13: only the code a page uses). Reads the
 * production build (tests/support/siteBuild.ts builds it when it is older than the sources) and
 * its Vite manifest, and adds up, gzipped (node:zlib, level 9, as a static server's precompressed
 * files), the JavaScript each lesson page loads: its scripts (each page lists its widgets'
 * modules, vite.config.ts's widgetsOfPage) and their static imports, and what those import
 * themselves when they first draw (dynamic imports: <pbr-ibl>'s engine), except another widget's
 * module (the on-demand registry can import any) and what only a reader's choice loads
 * (READER_CHOICE). Data (the environment maps, the tables) is not JavaScript and is listed apart.
 *
 * The budgets: a lesson of plots alone under 60 kB, measured on a page built for it
 * (tests/unit/budget/, no lesson is plots alone yet), and the busiest lesson under 200 kB; both
 * are still to do (test.todo below); what holds now is tested: a plots page has no three.js, and
 * the IBL engine and the 3D lobe come only with the widgets that need them.
 */
import { execFileSync } from 'node:child_process';
import { readFileSync, readdirSync } from 'node:fs';
import path from 'node:path';
import { gzipSync } from 'node:zlib';
import { beforeAll, expect, test } from 'vitest';
import { PRODUCTION_ENV, ROOT, SITE, buildSite } from '../support/siteBuild';
import { PLOTS_OUT } from './budget/vite.config';

const KB = 1000;
const PLOTS_ONLY_BUDGET = 60 * KB;
const BUSIEST_BUDGET = 200 * KB;

interface ManifestChunk {
  file: string;
  src?: string;
  isDynamicEntry?: boolean;
  imports?: string[];
  dynamicImports?: string[];
}
type Manifest = Record<string, ManifestChunk>;

/** Modules a widget imports only when the reader asks, unless the page's markup asks from the start: the 3D lobe's scene. */
const READER_CHOICE: Readonly<Record<string, (html: string) => boolean>> = {
  'src/gl/lobe3d/scene.ts': (html) => /<pbr-lobe\b[^>]*\bview="(3d|both)"/.test(html),
};
/** Another widget's module: counted only for a page with its tag (which lists it as a script). */
const WIDGET_MODULE = /^src\/widgets\/[\w-]+\/element\.ts$/;

interface Build {
  dir: string;
  manifest: Manifest;
  byFile: Map<string, string>;
}

function readBuild(dir: string): Build {
  const manifest = JSON.parse(readFileSync(path.join(dir, '.vite/manifest.json'), 'utf8')) as Manifest;
  return { dir, manifest, byFile: new Map(Object.entries(manifest).map(([key, c]) => [c.file, key])) };
}

let site: Build;
let plots: Build;

beforeAll(() => {
  buildSite();
  execFileSync(process.execPath, [path.join(ROOT, 'node_modules/vite/bin/vite.js'), 'build', '--config', 'tests/unit/budget/vite.config.ts'], {
    cwd: ROOT,
    stdio: 'inherit',
    env: PRODUCTION_ENV,
  });
  site = readBuild(SITE);
  plots = readBuild(PLOTS_OUT);
}, 240_000);

/** A dynamic import the page makes by itself. */
function followed(b: Build, key: string, html: string): boolean {
  const chunk = b.manifest[key];
  const choice = READER_CHOICE[key];
  return !!chunk?.isDynamicEntry && !/\.exr/.test(chunk.src ?? chunk.file) && !WIDGET_MODULE.test(key) && (!choice || choice(html));
}

/** The manifest keys a page's scripts load: static imports, and the dynamic imports it makes by itself. */
function loaded(b: Build, scripts: readonly string[], html: string): Set<string> {
  const seen = new Set<string>();
  const stack = [...scripts];
  while (stack.length) {
    const key = stack.pop()!;
    if (seen.has(key)) continue;
    seen.add(key);
    const chunk = b.manifest[key];
    stack.push(...(chunk?.imports ?? []), ...(chunk?.dynamicImports ?? []).filter((d) => followed(b, d, html)));
  }
  return seen;
}

/** The page's module scripts and modulepreload links, as manifest keys. */
function pageScripts(b: Build, page: string, html: string): string[] {
  const urls = [...html.matchAll(/<script type="module"[^>]*\bsrc="([^"]+)"|<link rel="modulepreload"[^>]*\bhref="([^"]+)"/g)].map((m) => m[1] ?? m[2]!);
  return urls.map((u) => {
    const file = path.posix.normalize(path.posix.join(path.posix.dirname(page), u));
    const key = b.byFile.get(file);
    expect(key, `${file} (from ${page}) in the manifest`).toBeDefined();
    return key!;
  });
}

/** Gzipped bytes of the JavaScript a built page loads, and its files. */
function pageJs(b: Build, page: string): { gzip: number; files: string[]; tags: string[] } {
  const html = readFileSync(path.join(b.dir, page), 'utf8');
  const files = [...loaded(b, pageScripts(b, page, html), html)].map((k) => b.manifest[k]!.file).filter((f) => f.endsWith('.js'));
  const gzip = files.reduce((sum, f) => sum + gzipSync(readFileSync(path.join(b.dir, f)), { level: 9 }).length, 0);
  const tags = [...new Set([...html.matchAll(/<(pbr-[a-z0-9-]+)[\s>]/g)].map((m) => m[1]!))];
  return { gzip, files, tags };
}

const kb = (bytes: number) => `${(bytes / KB).toFixed(1)} kB`;

/** A page's widget modules and engines, by the source files the manifest names. */
function loadsModule(b: Build, page: string, src: string): boolean {
  const file = b.manifest[src]?.file;
  expect(file, `${src} in the manifest`).toBeDefined();
  return pageJs(b, page).files.includes(file!);
}

test('a lesson of plots alone loads no three.js (numbers: see the log)', () => {
  const page = pageJs(plots, 'tests/unit/budget/plots-page.html');
  console.info(`a lesson with only ${page.tags.join(' and ')}: ${kb(page.gzip)} of JavaScript (gzip), ${page.files.length} files`);
  expect(page.tags.sort()).toEqual(['pbr-energy', 'pbr-lobe']);
  // three.js's renderer is where three.js comes in.
  expect(page.files.filter((f) => readFileSync(path.join(plots.dir, f), 'utf8').includes('WebGLRenderer'))).toEqual([]);
});

test('a lesson loads the IBL engine only with a <pbr-ibl>, and the 3D lobe only when it shows one', () => {
  const rows: string[] = [];
  for (const f of readdirSync(path.join(SITE, 'lessons')).filter((n) => n.endsWith('.html'))) {
    const page = `lessons/${f}`;
    const { gzip, tags } = pageJs(site, page);
    const html = readFileSync(path.join(SITE, page), 'utf8');
    rows.push(`${page}: ${kb(gzip)} (${tags.join(', ') || 'no widgets'})`);
    expect(loadsModule(site, page, 'src/gl/ibl/engine.ts'), page).toBe(tags.includes('pbr-ibl'));
    expect(loadsModule(site, page, 'src/gl/lobe3d/scene.ts'), page).toBe(READER_CHOICE['src/gl/lobe3d/scene.ts']!(html));
  }
  console.info(rows.join('\n'));
});

// The budgets, not met yet: three.js's WebGLRenderer alone is ~120 kB gzipped, and the
// plots' page carries the energy tables (7 kB), d3 (13 kB) and fflate (4 kB). See the log above.
test.todo(`a lesson of plots alone under ${PLOTS_ONLY_BUDGET / KB} kB of gzipped JavaScript`);
test.todo(`the busiest lesson under ${BUSIEST_BUDGET / KB} kB of gzipped JavaScript`);

test('the environment maps are binary files of the build, not base64 in JavaScript', () => {
  const assets = readdirSync(path.join(SITE, 'assets'));
  const maps = assets.filter((f) => /^(studio|sky|night)-[\w-]+\.exr$/.test(f));
  expect(maps).toHaveLength(3);
  // What imports a map is a module of its URL, a few dozen bytes, not the map.
  for (const f of assets.filter((a) => a.endsWith('.js'))) expect(readFileSync(path.join(SITE, 'assets', f), 'utf8'), f).not.toContain('data:application/exr');
  console.info(maps.map((f) => `${f}: ${kb(readFileSync(path.join(SITE, 'assets', f)).length)}`).join('\n'));
});
