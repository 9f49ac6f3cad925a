/**
 * The widgets on a page that does not play nice (issue 15): ids that are Object.prototype's
 * names, property setters given values no attribute could carry, unknown attributes set and
 * removed after the widget connected, and values far too long to show.
 */
import { expect, test, type Page } from '@playwright/test';
import { captureConsole, expectRendered, waitIdle } from './helpers';

const IDS = ['__proto__', 'constructor', 'toString', 'hasOwnProperty'];
const byId = (id: string) => `[id="${id}"]`;

async function openHostile(page: Page) {
  await page.goto('/tests/e2e/fixtures/hostile.html');
  await waitIdle(page);
}

test('ids named like Object.prototype: every widget draws, the prototype is untouched, widgets added later draw too', async ({ page }) => {
  test.setTimeout(90_000);
  const log = captureConsole(page);
  await openHostile(page);
  // The material, the lobe's 3D view (its polar plot is SVG) and the furnace draw with WebGL.
  for (const [id, key] of [
    ['__proto__', '__proto__'],
    ['constructor', 'constructor-3d'],
    ['toString', 'toString'],
  ] as const) {
    await page.locator(byId(id)).scrollIntoViewIfNeeded();
    await waitIdle(page);
    // Read in the page: a JSON copy of the stats would turn "__proto__" back into the prototype.
    const frames = await page.evaluate((k) => Object.getOwnPropertyDescriptor(window.__pbrRenderer!.stats.perWidget, k)?.value.frames as number, key);
    expect(frames, `stats of ${key}`).toBeGreaterThan(0);
  }
  await expectRendered(page, byId('__proto__'));
  expect(
    await page.evaluate(() =>
      Object.keys(Object.prototype).concat(Object.getOwnPropertyNames(Object.prototype).filter((k) => ['frames', 'drawCalls', 'pictures'].includes(k))),
    ),
  ).toEqual([]);
  // A widget added afterwards still draws: the renderer survived.
  await page.evaluate(() => {
    const m = document.createElement('pbr-material');
    m.id = 'later';
    document.querySelector('main')!.prepend(m);
  });
  await waitIdle(page);
  await expectRendered(page, '#later');
  expect(log.errors).toEqual([]);
});

test('no property setter throws, whatever it is given; what is refused shows on the widget', async ({ page }) => {
  test.setTimeout(90_000);
  const log = captureConsole(page);
  await openHostile(page);
  const thrown = await page.evaluate(() => {
    const values: unknown[] = [
      Symbol('s'),
      10n,
      {},
      [],
      null,
      undefined,
      Number.NaN,
      () => 1,
      Object.create(null),
      {
        toString: () => {
          throw new Error('no');
        },
      },
    ];
    const out: string[] = [];
    for (const el of document.querySelectorAll('main > *')) {
      if (!el.localName.startsWith('pbr-')) continue;
      const names = [...Object.keys((el.constructor as unknown as { schema: object }).schema), 'compare', 'view', 'label', 'controls', 'compact'];
      for (const name of names) {
        for (const v of values) {
          try {
            (el as unknown as Record<string, unknown>)[name] = v;
          } catch (e) {
            out.push(`${el.localName}.${name} = ${typeof v}: ${(e as Error).message}`);
          }
        }
      }
    }
    return out;
  });
  expect(thrown).toEqual([]);
  // The lobe's view got a Symbol last but one: refused with a visible message, not only a warning.
  await page.evaluate(() => {
    (document.getElementById('constructor') as unknown as { view: string }).view = 'sideways';
  });
  await expect(page.locator(byId('constructor')).locator('.messages')).toContainText('view="sideways" is not 2d, 3d or both; showing 2d.');
  expect(log.errors).toEqual([]);
});

test('an unknown attribute set after connecting is reported, and its message goes when it is removed', async ({ page }) => {
  const log = captureConsole(page);
  await openHostile(page);
  for (const id of IDS) {
    const w = page.locator(byId(id));
    await w.evaluate((el) => el.setAttribute('rougness', '0.5'));
    await expect(w.locator('.messages'), `#${id}`).toContainText('rougness is not an attribute of');
    await expect(w.locator('.messages')).toContainText('(did you mean roughness?)');
    await w.evaluate((el) => el.removeAttribute('rougness'));
    await expect(w.locator('.messages'), `#${id}`).toBeHidden();
  }
  expect(log.warnings.filter((m) => m.includes('rougness')).length, 'one console warning per widget').toBe(IDS.length);
});

test('a 100,000-character value is quoted short and wraps: the page gets no wider', async ({ page }) => {
  await page.setViewportSize({ width: 390, height: 800 });
  await openHostile(page);
  const before = await page.evaluate(() => document.documentElement.scrollWidth);
  await page.evaluate(() => {
    const long = 'x'.repeat(100_000);
    for (const el of document.querySelectorAll('main > *')) {
      if (!el.localName.startsWith('pbr-')) continue;
      el.setAttribute('roughness', long);
      el.setAttribute(`z${long}`, '1');
      el.setAttribute('label', long);
    }
  });
  for (const id of IDS) {
    const text = await page.locator(byId(id)).locator('.messages').innerText();
    expect(text, `#${id}`).toContain('(100000 characters)');
    expect(text.length, `#${id}`).toBeLessThan(1000);
  }
  expect(await page.evaluate(() => document.documentElement.scrollWidth)).toBeLessThanOrEqual(before);
});
