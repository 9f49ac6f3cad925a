/** Shared helpers for the e2e specs: console capture, renderer stats, canvas pixels, contexts. */
import { DEFAULT_CANVAS_THEME } from '../../../src/gl/core/canvasTheme';
import { expect, type Page } from '@playwright/test';
import { createRequire } from 'node:module';
import type { RendererStats } from '../../../src/gl/core/renderer';

export interface ConsoleLog {
  errors: string[];
  warnings: string[];
}

/** Collect console errors (and uncaught exceptions) and warnings from the moment of the call. */
export function captureConsole(page: Page): ConsoleLog {
  const log: ConsoleLog = { errors: [], warnings: [] };
  page.on('console', (m) => {
    if (m.type() === 'error') log.errors.push(m.text());
    else if (m.type() === 'warning' && !/GL Driver Message|GPU stall/.test(m.text())) log.warnings.push(m.text());
  });
  page.on('pageerror', (e) => log.errors.push(`pageerror: ${e.message}`));
  return log;
}

/**
 * Count WebGL contexts and context losses on every canvas, HTML or offscreen, before any page
 * script runs. `window.__ctx = { webgl, twod, lost }`: webgl counts distinct canvases that got
 * a WebGL (1 or 2) context, so asking twice for the same one counts once.
 */
export async function countContexts(page: Page): Promise<void> {
  await page.addInitScript(() => {
    const stats = { webgl: 0, twod: 0, lost: 0 };
    (window as unknown as { __ctx: typeof stats }).__ctx = stats;
    const seen = new WeakSet<object>();
    const wrap = (proto: { getContext: (...a: unknown[]) => unknown }) => {
      const original = proto.getContext;
      proto.getContext = function (this: EventTarget, type: unknown, ...rest: unknown[]) {
        const ctx = original.call(this, type, ...rest);
        if (ctx && !seen.has(this)) {
          if (type === 'webgl' || type === 'webgl2' || type === 'experimental-webgl') {
            seen.add(this);
            stats.webgl++;
            this.addEventListener('webglcontextlost', () => stats.lost++);
          } else if (type === '2d') {
            seen.add(this);
            stats.twod++;
          }
        }
        return ctx;
      };
    };
    wrap(HTMLCanvasElement.prototype as never);
    if (typeof OffscreenCanvas !== 'undefined') wrap(OffscreenCanvas.prototype as never);
  });
}

export async function contextCounts(page: Page): Promise<{ webgl: number; twod: number; lost: number }> {
  return page.evaluate(() => (window as unknown as { __ctx: { webgl: number; twod: number; lost: number } }).__ctx);
}

/** The page renderer's counters (window.__pbrRenderer.stats), as src/gl/core/renderer.ts defines them. */
export type Stats = RendererStats;

/** Wait until the page's renderer exists and has drawn everything in view that was dirty. */
export async function waitIdle(page: Page): Promise<Stats> {
  await page.waitForFunction(() => window.__pbrRenderer !== undefined);
  await page.evaluate(() => window.__pbrRenderer!.idle());
  return stats(page);
}

export async function stats(page: Page): Promise<Stats> {
  return page.evaluate(() => JSON.parse(JSON.stringify(window.__pbrRenderer!.stats)) as Stats);
}

export interface PixelSummary {
  width: number;
  height: number;
  /** Fraction of pixels that differ from the canvas background by more than 8/255 in a channel. */
  nonBackground: number;
  /** FNV-1a hash of the RGB bytes, to compare two renders exactly. */
  hash: number;
}

/** Read a widget's 2D canvas (inside its shadow root) and summarise it. */
export async function canvasPixels(page: Page, widgetSelector: string): Promise<PixelSummary> {
  return page.evaluate(
    ([sel, background]) => {
      const el = document.querySelector(sel);
      const canvas = el?.shadowRoot?.querySelector('canvas');
      if (!canvas) throw new Error(`no canvas in ${sel}`);
      const ctx = canvas.getContext('2d')!;
      const { data, width, height } = ctx.getImageData(0, 0, canvas.width, canvas.height);
      // The canvas backdrop of the default mode (src/gl/core/canvasTheme.ts).
      const n = Number.parseInt(background.slice(1), 16);
      const bg = [(n >> 16) & 255, (n >> 8) & 255, n & 255];
      let differ = 0;
      let hash = 2166136261;
      for (let i = 0; i < data.length; i += 4) {
        if (Math.abs(data[i]! - bg[0]!) > 8 || Math.abs(data[i + 1]! - bg[1]!) > 8 || Math.abs(data[i + 2]! - bg[2]!) > 8) differ++;
        for (let c = 0; c < 3; c++) hash = Math.imul(hash ^ data[i + c]!, 16777619); // FNV-1a over RGB
      }
      return { width, height, nonBackground: differ / (width * height), hash: hash >>> 0 };
    },
    [widgetSelector, DEFAULT_CANVAS_THEME.background] as const,
  );
}

/**
 * A lit sphere covers about pi * 0.85^2 / 4 = 57% of its square canvas (src/gl/material/view.ts:
 * the camera frames the sphere at 85% of the view); its unlit side is near black, which also
 * differs from the background. 25% is far below that and far above an empty canvas (0%).
 */
export const NON_BLANK_FRACTION = 0.25;

export async function expectRendered(page: Page, widgetSelector: string): Promise<PixelSummary> {
  const px = await canvasPixels(page, widgetSelector);
  expect(px.width, `${widgetSelector} has a backing store`).toBeGreaterThan(0);
  expect(px.nonBackground, `${widgetSelector} shows a surface`).toBeGreaterThan(NON_BLANK_FRACTION);
  return px;
}

const require = createRequire(import.meta.url);

/** Run axe-core on the page; return the serious and critical violations. */
export async function seriousAxeViolations(page: Page): Promise<{ id: string; impact: string; help: string; nodes: string[] }[]> {
  await page.addScriptTag({ path: require.resolve('axe-core/axe.min.js') });
  return page.evaluate(async () => {
    const axe = (
      window as unknown as {
        axe: { run: (ctx: Document, opts: object) => Promise<{ violations: { id: string; impact: string; help: string; nodes: { target: string[] }[] }[] }> };
      }
    ).axe;
    const result = await axe.run(document, { resultTypes: ['violations'] });
    return result.violations
      .filter((v) => v.impact === 'serious' || v.impact === 'critical')
      .map((v) => ({ id: v.id, impact: v.impact, help: v.help, nodes: v.nodes.map((n) => n.target.join(' ')) }));
  });
}

/** A widget's `readout` property, as plain data (what a test compares). */
export async function readoutOf<T>(page: Page, selector: string): Promise<T> {
  return page.evaluate((s) => JSON.parse(JSON.stringify((document.querySelector(s) as unknown as { readout: unknown }).readout)), selector);
}
