/**
 * The widget bundle (dist/widgets, `npm run build:widgets`) on a host page served with a strict
 * Content Security Policy: no inline styles (`style-src 'self'`), and then Trusted Types
 * required as well, with the one policy the widgets use (src/widgets/base/html.ts) allowed. Every
 * widget must draw and lay out as usual, with no violation reported. The page and the bundle's
 * files are served by the test (page.route), so the headers are exactly these.
 */
import { execFileSync } from 'node:child_process';
import { existsSync, readdirSync, readFileSync, statSync } from 'node:fs';
import path from 'node:path';
import { expect, test, type Page } from '@playwright/test';
import { captureConsole, expectRendered, waitIdle } from './helpers';

const ROOT = path.resolve(import.meta.dirname, '../..');
const BUNDLE = path.join(ROOT, 'dist/widgets');
const HOST = '/csp-host/';
const STRICT = "default-src 'self'; script-src 'self'; style-src 'self'; img-src 'self' data: blob:; connect-src 'self' data: blob:";
const TRUSTED_TYPES = `${STRICT}; require-trusted-types-for 'script'; trusted-types pbr-lab`;

const PAGE = `<!doctype html>
<html lang="en"><head><meta charset="utf-8"><title>Strict CSP host</title>
<script type="module" src="pbr-lab.js"></script></head>
<body><main><h1>A host page with a strict policy</h1>
<pbr-material id="material" roughness="0.4" label="Material"></pbr-material>
<pbr-lobe id="lobe" view="both"></pbr-lobe>
<pbr-energy id="energy"></pbr-energy>
<pbr-furnace id="furnace" samples="16" resolution="25"></pbr-furnace>
<pbr-ibl id="ibl" ground-truth-samples="64"></pbr-ibl>
</main></body></html>`;

/** Newest modification time of the files under `dir`, in ms. */
function newest(dir: string): number {
  return readdirSync(dir, { recursive: true, withFileTypes: true })
    .filter((e) => e.isFile())
    .reduce((t, e) => Math.max(t, statSync(path.join(e.parentPath, e.name)).mtimeMs), 0);
}

test.beforeAll(() => {
  // `npm test` builds the bundle before the e2e suite (test:bundle); alone, or after an edit
  // of src/ or shaders/, this spec builds it again.
  const bundle = path.join(BUNDLE, 'pbr-lab.js');
  if (!existsSync(bundle) || statSync(bundle).mtimeMs < Math.max(newest(path.join(ROOT, 'src')), newest(path.join(ROOT, 'shaders')))) {
    execFileSync(process.execPath, [path.join(ROOT, 'node_modules/vite/bin/vite.js'), 'build', '--config', 'vite.widgets.config.ts'], {
      cwd: ROOT,
      stdio: 'inherit',
    });
  }
});

async function serveHost(page: Page, policy: string): Promise<void> {
  await page.route(`**${HOST}**`, (route) => {
    const name = new URL(route.request().url()).pathname.slice(HOST.length);
    if (name === 'page.html') return route.fulfill({ body: PAGE, contentType: 'text/html', headers: { 'Content-Security-Policy': policy } });
    // The bundle's files, its assets/ folder (the environments' worker, the EXR chunks) included.
    const file = path.join(BUNDLE, path.normalize(name));
    if (!file.startsWith(BUNDLE + path.sep) || !name.endsWith('.js') || !existsSync(file)) return route.fulfill({ status: 404, body: '' });
    return route.fulfill({ body: readFileSync(file), contentType: 'text/javascript' });
  });
  await page.addInitScript(() => {
    const seen: string[] = [];
    (window as unknown as { __violations: string[] }).__violations = seen;
    document.addEventListener('securitypolicyviolation', (e) => seen.push(`${e.violatedDirective} ${e.blockedURI} ${e.sample}`));
  });
}

const violations = (page: Page) => page.evaluate(() => (window as unknown as { __violations: string[] }).__violations);

for (const [name, policy] of [
  ["style-src 'self'", STRICT],
  ['Trusted Types required', TRUSTED_TYPES],
] as const) {
  test(`the widget bundle under a strict CSP (${name}): every widget draws and lays out, no violation`, async ({ page }) => {
    test.setTimeout(120_000);
    const log = captureConsole(page);
    await serveHost(page, policy);
    await page.goto(`${HOST}page.html`);
    await page
      .waitForFunction(() => customElements.get('pbr-ibl') !== undefined, null, { timeout: 15_000 })
      .catch(() => {
        throw new Error(`the bundle did not define the widgets: ${log.errors.join(' | ')}`);
      });
    for (const id of ['material', 'lobe', 'energy', 'furnace', 'ibl']) {
      await page.locator(`#${id}`).scrollIntoViewIfNeeded();
      await waitIdle(page);
    }
    await page.evaluate(() => (document.querySelector('#ibl') as unknown as { whenConverged(): Promise<void> }).whenConverged());
    expect(await violations(page)).toEqual([]);
    // The environment was decoded in the worker the policy allows (src/gl/ibl/prepared.ts), not on the page's thread.
    expect(await page.evaluate(() => performance.getEntriesByType('measure').filter((m) => m.name.includes('EXR decode')).length)).toBe(0);
    await page.locator('#material').scrollIntoViewIfNeeded();
    await waitIdle(page);
    await expectRendered(page, '#material');
    // The stylesheets applied: the sphere's canvas has its layout size, not a bare canvas's
    // 300 x 150, and the screen-reader text stays off screen.
    const box = await page.locator('#material').locator('canvas').boundingBox();
    expect(box && [box.width, box.height]).not.toEqual([300, 150]);
    for (const id of ['material', 'lobe', 'furnace']) {
      const srOnly = await page.locator(`#${id}`).locator('.sr-only').first().boundingBox();
      expect(srOnly?.width ?? 0, `#${id} .sr-only`).toBeLessThanOrEqual(1);
    }
    expect(log.errors).toEqual([]);
    // The policy is in force: an inline style attribute is refused, and reported.
    await page.evaluate(() => document.body.setAttribute('style', 'outline: 1px solid red'));
    await expect.poll(async () => (await violations(page)).length).toBeGreaterThan(0);
    if (policy === TRUSTED_TYPES) {
      expect(
        await page.evaluate(() => {
          try {
            document.body.innerHTML = '<p>x</p>';
            return 'written';
          } catch {
            return 'refused';
          }
        }),
      ).toBe('refused');
    }
  });
}
