/** Shared steps of the <pbr-ibl> specs: open the fixture with parameters, wait, read the images. */
import type { Page } from '@playwright/test';
import { readoutOf } from './index';
import type { ComparisonImages, IblReadout } from '../../../src/widgets/ibl/element';

/** The fixture page with one <pbr-ibl id="ibl">, its attributes from `params`. */
export async function openIbl(page: Page, params: Record<string, string | number>): Promise<void> {
  const q = new URLSearchParams(Object.entries(params).map(([k, v]) => [k, String(v)]));
  await page.goto(`/tests/e2e/fixtures/ibl-one.html?${q}`);
}

/** Wait until the ground truth has converged and the page's renderer is idle. */
export async function waitConverged(page: Page, selector = '#ibl', timeout = 170_000): Promise<IblReadout> {
  await page.waitForFunction(
    (sel) => (document.querySelector(sel) as (HTMLElement & { readout: IblReadout }) | null)?.readout.status === 'converged',
    selector,
    { timeout },
  );
  await page.evaluate(() => window.__pbrRenderer!.idle());
  return readout(page, selector);
}

export async function readout(page: Page, selector = '#ibl'): Promise<IblReadout> {
  return readoutOf<IblReadout>(page, selector);
}

export async function images(page: Page, selector = '#ibl'): Promise<ComparisonImages> {
  return page.evaluate((sel) => (document.querySelector(sel) as HTMLElement & { comparisonImages(): ComparisonImages | null }).comparisonImages()!, selector);
}

/** Values of one channel-triple image over the masked pixels, flattened. */
export function maskedValues(im: ComparisonImages, image: number[]): number[] {
  const out: number[] = [];
  im.mask.forEach((m, k) => {
    if (m) out.push(image[3 * k]!, image[3 * k + 1]!, image[3 * k + 2]!);
  });
  return out;
}
