/**
 * The heat map's legend under <pbr-furnace>'s picture: the colour bar of |1 − L| on its log
 * scale (src/gl/furnace/heatmap.ts, the same stops the display shader uses) and its ticks.
 * Shown only while the view is the heat map.
 */
import type { ReactiveControllerHost } from '@lit/reactive-element';
import { heatGradientCss, heatTicks } from '../../gl/furnace/heatmap';
import { followCanvasTheme } from '../base/canvas-theme';
import type { FurnaceViewMode } from '../../gl/furnace/view';

/** Fill the legend's box (once); its colour bar follows the page's canvas theme while `host` is on the page. */
export function buildLegend(legend: HTMLElement, host: ReactiveControllerHost): void {
  const bar = document.createElement('div');
  bar.className = 'bar';
  followCanvasTheme(host, (theme) => (bar.style.background = heatGradientCss(theme.heat)));
  const ticks = document.createElement('div');
  ticks.className = 'ticks';
  for (const t of heatTicks()) {
    const span = document.createElement('span');
    span.textContent = t.label;
    span.style.left = `${(100 * t.position).toFixed(1)}%`;
    ticks.append(span);
  }
  const title = document.createElement('p');
  title.textContent = '|1 − L| per pixel (log scale): dark = all the light reflected, bright = energy lost or created';
  legend.append(title, bar, ticks);
}

/** The legend shows with the heat map only. */
export function showLegend(legend: HTMLElement, view: FurnaceViewMode): void {
  legend.hidden = view !== 'heat-map';
}
