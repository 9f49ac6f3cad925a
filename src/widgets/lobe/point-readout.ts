/**
 * The direction read-out of <pbr-lobe>'s polar plot: what the curves are worth toward one
 * direction l of the slice. Hovering the plot shows it at the pointer's angle; a tap or click pins
 * it (a second one elsewhere moves it, a tap outside or Escape clears it); on the focused plot (a
 * slider) the arrow keys move it by 1° (Page keys 10°, Home and End to the horizons). It is drawn
 * in the overlay (a ray and a dot on each curve, not part of the exported image) and written in a
 * live line under the plot. Values are the model's own at that angle (src/plots/lobe.ts), not
 * read off the drawn samples.
 */
import { degrees, sig } from '../../format';
import { DEG_TO_RAD, RAD_TO_DEG, type LobePlot } from '../../plots/lobe-plot';
import { lobeAtAngle } from '../../plots/lobe';
import { LOBE_FRAME, polarPoint, type RadialAxis } from '../../plots/polar';
import { setAttrs, svgEl, svgPoint } from '../base/svg';
import { installPinnedCursor } from '../energy/interaction';

/** The read-out's angle range (degrees from the normal, negative on the view's side). */
const HORIZON_DEG = 90;
/** Degrees per arrow key, and per Page key. */
const KEY_STEP_DEG = 1;
const PAGE_STEP_DEG = 10;

const KEY_MOVES: Readonly<Record<string, (deg: number) => number>> = {
  ArrowRight: (d) => d + KEY_STEP_DEG,
  ArrowUp: (d) => d + KEY_STEP_DEG,
  ArrowLeft: (d) => d - KEY_STEP_DEG,
  ArrowDown: (d) => d - KEY_STEP_DEG,
  PageUp: (d) => d + PAGE_STEP_DEG,
  PageDown: (d) => d - PAGE_STEP_DEG,
  Home: () => -HORIZON_DEG,
  End: () => HORIZON_DEG,
};

/** The curves the read-out names, with the class of the dot it puts on each. */
const PARTS = [
  { part: 'total', name: 'total', cls: 'dot-total' },
  { part: 'specular', name: 'specular', cls: 'dot-specular' },
  { part: 'diffuse', name: 'diffuse', cls: 'dot-diffuse' },
] as const;

/** The read-out sentence at `deg` (plain text: it is also the live region's). */
export function directionReadoutText(plot: LobePlot, deg: number): string {
  const t = deg * DEG_TO_RAD;
  const v = lobeAtAngle(plot.main.params, t);
  const parts = PARTS.map((p) => `${p.name} ${sig(v[p.part])}`);
  if (plot.compare) parts.push(`compared total ${sig(lobeAtAngle(plot.compare.params, t).total)}`);
  return `Toward θl = ${degrees(deg, 0)}: ${parts.join(' · ')} sr⁻¹`;
}

export class DirectionReadout {
  private readonly target: SVGPathElement;
  private readonly marks: SVGGElement;
  private readonly line: HTMLParagraphElement;
  private plot: LobePlot | null = null;
  private axis: RadialAxis | null = null;
  /** the read-out's angle (degrees), or null while none is shown */
  private deg: number | null = null;

  /**
   * `group` is the overlay's group centred on the plot's origin (the target goes first in it, so
   * the handle of v stays on top); the read-out line goes right after `host`.
   */
  constructor(
    private readonly overlay: SVGSVGElement,
    group: SVGGElement,
    host: HTMLElement,
  ) {
    const r = LOBE_FRAME.radius + 14;
    this.target = svgEl('path', {
      class: 'readout-target',
      d: `M ${-r} 0 A ${r} ${r} 0 0 1 ${r} 0 Z`,
      tabindex: 0,
      role: 'slider',
      'aria-label': 'Read-out direction θl: angle from the normal',
      'aria-valuemin': -HORIZON_DEG,
      'aria-valuemax': HORIZON_DEG,
      'aria-orientation': 'horizontal',
      'aria-valuetext': 'none: hover, tap or use the arrow keys',
    });
    group.prepend(this.target);
    this.marks = svgEl('g', { class: 'readout-marks' });
    group.prepend(this.marks);
    this.line = document.createElement('p');
    this.line.className = 'point-readout';
    this.line.setAttribute('aria-live', 'polite');
    host.after(this.line);
    installPinnedCursor(this.target, {
      pointTo: (x, y) => this.pointTo(x, y),
      key: (key) => {
        const move = KEY_MOVES[key];
        if (!move || !this.plot) return false;
        this.show(move(this.deg ?? Math.round(this.plot.mirror * RAD_TO_DEG)));
        return true;
      },
      setPinned: (pinned) => {
        this.target.classList.toggle('pinned', pinned);
        if (!pinned) this.show(null);
      },
      left: () => this.show(null),
    });
  }

  /** The read-out's angle in degrees (null: none shown). */
  get angle(): number | null {
    return this.deg;
  }

  /** Redraw at the same angle for a new plot. */
  render(plot: LobePlot, axis: RadialAxis): void {
    this.plot = plot;
    this.axis = axis;
    this.show(this.deg);
  }

  private pointTo(clientX: number, clientY: number): boolean {
    const p = svgPoint(this.overlay, clientX, clientY);
    if (!p) return false;
    const t = Math.atan2(p.x - LOBE_FRAME.cx, LOBE_FRAME.cy - p.y);
    this.show(Math.round(t * RAD_TO_DEG));
    return true;
  }

  private show(deg: number | null): void {
    this.marks.replaceChildren();
    const plot = this.plot;
    const axis = this.axis;
    this.deg = deg === null ? null : Math.min(HORIZON_DEG, Math.max(-HORIZON_DEG, deg));
    if (this.deg === null || !plot || !axis) {
      this.line.textContent = '';
      setAttrs(this.target, { 'aria-valuetext': 'none: hover, tap or use the arrow keys' });
      this.target.removeAttribute('aria-valuenow');
      return;
    }
    const t = this.deg * DEG_TO_RAD;
    const [x, y] = polarPoint(t, LOBE_FRAME.radius);
    svgEl('line', { class: 'readout-ray', x1: 0, y1: 0, x2: x, y2: y }, this.marks);
    const v = lobeAtAngle(plot.main.params, t);
    for (const p of PARTS) {
      const [px, py] = polarPoint(t, axis.toRadius(v[p.part]));
      svgEl('circle', { class: `readout-dot ${p.cls}`, cx: px, cy: py, r: 3.5 }, this.marks);
    }
    const text = directionReadoutText(plot, this.deg);
    this.line.textContent = text;
    setAttrs(this.target, { 'aria-valuenow': this.deg, 'aria-valuetext': text });
  }
}
