/**
 * The built site offline: after one visit, lessons reload and open with no network at all (the
 * test's server is shut down and the browser set offline), math typeset in KaTeX's own fonts,
 * widgets drawing, and the image-based-lighting lesson's environment loading in its worker. The
 * folder is served from a sub-path, /usb/pbr-lab/, as a teacher's copy on a course server would
 * be: nothing in it may assume the site root. The service worker exists only in the build
 * (src/site/offline.ts, vite.config.ts), so this spec builds the site itself (when its copy is
 * older than the sources) and serves it with node:http; the suite's dev server has none.
 */
import { existsSync, readdirSync, readFileSync, statSync } from 'node:fs';
import { createServer, type Server } from 'node:http';
import type { AddressInfo } from 'node:net';
import path from 'node:path';
import { expect, test, type Page } from '@playwright/test';
import { captureConsole, expectRendered, waitIdle } from './helpers';

import { SITE, buildSite } from '../support/siteBuild';
const SUB_PATH = '/usb/pbr-lab/';
const LESSON = 'lessons/03-microfacets-and-d.html';
const IBL_LESSON = 'lessons/09-image-based-lighting.html';

const TYPES: Record<string, string> = {
  '.html': 'text/html; charset=utf-8',
  '.js': 'text/javascript',
  '.css': 'text/css',
  '.json': 'application/json',
  '.woff2': 'font/woff2',
  '.woff': 'font/woff',
  '.ttf': 'font/ttf',
  '.txt': 'text/plain; charset=utf-8',
};

interface StaticServer {
  /** The folder's URL, ending in SUB_PATH. */
  url: string;
  close(): Promise<void>;
}

/** The file of SITE that a URL path under SUB_PATH names (a folder: its index.html); null outside SITE or missing. */
function siteFile(pathname: string): string | null {
  if (!pathname.startsWith(SUB_PATH)) return null;
  let file = path.join(SITE, path.normalize(pathname.slice(SUB_PATH.length)));
  if (existsSync(file) && statSync(file).isDirectory()) file = path.join(file, 'index.html');
  return file.startsWith(SITE + path.sep) && existsSync(file) ? file : null;
}

/**
 * Serve SITE at SUB_PATH on a free port, as any static server would (a folder answers with its
 * index.html). `refuse` names files answered with 404, as a server without them would.
 */
async function serveSite(refuse: (file: string) => boolean = () => false): Promise<StaticServer> {
  const server: Server = createServer((req, res) => {
    const file = siteFile(decodeURIComponent(new URL(req.url ?? '/', 'http://x').pathname));
    if (file === null || refuse(path.relative(SITE, file))) {
      res.writeHead(404).end();
      return;
    }
    res.writeHead(200, { 'Content-Type': TYPES[path.extname(file)] ?? 'application/octet-stream', 'Cache-Control': 'no-cache' });
    res.end(readFileSync(file));
  });
  await new Promise<void>((resolve) => server.listen(0, '127.0.0.1', resolve));
  const { port } = server.address() as AddressInfo;
  return {
    url: `http://127.0.0.1:${port}${SUB_PATH}`,
    close: () =>
      new Promise<void>((resolve) => {
        server.closeAllConnections();
        server.close(() => resolve());
      }),
  };
}

