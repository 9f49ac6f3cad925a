/** The stylesheets widgets adopt: the shared one first, then the widget's own CSS file. */
import { unsafeCSS, type CSSResult } from '@lit/reactive-element';
import WIDGET_CSS from './widget.css?inline';
import PLOTS_CSS from './plots.css?inline';
import TOOLS_CSS from './tools.css?inline';

/** Rules every widget shares (./widget.css), and its tools row and share dialog (./tools.css). */
export const WIDGET_STYLES: CSSResult = unsafeCSS(`${WIDGET_CSS}\n${TOOLS_CSS}`);
/** The plot widgets' shared look: curves, axes, legend, panel (./plots.css). */
export const PLOT_STYLES: CSSResult = unsafeCSS(PLOTS_CSS);

/** A widget's own CSS file (imported with `?inline`) as a stylesheet Lit adopts. */
export function widgetStyles(...css: string[]): CSSResult[] {
  return [WIDGET_STYLES, ...css.map((c) => unsafeCSS(c))];
}
