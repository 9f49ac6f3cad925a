/**
 * The embed page (issue 12): one widget alone, as its link had it; "Open in PBR Lab" carries
 * the state back to its lesson; framed by a page on another origin (a second local server,
 * started here) it answers postMessage: set a parameter, read the readout, hear a change; an
 * embed link that names its origins ignores every other one.
 */
import { createServer, type Server } from 'node:http';
import type { AddressInfo } from 'node:net';
import { expect, test, type Page } from '@playwright/test';
import { captureConsole, expectRendered, waitIdle } from './helpers';

const LESSON = '/lessons/06-cook-torrance.html';

type Values = Record<string, unknown>;
const valuesOf = (page: Page, sel: string) =>
  page.locator(sel).evaluate((el) => JSON.parse(JSON.stringify((el as unknown as { values: Values }).values)) as Values);

/** The embed link of the lesson's first sphere, after the reader changed it. */
async function embedLinkOfLesson(page: Page): Promise<{ src: string; values: Values }> {
  await page.goto(LESSON);
  const m = page.locator('pbr-material').first();
  await m.evaluate((el) => Object.assign(el, { roughness: 0.15, metallic: 1, lightAzimuth: -60 }));
  await m.locator('.tools .share').click();
  const snippet = await m.locator('#share-iframe').inputValue();
  await page.keyboard.press('Escape');
  const src = /src="([^"]+)"/.exec(snippet)![1]!.replaceAll('&amp;', '&');
  return { src, values: await valuesOf(page, 'pbr-material') };
}

