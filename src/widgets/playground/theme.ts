/**
 * The playground's DOM parts drawn in the canvas theme's colours (src/gl/core/canvasTheme.ts):
 * the canvas's backdrop until the first picture, and the difference scale's bar (the error map
 * the composite draws the difference in, shaders/playground/composite.frag).
 */
import type { ReactiveControllerHost } from '@lit/reactive-element';
import { colorMapCss } from '../../color/colorMaps';
import { followCanvasTheme } from '../base/canvas-theme';

export function paintInCanvasTheme(host: ReactiveControllerHost, canvas: HTMLElement, scaleBar: HTMLElement): void {
  followCanvasTheme(host, (theme) => {
    canvas.style.background = theme.background;
    scaleBar.style.background = colorMapCss(theme.error);
  });
}
