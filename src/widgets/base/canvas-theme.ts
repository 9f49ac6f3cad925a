/**
 * A widget part that paints something in the colours of the page's canvas theme (a legend's
 * colour bar, the 3D lobe's key, a canvas's CSS backdrop): `apply` runs when the host connects
 * and again whenever the page's mode changes while it is connected. The subscription ends when
 * the host leaves the page, so a removed widget is not kept alive by the page's one observer.
 * The WebGL pictures need nothing of this: the page renderer draws every widget again on a
 * change, and each reads canvasTheme() as it draws.
 */
import type { ReactiveController, ReactiveControllerHost } from '@lit/reactive-element';
import { type CanvasTheme, canvasTheme, onCanvasThemeChange } from '../../gl/core/canvasTheme';

class CanvasThemeFollower implements ReactiveController {
  private unsubscribe: (() => void) | null = null;

  constructor(private readonly apply: (theme: CanvasTheme) => void) {}

  hostConnected(): void {
    this.apply(canvasTheme());
    this.unsubscribe ??= onCanvasThemeChange(this.apply);
  }

  hostDisconnected(): void {
    this.unsubscribe?.();
    this.unsubscribe = null;
  }
}

/** Runs `apply(theme)` when the host connects (now, if it is: Lit's addController does that) and on every change of the page's mode while it is connected. */
export function followCanvasTheme(host: ReactiveControllerHost, apply: (theme: CanvasTheme) => void): void {
  host.addController(new CanvasThemeFollower(apply));
}
