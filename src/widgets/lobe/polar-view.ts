/**
 * The 2D polar view of <pbr-lobe>: a static plot SVG (role="img", title and description that
 * follow the state) and an overlay SVG on top holding the focusable handle of v (role="slider"),
 * so the interactive part is not inside the image. Every number comes from the LobePlot
 * (src/plots/lobe-plot.ts, which evaluates src/brdf); this file only draws it.
 */
import { degrees } from '../../format';
import { MAX_VIEW_ANGLE_DEG } from '../../state/lobe';
import { DEG_TO_RAD, type LobePlot } from '../../plots/lobe-plot';
import { LOBE_FRAME, angleTicks, gridArcPath, placeRayLabels, polarPoint, radialAxis, radialPath, type RadialAxis } from '../../plots/polar';
import { setAttrs, svgEl, svgText } from '../base/svg';
import { installThetaKeys, installThetaPointer, type ThetaInput } from './interaction';
import { polarText, type LobeView, type LobeViewState } from './readout';
import { DirectionReadout } from './point-readout';

type CurveName = 'diffuse' | 'specular' | 'total' | 'compareTotal' | 'compareSpecular';
type Part = 'diffuse' | 'specular' | 'total';

/** One part of a curve set as polar points (angle, value). */
function partPoints(samples: LobePlot['main']['samples'], part: Part): { t: number; value: number }[] {
  return samples.map((s) => ({ t: s.t, value: s[part] }));
}

export class PolarLobeView implements LobeView {
  private readonly overlay: SVGSVGElement;
  private readonly title: SVGTitleElement;
  private readonly desc: SVGDescElement;
  private readonly g: {
    grid: SVGGElement;
    arcs: SVGGElement;
    axis: SVGGElement;
    curves: SVGGElement;
    rays: SVGGElement;
    labels: SVGGElement;
  };
  private readonly curve: Record<CurveName, SVGPathElement>;
  private readonly handle: SVGCircleElement;
  private readonly hit: SVGLineElement;
  /** the read-out of the curves toward one direction (hover, tap, keys) */
  readonly directionReadout: DirectionReadout;

  constructor(host: HTMLElement, input: ThetaInput) {
    const F = LOBE_FRAME;
    const viewBox = `0 0 ${F.width} ${F.height}`;
    const plotSvg = svgEl('svg', { class: 'plot', viewBox, role: 'img', 'aria-labelledby': 'plot-title', 'aria-describedby': 'plot-desc' }, host);
    this.title = svgEl('title', { id: 'plot-title' }, plotSvg);
    this.desc = svgEl('desc', { id: 'plot-desc' }, plotSvg);
    const root = svgEl('g', { transform: `translate(${F.cx},${F.cy})` }, plotSvg);
    this.g = {
      grid: svgEl('g', { class: 'grid' }, root),
      arcs: svgEl('g', { class: 'grid radial-ticks' }, root),
      axis: svgEl('g', { class: 'axis' }, root),
      curves: svgEl('g', { class: 'curves' }, root),
      rays: svgEl('g', { class: 'rays' }, root),
      labels: svgEl('g', { class: 'labels' }, root),
    };
    const path = (cls: string) => svgEl('path', { class: `curve ${cls}` }, this.g.curves);
    this.curve = {
      diffuse: path('curve-diffuse'),
      specular: path('curve-specular'),
      compareSpecular: path('curve-compare-specular'),
      compareTotal: path('curve-compare-total'),
      total: path('curve-total'),
    };
    this.drawAngleGrid();

    this.overlay = svgEl('svg', { class: 'overlay', viewBox }, host);
    const og = svgEl('g', { transform: `translate(${F.cx},${F.cy})` }, this.overlay);
    this.hit = svgEl('line', { class: 'hit', x1: 0, y1: 0 }, og);
    this.handle = svgEl(
      'circle',
      {
        class: 'handle',
        r: 9,
        tabindex: 0,
        role: 'slider',
        'aria-label': 'View direction v: angle from the normal',
        'aria-valuemin': 0,
        'aria-valuemax': MAX_VIEW_ANGLE_DEG,
        'aria-orientation': 'horizontal',
      },
      og,
    );
    this.directionReadout = new DirectionReadout(this.overlay, og, host);
    installThetaPointer(this.overlay, this.handle, this.hit, input);
    installThetaKeys(this.handle, input);
  }

  render(plot: LobePlot, state: LobeViewState): void {
    const axis = radialAxis(state.scale, plot.max, LOBE_FRAME.radius);
    this.drawRadialGrid(axis, plot);
    const { main, compare } = plot;
    this.curve.total.setAttribute('d', radialPath(partPoints(main.samples, 'total'), axis));
    this.curve.specular.setAttribute('d', radialPath(partPoints(main.samples, 'specular'), axis));
    this.curve.diffuse.setAttribute('d', radialPath(partPoints(main.samples, 'diffuse'), axis));
    this.curve.compareTotal.setAttribute('d', compare ? radialPath(partPoints(compare.samples, 'total'), axis) : '');
    this.curve.compareSpecular.setAttribute('d', compare ? radialPath(partPoints(compare.samples, 'specular'), axis) : '');
    this.drawRays(plot, axis, state);
    this.directionReadout.render(plot, axis);
    this.updateHandle(plot.input.thetaDeg);
    const text = polarText(plot, state);
    this.title.textContent = text.title;
    this.desc.textContent = text.desc;
  }