test('the embed page: one widget as its link had it, no site chrome, and "Open in PBR Lab" carries it back', async ({ page }) => {
  const log = captureConsole(page);
  const { src, values } = await embedLinkOfLesson(page);
  expect(src).toMatch(/\/embed\.html#w=pbr-material&s=1\.[\w-]+&from=lessons%2F06-cook-torrance\.html$/);
  await page.goto(src);
  await expect(page.locator('main > pbr-material')).toHaveCount(1);
  await expect(page.locator('.site-header, .lesson-nav, .site-footer')).toHaveCount(0);
  expect(await valuesOf(page, 'pbr-material')).toEqual(values);
  await waitIdle(page);
  await expectRendered(page, 'pbr-material');
  const open = page.locator('#open-in-lab');
  await expect(open).toHaveAttribute('href', /lessons\/06-cook-torrance\.html#s=1\./);
  await page.goto((await open.getAttribute('href'))!);
  await expect.poll(() => valuesOf(page, 'pbr-material')).toEqual(values);
  expect(log.errors).toEqual([]);
});

test('a bad embed link: the message says so, and a working widget shows', async ({ page }) => {
  const log = captureConsole(page);
  await page.goto('/embed.html#w=pbr-nope&s=1.!!');
  await expect(page.locator('.link-notice')).toContainText('pbr-nope is not a PBR Lab widget');
  await expect(page.locator('.link-notice')).toContainText('not a PBR Lab state');
  await waitIdle(page);
  await expectRendered(page, 'pbr-material');
  expect(log.errors).toEqual([]);
});

/** A host page on another origin: an iframe of `src`, and a log of the messages it gets from `from`. */
const hostPage = (src: string, from: string) => `<!doctype html><html lang="en"><head><meta charset="utf-8"><title>Another origin</title></head>
<body><h1>A course page on another origin</h1>
<iframe id="frame" src="${src}" width="760" height="520" allowfullscreen title="PBR Lab widget"></iframe>
<script>
window.got = [];
addEventListener('message', (e) => { if (e.origin === ${JSON.stringify(from)}) window.got.push(e.data); });
window.send = (msg) => document.getElementById('frame').contentWindow.postMessage(msg, ${JSON.stringify(from)});
</script></body></html>`;

let server: Server;
let hostOrigin = '';
let hostHtml = '';

test.beforeAll(async () => {
  server = createServer((_req, res) => {
    res.setHeader('Content-Type', 'text/html; charset=utf-8');
    res.end(hostHtml);
  });
  await new Promise<void>((resolve) => server.listen(0, '127.0.0.1', resolve));
  hostOrigin = `http://127.0.0.1:${(server.address() as AddressInfo).port}`;
});

test.afterAll(() => new Promise<void>((resolve) => server.close(() => resolve())));

type Message = { pbr: number; type: string; [k: string]: unknown };
const received = (page: Page) => page.evaluate(() => (window as unknown as { got: Message[] }).got);
const send = (page: Page, msg: object) => page.evaluate((m) => (window as unknown as { send: (m: object) => void }).send(m), msg);

test('framed from another origin, the widget is driven by postMessage: set, get, and change messages', async ({ page, baseURL }) => {
  const embedOrigin = new URL(baseURL!).origin;
  expect(hostOrigin).not.toBe(embedOrigin);
  hostHtml = hostPage(`${embedOrigin}/embed.html#w=pbr-material`, embedOrigin);
  const log = captureConsole(page);
  await page.goto(hostOrigin);
  const frame = page.frameLocator('#frame');
  await expect(frame.locator('pbr-material')).toHaveCount(1);
  await send(page, { pbr: 1, type: 'hello' });
  await expect.poll(async () => (await received(page)).find((m) => m.type === 'ready')?.tag).toBe('pbr-material');
  // A set goes through the schema: 0.3 is taken, 7 is clamped to 1 with the widget's message.
  await send(page, { pbr: 1, type: 'set', name: 'roughness', value: 0.3, id: 1 });
  await send(page, { pbr: 1, type: 'get', id: 2 });
  await expect.poll(async () => ((await received(page)).find((m) => m.id === 2)?.readout as { params?: { roughness?: number } })?.params?.roughness).toBe(0.3);
  const set = (await received(page)).find((m) => m.id === 1)!;
  expect(set).toMatchObject({ pbr: 1, type: 'result', ok: true, values: { roughness: 0.3 } });
  await send(page, { pbr: 1, type: 'set', name: 'metallic', value: 7, id: 3 });
  await expect
    .poll(async () => (await received(page)).find((m) => m.id === 3)?.messages)
    .toEqual([expect.stringMatching(/metallic=7 is outside \[0, 1\]; clamped/)]);
  await send(page, { pbr: 1, type: 'set', name: 'nonsense', value: 1, id: 4 });
  await expect.poll(async () => (await received(page)).find((m) => m.id === 4)?.type).toBe('error');
  // The reader moves a slider inside the frame: the host hears a change.
  const slider = frame.locator('pbr-material input[data-param=lightIntensity]');
  await slider.focus();
  await slider.press('ArrowRight');
  await expect.poll(async () => (await received(page)).some((m) => m.type === 'change' && m.name === 'lightIntensity' && m.source === 'control')).toBe(true);
  expect(log.errors).toEqual([]);
});

test('an embed link that names its origins ignores messages from any other', async ({ page, baseURL }) => {
  const embedOrigin = new URL(baseURL!).origin;
  hostHtml = hostPage(`${embedOrigin}/embed.html#w=pbr-material&origin=${encodeURIComponent('https://course.example')}`, embedOrigin);
  await page.goto(hostOrigin);
  const frame = page.frameLocator('#frame');
  await expect(frame.locator('pbr-material')).toHaveCount(1);
  await send(page, { pbr: 1, type: 'hello' });
  await send(page, { pbr: 1, type: 'set', name: 'roughness', value: 0.9, id: 1 });
  // Nothing comes back, and nothing changed: a second of silence is far longer than a reply takes
  // (the allowed-origin test above gets its replies in milliseconds).
  await page.waitForTimeout(1000);
  expect(await received(page)).toEqual([]);
  expect(await frame.locator('pbr-material').evaluate((el) => (el as unknown as { roughness: number }).roughness)).not.toBe(0.9);
});
