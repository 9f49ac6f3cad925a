/** Tolerance bookkeeping and the shared probe page for the GPU-vs-TS specs. */
import { test, type Page } from '@playwright/test';

/**
 * GLSL vs TS tolerance: 1e-3 relative, or 1e-6 absolute where the reference is below 1e-3
 * (a relative bound means nothing for values that are zero in exact arithmetic, e.g. the
 * Fresnel-weighted diffuse of a white metal). fp32 carries 6e-8 relative per operation; the
 * chains here are ~50 operations deep and mostly well conditioned (tests show ~1e-5), so 1e-3
 * leaves room for a GPU's approximate sqrt / inversesqrt / division while still failing on any
 * formulation error (a wrong term, a cancelling form, a table read off by a texel).
 */
export const RELATIVE_TOLERANCE = 1e-3;
export const ABSOLUTE_TOLERANCE = 1e-6;

export function errorRatio(gpu: number, ref: number): number {
  if (!Number.isFinite(gpu)) return Infinity;
  return Math.abs(gpu - ref) / Math.max(RELATIVE_TOLERANCE * Math.abs(ref), ABSOLUTE_TOLERANCE);
}

export interface Worst<T> {
  ratio: number;
  what: string;
  item?: T;
  gpu?: number;
  ref?: number;
}

export class WorstTracker<T> {
  readonly byKey = new Map<string, Worst<T>>();
  note(key: string, what: string, gpu: number, ref: number, item: T): void {
    const ratio = errorRatio(gpu, ref);
    const w = this.byKey.get(key);
    if (!w || ratio > w.ratio || (Number.isNaN(ratio) && !Number.isNaN(w.ratio))) this.byKey.set(key, { ratio, what, item, gpu, ref });
  }
  worst(): Worst<T> {
    let out: Worst<T> = { ratio: 0, what: '' };
    for (const w of this.byKey.values()) if (!(w.ratio <= out.ratio)) out = w;
    return out;
  }
  summary(): string {
    return [...this.byKey].map(([k, w]) => `${k} ${w.ratio.toFixed(3)}`).join(', ');
  }
}

/**
 * Replace Vite's dev client in a test page by an inert module with the same exports, so that
 * edits elsewhere in the tree (HMR updates, the lesson plugin's full reloads) cannot re-run or
 * reload a page while a spec is measuring it. The GPU pages use no CSS and no HMR of their own;
 * a missing export would fail the page's module load loudly, not silently.
 */
export async function freezeDevClient(page: Page): Promise<void> {
  await page.route('**/@vite/client', (route) =>
    route.fulfill({
      contentType: 'text/javascript',
      body: [
        'export const createHotContext = () => undefined;',
        'export const injectQuery = (url) => url;',
        'export const updateStyle = () => {};',
        'export const removeStyle = () => {};',
        'export class ErrorOverlay {}',
      ].join('\n'),
    }),
  );
}

export async function openProbe(page: Page): Promise<void> {
  await freezeDevClient(page);
  await page.goto('/tests/gpu/probe.html');
  await page.waitForFunction(() => document.body.dataset.probe === 'ready');
}

/**
 * One probe page for all the tests of the calling spec file, which then run serially in it:
 * opened once before them (openProbe), closed after. Call at the top level of a spec; returns
 * the page, for use inside the tests.
 */
export function useSerialProbePage(): () => Page {
  let page: Page | undefined;
  test.describe.configure({ mode: 'serial' });
  test.beforeAll(async ({ browser }) => {
    page = await browser.newPage();
    await openProbe(page);
  });
  test.afterAll(async () => page?.close());
  return () => {
    if (!page) throw new Error('the probe page is not open: use it inside a test');
    return page;
  };
}
