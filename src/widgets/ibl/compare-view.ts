/**
 * The comparison of <pbr-ibl>: the split view (any pair of split sum, ground truth and
 * three.js, divided by a line the reader moves), the heat map of |split sum − ground truth| (or
 * three.js's) on one shared scale, the three images side by side, and the error table.
 */
import type { ReactiveControllerHost } from '@lit/reactive-element';
import { heatRampCss } from '../../gl/ibl/constants';
import { followCanvasTheme } from '../base/canvas-theme';
import type { ComparisonState } from '../../gl/ibl/comparison';
import type { ImagePair } from '../../gl/ibl/display';
import type { IblEngine } from '../../gl/ibl/engine';
import { errorRows, imageWord, pending, sceneWords } from './readout';
import { COMPARISON_VIEWS, type DrawFrame, type IblContext, type IblViews, type ViewKind } from './views';

type Image = 'split-sum' | 'ground-truth' | 'three';

/** The pair of comparison textures A | B, as the display pass reads them. */
function imagePair(e: IblEngine, a: Image, b: Image): ImagePair {
  const t = e.targets;
  const gtScale = 1 / Math.max(1, e.state.groundTruthSamples);
  const image = (which: Image) =>
    which === 'split-sum'
      ? { tex: t.splitSum.texture, scale: 1 }
      : which === 'three'
        ? { tex: t.three.texture, scale: 1 }
        : { tex: t.groundTruth.texture, scale: gtScale };
  const A = image(a);
  const B = image(b);
  return { a: A.tex, scaleA: A.scale, b: B.tex, scaleB: B.scale, mask: t.splitSum.texture };
}

export class CompareView {
  private readonly els: {
    splitCaption: HTMLElement;
    heatCaption: HTMLElement;
    threeCaption: HTMLElement;
    errors: HTMLElement;
    errorsCaption: HTMLElement;
    legendMax: HTMLElement;
  };

  constructor(
    root: ShadowRoot,
    private readonly views: IblViews,
    private readonly ctx: IblContext,
  ) {
    const q = (sel: string) => root.querySelector<HTMLElement>(sel)!;
    this.els = {
      splitCaption: q('.main figcaption .what'),
      heatCaption: q('.heat figcaption .what'),
      threeCaption: q('.three-caption'),
      errors: q('.errors tbody'),
      errorsCaption: q('.errors caption'),
      legendMax: q('.legend .max'),
    };
    const bar = q('.legend .bar');
    // The shadow root's host is the <pbr-ibl> element, a Lit element.
    followCanvasTheme(root.host as unknown as ReactiveControllerHost, (theme) => (bar.style.background = heatRampCss(theme.error)));
    for (const kind of COMPARISON_VIEWS) {
      views.add(kind, root.querySelector<HTMLCanvasElement>(`canvas[data-view="${kind}"]`)!, (k, f) => this.draw(k, f));
    }
  }

  /** Draw one of the comparison views (the engine is ready). */
  draw(kind: ViewKind, { renderer, display: d, engine: e, params: p, options: o }: DrawFrame): void {
    const threeReady = e.targets.threeReady;
    switch (kind) {
      case 'split': {
        const [a, b] = p.compare.split('/') as ['split-sum' | 'three', 'ground-truth' | 'three'];
        if (p.compare.includes('three') && !threeReady) d.drawBlank(renderer);
        else d.drawCompare(renderer, o, imagePair(e, a, b), p.split / 100);
        return;
      }
      case 'heat':
        if (p.difference === 'three' && !threeReady) d.drawBlank(renderer);
        else d.drawHeat(renderer, o, imagePair(e, p.difference === 'three' ? 'three' : 'split-sum', 'ground-truth'), e.state.heatMax);
        return;
      default: {
        const image = kind as Image;
        if (image === 'three' && !threeReady) d.drawBlank(renderer);
        else d.drawCompare(renderer, o, imagePair(e, image, image), 1);
      }
    }
  }

  /** The error table, its caption and the heat map's scale. */
  renderErrors(): void {
    const st = this.ctx.engine?.state;
    this.els.errors.replaceChildren(
      ...errorRows(st?.modes ?? []).map(({ mode, cells: [name, ...numbers] }) => {
        const tr = document.createElement('tr');
        tr.dataset.mode = mode;
        const th = document.createElement('th');
        th.scope = 'row';
        th.textContent = name;
        tr.append(
          th,
          ...numbers.map((v) => {
            const td = document.createElement('td');
            td.textContent = v;
            return td;
          }),
        );
        return tr;
      }),
    );
    this.els.errorsCaption.textContent = errorsCaption(st);
    this.els.legendMax.textContent = pending(st?.heatMax ?? NaN);
  }

  /** The captions and text alternatives (`label`: the widget's own, read first on the split view). */
  describe(label: string | null): void {
    const p = this.ctx.params;
    const e = this.ctx.engine;
    const st = e?.state;
    const scene = sceneWords(p);
    const [a, b] = p.compare.split('/');
    this.els.splitCaption.textContent = `${imageWord(a)} | ${imageWord(b)}`;
    this.els.heatCaption.textContent = p.difference === 'three' ? '|three.js − ground truth|' : '|split sum − ground truth|';
    const samples = `${st?.groundTruthSamples ?? 0} of ${p.groundTruthSamples} ground-truth samples`;
    const v = this.views;
    v.label(
      'split',
      `${label ? `${label}. ` : ''}${scene}. Left of the line at ${p.split}%: ${imageWord(a)}; right: ${imageWord(b)} (${samples}). Arrow keys move the line.`,
    );
    v.label('heat', `Heat map of ${this.els.heatCaption.textContent} over the surface; the brightest colour is ${pending(st?.heatMax ?? NaN)} or more.`);
    v.label('split-sum', `${scene}, shaded by the split sum.`);
    v.label('ground-truth', `${scene}, the Monte Carlo ground truth (${samples}).`);
    v.label('three', `${scene}, shaded by three.js MeshStandardMaterial with PMREMGenerator.`);
    this.els.threeCaption.textContent = e?.targets.threeReady ? 'three.js MeshStandardMaterial + PMREM' : 'three.js (waiting for its PMREM)';
  }
}

function errorsCaption(st: ComparisonState | undefined): string {
  const n = st?.pixels ?? 0;
  return n
    ? `Error against the ground truth, linear radiance, over the same ${n} pixels (mean ${pending(st?.groundTruthMean ?? NaN)}; ${st?.groundTruthSamples} samples per pixel)`
    : 'Error against the ground truth (waiting for the images)';
}
