/**
 * State in the link (issue 12): a page's widgets survive a shared link, parameter for parameter;
 * the fragment follows the reader without history entries; a hostile or stale link gives a
 * message and widgets that work; the Share dialog works from the keyboard, and its element
 * snippet gives the same state.
 */
import { expect, test, type Page } from '@playwright/test';
import { deflateRawSync } from 'node:zlib';
import { WIDGET_SCHEMAS, allOtherValues } from '../support/params';
import { encodeLink } from '../../src/state/link';
import { captureConsole, expectRendered, seriousAxeViolations, waitIdle } from './helpers';

const FIXTURE = '/tests/e2e/fixtures/share.html';
const LESSON = '/lessons/06-cook-torrance.html';
/** Two spheres and nothing else: the quickest page on which a link can be opened. */
const TWO = '/tests/e2e/fixtures/two.html';
const TAGS = Object.keys(WIDGET_SCHEMAS);

type Values = Record<string, unknown>;

/** Every widget's `values`, in page order, keyed by tag and position. */
async function pageValues(page: Page): Promise<Record<string, Values>> {
  return page.evaluate((tags) => {
    const out: Record<string, unknown> = {};
    for (const el of document.querySelectorAll(tags.join(',')))
      out[`${el.localName}:${Object.keys(out).length}`] = (el as unknown as { values: unknown }).values;
    return JSON.parse(JSON.stringify(out));
  }, TAGS);
}

/** Open a widget's Share dialog and read one of its fields. */
async function sharedField(page: Page, widget: string, field: 'link' | 'iframe' | 'element'): Promise<string> {
  const el = page.locator(widget);
  await el.locator('.tools .share').click();
  const value = await el.locator(`#share-${field}`).inputValue();
  await page.keyboard.press('Escape');
  return value;
}

test('a shared link opens every widget of the page as it was, every parameter at a value other than its default', async ({ page, context }) => {
  const log = captureConsole(page);
  await page.goto(FIXTURE);
  await page.waitForFunction((n) => document.querySelectorAll('main > *').length >= n, TAGS.length);
  const wanted = Object.fromEntries(TAGS.map((t) => [t, allOtherValues(WIDGET_SCHEMAS[t]!)]));
  await page.evaluate((w) => {
    for (const [tag, values] of Object.entries(w)) {
      const el = document.querySelector(tag) as unknown as Record<string, unknown>;
      for (const [name, value] of Object.entries(values)) el[name] = value;
    }
    // An attribute that is state but not a parameter: the lobe's compare (changed) and follow-pick (removed).
    document.querySelector('pbr-lobe')!.setAttribute('compare', 'geometry:smith-height-correlated');
    document.querySelector('pbr-lobe')!.removeAttribute('follow-pick');
  }, wanted);
  // State that is neither: the lobe's 3D camera, turned from the keyboard.
  await page.locator('#lobe').evaluate((el) => el.setAttribute('view', 'both'));
  const orbit = page.locator('#lobe').locator('.view3d canvas');
  await orbit.focus();
  await page.keyboard.press('ArrowLeft');
  await page.keyboard.press('ArrowUp');
  const camera = () => page.locator('#lobe').evaluate((el) => (el as unknown as { view3dState: { camera: unknown } }).view3dState.camera);
  const turned = await camera();
  expect(turned).not.toEqual({ azimuth: -30, elevation: 25 });
  const before = await pageValues(page);
  // Each value really took (a schema that clamped or refused one would make this test vacuous).
  for (const [i, tag] of TAGS.entries()) expect(before[`${tag}:${i}`], tag).toEqual(wanted[tag]);
  const link = await sharedField(page, '#lobe', 'link');
  expect(link).toContain(`${FIXTURE}#s=1.`);

  const fresh = await context.newPage();
  const freshLog = captureConsole(fresh);
  await fresh.goto(link);
  await fresh.waitForFunction(() => document.querySelector('#lobe')?.hasAttribute('data-shared'));
  expect(await pageValues(fresh)).toEqual(before);
  const lobe = fresh.locator('#lobe');
  await expect(lobe).toHaveAttribute('compare', 'geometry:smith-height-correlated');
  await expect(lobe).toHaveAttribute('view', 'both');
  expect(await lobe.evaluate((el) => (el as unknown as { view3dState: { camera: unknown } }).view3dState.camera)).toEqual(turned);
  expect(await lobe.evaluate((el) => el.hasAttribute('follow-pick'))).toBe(false);
  // It scrolled to the widget it was shared from.
  await expect(lobe).toBeInViewport();
  expect(log.errors).toEqual([]);
  expect(freshLog.errors).toEqual([]);
  expect(freshLog.warnings).toEqual([]);
});