/** The URLs the built service worker precaches (its `precacheAndRoute([{url: ...}])` list), relative to the folder. */
function precacheList(): string[] {
  const sw = readFileSync(path.join(SITE, 'sw.js'), 'utf8');
  return [...sw.matchAll(/\{url:"([^"]+)",revision:/g)].map((m) => m[1]!);
}

/** Every file of the built folder, relative to it. */
function siteFiles(): string[] {
  return readdirSync(SITE, { recursive: true, withFileTypes: true })
    .filter((e) => e.isFile())
    .map((e) => path.relative(SITE, path.join(e.parentPath, e.name)).split(path.sep).join('/'));
}

/**
 * What the worker deliberately leaves on the server: itself and its Workbox runtime (the browser
 * keeps those with the registration), the teacher's note, the README's screenshots, and KaTeX's woff and ttf fallbacks
 * (every browser with service workers loads the woff2 that comes first in each @font-face).
 */
const NOT_PRECACHED = /^(sw\.js|workbox-[\w-]+\.js|HOW-TO-OPEN\.txt|assets\/KaTeX_[\w-]+\.(woff|ttf)|\.vite\/manifest\.json|screenshots\/[\w-]+\.png)$/;

/** Wait until the service worker controls the page: installed, its precache filled, activated and claimed. */
async function waitControlled(page: Page): Promise<string> {
  await page.waitForFunction(() => navigator.serviceWorker?.controller != null, null, { timeout: 60_000 });
  return page.evaluate(async () => (await navigator.serviceWorker.ready).scope);
}

/** The KaTeX font faces the page used, and how each loaded (the math's look depends on them). */
async function katexFonts(page: Page): Promise<{ loaded: number; failed: string[] }> {
  return page.evaluate(async () => {
    await document.fonts.ready;
    const faces = [...document.fonts].filter((f) => f.family.replace(/"/g, '').startsWith('KaTeX_'));
    return {
      loaded: faces.filter((f) => f.status === 'loaded').length,
      failed: faces.filter((f) => f.status === 'error').map((f) => `${f.family} ${f.style} ${f.weight}`),
    };
  });
}

/** Scroll through every <pbr-material> of the page, let each draw, and check it shows its sphere. */
async function expectMaterialsDrawn(page: Page): Promise<void> {
  const count = await page.locator('pbr-material').count();
  expect(count).toBeGreaterThan(0);
  for (let i = 0; i < count; i++) {
    await page.locator('pbr-material').nth(i).scrollIntoViewIfNeeded();
    await waitIdle(page);
    await page.evaluate((k) => document.querySelectorAll('pbr-material')[k]!.setAttribute('data-offline-check', ''), i);
    await expectRendered(page, '[data-offline-check]');
    await page.evaluate(() => document.querySelector('[data-offline-check]')!.removeAttribute('data-offline-check'));
  }
}

/** Requests the network refused (with the server down and the browser offline, anything not from the precache). */
function failedRequests(page: Page): string[] {
  const failed: string[] = [];
  page.on('requestfailed', (r) => failed.push(`${r.url()} ${r.failure()?.errorText ?? ''}`));
  return failed;
}

test.describe('offline', () => {
  test.beforeAll(() => {
    test.setTimeout(180_000);
    buildSite();
  });

  test('the service worker precaches every page, script, stylesheet, font and environment of the build', () => {
    const files = siteFiles();
    // The IBL lesson's environments (binary files its worker fetches) and the worker itself are files of the build...
    expect(files.filter((f) => /^assets\/(studio|sky|night)-[\w-]+\.exr$/.test(f))).toHaveLength(3);
    expect(files.some((f) => /^assets\/environment\.worker-[\w-]+\.js$/.test(f))).toBe(true);
    // ...and so is every lesson: the list must hold all of them, whatever Workbox's size limit would skip.
    expect(precacheList().sort()).toEqual(files.filter((f) => !NOT_PRECACHED.test(f)).sort());
    // The teacher's note says how to open the folder.
    expect(readFileSync(path.join(SITE, 'HOW-TO-OPEN.txt'), 'utf8')).toContain('python3 -m http.server');
  });

  test('after one visit, from a sub-path: with the server gone and the network off, a lesson reloads and others open', async ({ page, context }) => {
    test.setTimeout(180_000);
    const server = await serveSite();
    const log = captureConsole(page);
    const failed = failedRequests(page);
    let equations = 0;
    try {
      await page.goto(`${server.url}${LESSON}`);
      // The worker's scope is the copied folder, not the server's root.
      expect(await waitControlled(page)).toBe(server.url);
      equations = await page.locator('.katex').count();
      expect(equations).toBeGreaterThan(3);
    } finally {
      await server.close();
    }
    await context.setOffline(true);

    await page.reload();
    expect(await page.evaluate(() => navigator.serviceWorker.controller !== null)).toBe(true);
    await expect(page.locator('h1')).toHaveText(/Microfacets/);
    await expect(page.locator('.katex')).toHaveCount(equations);
    await expect(page.locator('.katex-display').first()).toBeVisible();
    expect((await katexFonts(page)).failed).toEqual([]);
    expect((await katexFonts(page)).loaded).toBeGreaterThan(0);
    await expectMaterialsDrawn(page);
    // The lobe plot (SVG) drew its curves.
    await page.locator('pbr-lobe').first().scrollIntoViewIfNeeded();
    expect(await page.locator('pbr-lobe').first().locator('svg.plot path.curve').count()).toBeGreaterThan(0);

    // Pages never visited come from the precache too: the index, and the IBL lesson, whose
    // environment is fetched by a module worker (src/gl/ibl/environment.worker.ts) as a chunk.
    await page.goto(`${server.url}`);
    await expect(page.locator('.lesson-list li')).not.toHaveCount(0);
    // A page's query (projector mode's ?projector) still finds the precached page.
    await page.goto(`${server.url}${LESSON}?projector`);
    await expect(page.locator('h1')).toHaveText(/Microfacets/);
    await page.goto(`${server.url}${IBL_LESSON}`);
    await page.locator('#ibl-main').scrollIntoViewIfNeeded();
    await page.waitForFunction(
      () => {
        const r = (document.querySelector('#ibl-main') as unknown as { readout: { status: string; environment: { loaded: boolean } } }).readout;
        return r.environment.loaded && (r.status === 'converging' || r.status === 'converged' || r.status === 'error');
      },
      null,
      { timeout: 120_000 },
    );
    const ibl = await page.evaluate(() => (document.querySelector('#ibl-main') as unknown as { readout: { status: string; environment: object } }).readout);
    expect(ibl.status).not.toBe('error');
    expect(ibl.environment).toMatchObject({ id: 'studio', loaded: true, error: null });
    // Decoded in the worker, which was itself served offline (a refused worker falls back to the page's thread).
    expect(await page.evaluate(() => performance.getEntriesByType('measure').filter((m) => m.name.includes('EXR decode')).length)).toBe(0);
    await expect(page.locator('.katex').first()).toBeVisible();

    expect(failed).toEqual([]);
    expect(log.errors).toEqual([]);
  });

  test('where the service worker cannot register (the server has no sw.js), the page works online as before', async ({ page }) => {
    const server = await serveSite((file) => file === 'sw.js');
    const log = captureConsole(page);
    const notes: string[] = [];
    page.on('console', (m) => m.type() === 'info' && notes.push(m.text()));
    try {
      await page.goto(`${server.url}${LESSON}`);
      await page.waitForLoadState('load');
      // src/site/offline.ts caught the refusal and said so, quietly (console.info, not an error).
      await expect.poll(() => notes.join('\n')).toContain('PBR Lab: offline use is not available here');
      expect(await page.evaluate(async () => (await navigator.serviceWorker.getRegistrations()).length)).toBe(0);
      await expectMaterialsDrawn(page);
      // The browser itself reports the 404 of the worker's script; nothing else failed.
      expect(log.errors.filter((e) => e !== 'A bad HTTP response code (404) was received when fetching the script.')).toEqual([]);
    } finally {
      await server.close();
    }
  });

  test('the dev server registers no service worker (it would cache modules Vite rebuilds)', async ({ page }) => {
    await page.goto(`/${LESSON}`);
    await page.waitForLoadState('load');
    await waitIdle(page);
    expect(await page.evaluate(async () => (await navigator.serviceWorker.getRegistrations()).length)).toBe(0);
  });
});
