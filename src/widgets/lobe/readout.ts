/**
 * What <pbr-lobe> reports and says: the `readout` property's type, the state both views draw
 * from, and the words: the readout line under the plot, the legend entries, the polar plot's
 * title and description, and the 3D canvas's text alternative. Pure text, no DOM.
 */
import { degrees, escapeHtml, sig, signed } from '../../format';
import { describeModel, lobeReadout, RAD_TO_DEG, type LobePlot, type LobeReadout } from '../../plots/lobe-plot';
import { radialAxis } from '../../plots/polar';
import { signedIncidenceAngle, type LobeMesh } from '../../plots/lobe3d';
import { svgEl } from '../base/svg';

export interface LobeElementReadout extends LobeReadout {
  scale: 'linear' | 'log';
  /** [inner, outer] value of the radial axis */
  axis: [number, number];
  compareAttribute: string;
  /** signed slice angle of the followed pick's light direction, degrees */
  pickedLight: number | null;
  messages: string[];
}

/** A view of the lobe (the polar plot, the 3D surface) that renders one LobePlot. */
export interface LobeView {
  render(plot: LobePlot, state: LobeViewState): void;
}

export interface LobeViewState {
  scale: 'linear' | 'log';
  /** signed slice angle of a followed pick's light direction, radians, or null */
  pickedLight: number | null;
}

const UNIT = 'sr⁻¹';

function quantityWords(quantity: LobeReadout['quantity']): string {
  return quantity === 'fr-cos' ? 'f_r cos θl' : 'f_r';
}

/** The readout line under the plot (markup: numbers in <strong>, the model name escaped). */
export function readoutHtml(plot: LobePlot): string {
  const r = lobeReadout(plot);
  const parts = [
    `θv <strong>${degrees(r.theta, 1)}</strong>`,
    `mirror <strong>${degrees(r.mirror, 1)}</strong>`,
    `peak <strong>${degrees(r.main.peak.angle, 1)}</strong> (${sig(r.main.peak.value)} ${UNIT})`,
    `specular peak ${signed(r.main.offSpecular)}° from the mirror`,
  ];
  if (r.main.directionalAlbedo !== null) parts.push(`E(n·v) <strong>${r.main.directionalAlbedo.toFixed(3)}</strong>`);
  let html = parts.join(' · ');
  if (r.compare) {
    html += `<br>${escapeHtml(r.compare.model)}: peak <strong>${degrees(r.compare.peak.angle, 1)}</strong> (${sig(r.compare.peak.value)} ${UNIT})`;
    if (r.compare.directionalAlbedo !== null) html += ` · E(n·v) <strong>${r.compare.directionalAlbedo.toFixed(3)}</strong>`;
  }
  return html;
}

/** The legend of the 2D plot: [curve or ray class, words], in drawing order. */
export function legendItems(plot: LobePlot): [string, string][] {
  const items: [string, string][] = [
    ['curve-total', 'total'],
    ['curve-specular', 'specular'],
    ['curve-diffuse', 'diffuse'],
  ];
  if (plot.compare) {
    items.push(['curve-compare-total', `total, ${describeModel(plot.compare.lobe)}`]);
    items.push(['curve-compare-specular', 'its specular']);
  }
  items.push(['ray-mirror', plot.input.phiDeg === 0 ? 'mirror direction' : 'mirror, projected']);
  items.push(['ray-peak', 'peak of the total']);
  return items;
}

/** The legend's list items: a swatch of each curve's line style and its name. */
export function legendElements(plot: LobePlot): HTMLLIElement[] {
  return legendItems(plot).map(([cls, text]) => {
    const li = document.createElement('li');
    const sw = svgEl('svg', { viewBox: '0 0 30 10', 'aria-hidden': 'true' });
    svgEl('line', { x1: 0, y1: 5, x2: 30, y2: 5, class: `curve ${cls}` }, sw);
    li.append(sw, document.createTextNode(text));
    return li;
  });
}

/** The polar plot's title and description, which follow the state. */
export function polarText(plot: LobePlot, state: LobeViewState): { title: string; desc: string } {
  const r = lobeReadout(plot);
  const where = r.phi === 0 ? 'in the plane of incidence' : `in the slice at φ = ${degrees(r.phi, 0)} from the plane of incidence`;
  const sentences = [
    `Polar plot, ${state.scale} radial scale up to ${sig(radialAxis(state.scale, plot.max, 1).domain[1])} per steradian; the normal points up.`,
    `View direction at ${degrees(r.theta, 1)} from the normal; roughness ${r.roughness.toFixed(2)}, metallic ${r.metallic.toFixed(2)}, albedo ${r.albedoHex}.`,
    `The total peaks at ${degrees(r.main.peak.angle, 1)} with ${sig(r.main.peak.value)} per steradian; the mirror direction${r.phi === 0 ? '' : ' (projected)'} is at ${degrees(r.mirror, 1)}, the specular peak ${signed(r.main.offSpecular)}° from it.`,
  ];
  if (r.main.directionalAlbedo !== null) sentences.push(`Directional albedo E(n·v) = ${r.main.directionalAlbedo.toFixed(3)}.`);
  if (r.compare)
    sentences.push(`Compared with ${r.compare.model}: its total peaks at ${degrees(r.compare.peak.angle, 1)} with ${sig(r.compare.peak.value)} per steradian.`);
  if (state.pickedLight !== null) sentences.push(`The picked light direction is at ${degrees(state.pickedLight * RAD_TO_DEG, 1)}.`);
  return { title: `BRDF lobe: ${quantityWords(r.quantity)} ${where}, ${r.main.model}`, desc: sentences.join(' ') };
}

/** The 3D canvas's text alternative: the lobe, where its peak points, and the camera. */
export function view3dLabel(plot: LobePlot, state: LobeViewState, mesh: LobeMesh, camera: { azimuth: number; elevation: number }): string {
  const r = lobeReadout(plot);
  const d = mesh.peak.direction;
  const inPlane = signedIncidenceAngle(d);
  const where = Number.isNaN(inPlane)
    ? `${degrees(Math.acos(Math.min(1, d[2])) * RAD_TO_DEG, 0)} from the normal at azimuth ${degrees(Math.atan2(d[1], d[0]) * RAD_TO_DEG, 0)}`
    : `${degrees(inPlane * RAD_TO_DEG, 0)} from the normal in the plane of incidence`;
  return (
    `3D BRDF lobe: ${quantityWords(r.quantity)} over the hemisphere, ${state.scale} scale, coloured by value, ${r.main.model}; ` +
    `roughness ${r.roughness.toFixed(2)}, metallic ${r.metallic.toFixed(2)}, view angle ${degrees(r.theta, 1)}; ` +
    `peak toward ${where} with ${sig(mesh.peak.value)} per steradian; arrows show n, v and the mirror direction; ` +
    `camera azimuth ${degrees(camera.azimuth, 0)}, elevation ${degrees(camera.elevation, 0)}.`
  );
}