test('the fragment follows the reader: no history entry per step, and a reload keeps the state', async ({ page }) => {
  await page.goto(LESSON);
  const material = page.locator('pbr-material').first();
  const slider = material.locator('input[data-param=roughness]');
  await waitIdle(page);
  const historyLength = await page.evaluate(() => history.length);
  const start = await material.evaluate((el) => (el as unknown as { values: Values }).values);
  await slider.focus();
  for (let i = 0; i < 5; i++) await page.keyboard.press('ArrowRight');
  const after = await material.evaluate((el) => (el as unknown as { values: Values }).values);
  expect(after).not.toEqual(start);
  await expect.poll(() => page.evaluate(() => location.hash)).toMatch(/^#s=1\./);
  expect(await page.evaluate(() => history.length)).toBe(historyLength);
  await page.reload();
  await expect.poll(() => material.evaluate((el) => (el as unknown as { values: Values }).values)).toEqual(after);
});

/** Links made by hand, as a stale page or an attacker would. */
const HOSTILE: readonly { name: string; fragment: string; notice: RegExp | null; widgetMessage?: RegExp }[] = [
  { name: 'bad base64', fragment: 's=1.ab!cd', notice: /not a PBR Lab state/ },
  { name: 'wrong version', fragment: `s=7.${deflateRawSync(Buffer.from('{"w":[]}')).toString('base64url')}`, notice: /version 7/ },
  { name: '100 kB of junk', fragment: `s=1.${'Zm9v'.repeat(25_000)}`, notice: /more than the 8192/ },
  {
    name: 'a widget the page does not have',
    fragment: `s=${encodeLink({ w: [{ t: 'pbr-material', k: 'no-such-widget', p: { roughness: 0.1 } }] })}`,
    notice: /no longer has \(no-such-widget\)/,
  },
  {
    name: 'values out of range and of the wrong type',
    fragment: `s=${encodeLink({ w: [{ t: 'pbr-material', k: 'a', p: { roughness: 5, metallic: 'lots', bogus: 1 } as never }] })}`,
    notice: null,
    widgetMessage: /roughness=5 is outside \[0, 1\]; clamped/,
  },
];

for (const c of HOSTILE) {
  test(`a hostile link (${c.name}): a message, and widgets that still draw`, async ({ page }) => {
    const log = captureConsole(page);
    await page.goto(`${TWO}#${c.fragment}`);
    await waitIdle(page);
    const notice = page.locator('.link-notice');
    if (c.notice) await expect(notice).toHaveText(c.notice);
    else await expect(notice).toBeHidden();
    if (c.widgetMessage) {
      const messages = await page
        .locator('pbr-material')
        .first()
        .evaluate((el) => (el as unknown as { messages: string[] }).messages);
      expect(messages.join('\n')).toMatch(c.widgetMessage);
      expect(messages.join('\n')).toMatch(/metallic="lots" is not a number/);
      expect(messages.join('\n')).toMatch(/The link sets bogus, which <pbr-material> does not have; ignored/);
    }
    await waitIdle(page);
    await expectRendered(page, '#a');
    expect(log.errors).toEqual([]);
  });
}

test('the Share dialog from the keyboard: a QR code, snippets, Escape closes it and focus comes back', async ({ page }) => {
  await page.goto(FIXTURE);
  const material = page.locator('pbr-material');
  await material.evaluate((el) => {
    (el as unknown as { metallic: number }).metallic = 1;
  });
  const share = material.locator('.tools .share');
  await share.focus();
  await page.keyboard.press('Enter');
  const dialog = material.locator('dialog.share-dialog');
  await expect(dialog).toBeVisible();
  await expect(material.locator('#share-link')).toBeFocused();
  // A QR code: a path of many dark modules (a version-10 code has 57 x 57 modules).
  const modules = await dialog.locator('.share-qr path').evaluate((p) => (p.getAttribute('d')!.match(/M/g) ?? []).length);
  expect(modules).toBeGreaterThan(200);
  expect(await seriousAxeViolations(page)).toEqual([]);
  await page.keyboard.press('Escape');
  await expect(dialog).toBeHidden();
  await expect(share).toBeFocused();
  // The element snippet, put on the page, is the same widget.
  const snippet = await sharedField(page, 'pbr-material', 'element');
  expect(snippet).toMatch(/^<pbr-material .*metallic="1".*roughness="0.7".*><\/pbr-material>$/);
  const same = await page.evaluate((html) => {
    const a = document.querySelector('pbr-material') as unknown as { values: unknown };
    document.querySelector('main')!.insertAdjacentHTML('beforeend', html);
    const b = document.querySelector('main')!.lastElementChild as unknown as { values: unknown };
    return JSON.stringify(a.values) === JSON.stringify(b.values);
  }, snippet);
  expect(same).toBe(true);
});

test('Full screen shows the widget alone, with its controls, and the button brings it back', async ({ page }) => {
  await page.goto(TWO);
  const a = page.locator('#a');
  const button = a.locator('.tools .fullscreen');
  await button.click();
  await expect.poll(() => page.evaluate(() => document.fullscreenElement?.id)).toBe('a');
  await expect(button).toHaveText('Exit full screen');
  await expect(button).toHaveAttribute('aria-pressed', 'true');
  await expect(a.locator('.controls')).toBeVisible();
  await button.click();
  await expect.poll(() => page.evaluate(() => document.fullscreenElement)).toBeNull();
  await expect(button).toHaveText('Full screen');
});