  private drawAngleGrid(): void {
    const F = LOBE_FRAME;
    for (const t of angleTicks(F.radius)) {
      svgEl('line', { x1: 0, y1: 0, x2: t.x, y2: t.y, class: t.deg === 0 ? 'normal-spoke' : '' }, this.g.grid);
      if (t.label) {
        svgText(
          t.label.text,
          {
            x: t.label.x,
            y: t.label.y,
            'text-anchor': t.deg < 0 ? 'end' : t.deg > 0 ? 'start' : 'middle',
            'dominant-baseline': t.deg === 0 ? 'auto' : 'middle',
          },
          this.g.grid,
        );
      }
    }
    svgEl('line', { class: 'surface', x1: -F.radius - 12, y1: 0, x2: F.radius + 12, y2: 0 }, this.g.axis);
    svgText('n', { x: 8, y: -F.radius + 14, class: 'label-normal' }, this.g.axis);
  }

  private drawRadialGrid(axis: RadialAxis, plot: LobePlot): void {
    const F = LOBE_FRAME;
    this.g.arcs.replaceChildren();
    for (const t of axis.ticks) {
      const g = svgEl('g', { class: 'radial-tick' }, this.g.arcs);
      svgEl('path', { d: gridArcPath(t.r), class: 'tick-arc' }, g);
      svgText(t.label, { x: t.r, y: 14, 'text-anchor': 'middle', class: 'tick-label' }, g);
    }
    const quantity = plot.input.quantity === 'fr-cos' ? 'f_r cos θl' : 'f_r';
    svgText(`${quantity} (sr⁻¹), ${axis.kind === 'log' ? 'log scale' : 'linear'}`, { x: -F.radius - 12, y: 28, class: 'axis-title' }, this.g.arcs);
  }

  private drawRays(plot: LobePlot, axis: RadialAxis, state: LobeViewState): void {
    const F = LOBE_FRAME;
    this.g.rays.replaceChildren();
    this.g.labels.replaceChildren();
    const ray = (t: number, r: number, cls: string) => {
      const [x, y] = polarPoint(t, r);
      return svgEl('line', { x1: 0, y1: 0, x2: x, y2: y, class: `ray ${cls}` }, this.g.rays);
    };
    const label = (t: number, r: number, text: string, cls: string) => {
      const [x, y] = polarPoint(t, r);
      svgText(text, { x, y, class: cls, 'text-anchor': t < -0.05 ? 'end' : t > 0.05 ? 'start' : 'middle' }, this.g.labels);
    };
    const thetaV = plot.input.thetaDeg * DEG_TO_RAD;
    const near = F.radius + 36; // outside the angle labels (radius + 14)
    const peak = plot.main.peak;
    ray(-thetaV, F.radius, 'ray-view');
    ray(plot.mirror, F.radius, 'ray-mirror');
    ray(peak.t, F.radius, 'ray-peak');
    // v, mirror and peak: labels of rays close together share a row instead of overprinting.
    const rays = [
      { t: -thetaV, text: 'v', cls: 'label-view' },
      { t: plot.mirror, text: 'mirror', cls: 'label-mirror' },
      { t: peak.t, text: 'peak', cls: 'label-peak' },
    ];
    const placed = placeRayLabels(rays, near, -F.cx, F.width - F.cx);
    rays.forEach((r, i) => {
      const p = placed[i]!;
      svgText(r.text, { x: p.x, y: p.y, class: r.cls, 'text-anchor': p.anchor }, this.g.labels);
    });
    const [px, py] = polarPoint(peak.t, axis.toRadius(peak.value));
    svgEl('circle', { cx: px, cy: py, r: 4, class: 'dot-peak' }, this.g.labels);
    if (plot.compare) ray(plot.compare.peak.t, F.radius, 'ray-compare-peak');
    if (state.pickedLight !== null) {
      ray(state.pickedLight, F.radius, 'ray-light');
      label(state.pickedLight, F.radius + 62, 'l (picked)', 'label-light');
    }
  }

  private updateHandle(thetaDeg: number): void {
    const [x, y] = polarPoint(-thetaDeg * DEG_TO_RAD, LOBE_FRAME.radius);
    setAttrs(this.handle, { cx: x, cy: y, 'aria-valuenow': thetaDeg, 'aria-valuetext': `${degrees(thetaDeg, 1)} from the normal` });
    setAttrs(this.hit, { x2: x, y2: y });
  }
}
