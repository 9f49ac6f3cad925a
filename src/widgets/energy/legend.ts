/** The legend of <pbr-energy>'s plots, and the curve classes it shares with them (../base/plots.css). */
import { ENERGY_GEOMETRIES, energyKeys, type EnergyCurveKey } from '../../plots/energy';
import { svgEl } from '../base/svg';
import { curveName } from './readout';

/** `curve model-<i>` (colour by geometry), `ms` (dashed: compensated), `highlight` (thick). */
export function curveClass(k: EnergyCurveKey, highlight: boolean): string {
  const i = ENERGY_GEOMETRIES.indexOf(k.geometry);
  return `curve model-${i}${k.multiScatter ? ' ms' : ''}${highlight ? ' highlight' : ''}`;
}

/** One legend entry: a 30 x 10 swatch drawn by `swatch`, then the words. */
function legendItem(text: string, swatch: (svg: SVGSVGElement) => void): HTMLLIElement {
  const li = document.createElement('li');
  const sw = svgEl('svg', { viewBox: '0 0 30 10', 'aria-hidden': 'true' });
  swatch(sw);
  li.append(sw, document.createTextNode(text));
  return li;
}

/** The legend's entries: each curve, then the shaded lost energy. */
export function legendItems(): HTMLLIElement[] {
  return [
    ...energyKeys().map((k) =>
      legendItem(curveName(k), (sw) => {
        svgEl('line', { x1: 0, y1: 5, x2: 30, y2: 5, class: curveClass(k, false) }, sw);
      }),
    ),
    legendItem('lost energy 1 − E (highlighted model)', (sw) => {
      svgEl('rect', { x: 0, y: 0, width: 30, height: 10, class: 'lost' }, sw);
    }),
  ];
}
