/**
 * What <pbr-energy> reports: the `readout` property's types, the curves' names, and the text it
 * shows (the headline, a panel's cursor sentence and value table, the coinciding-curves note).
 * Every string placed as markup here is built from the schema's validated values and numbers;
 * the names are escaped all the same.
 */
import type { GeometryModel } from '../../brdf';
import type { EnergyValues } from '../../state/energy';
import { ENERGY_GEOMETRIES, energyKeys, type EnergyCurveKey, type EnergyHeadline, type EnergyPoint } from '../../plots/energy';
import { escapeHtml, percent } from '../../format';

/** The two plots: E(n·v) at one roughness, and E_avg against roughness. */
export type PanelId = 'albedo' | 'average';

export interface EnergyCurveReadout extends EnergyCurveKey {
  name: string;
  points: EnergyPoint[];
}

export interface CursorReadout {
  /** n·v (albedo panel) or roughness (average panel) of the node under the cursor */
  x: number;
  values: (EnergyCurveKey & { name: string; y: number })[];
}

export interface EnergyReadout {
  roughness: number;
  geometry: GeometryModel;
  multiScatter: boolean;
  view: EnergyValues['view'];
  /** the highlighted geometry at `roughness`: single scattering and compensated */
  single: EnergyHeadline;
  compensated: EnergyHeadline;
  /** 1 - ln 2, the exact single-scatter E(1) at roughness 1 (shown beside the computed value) */
  oneMinusLn2: number;
  albedo: EnergyCurveReadout[];
  average: EnergyCurveReadout[];
  cursor: Record<PanelId, CursorReadout | null>;
  complete: boolean;
  messages: string[];
}

export const GEOMETRY_NAMES: Readonly<Record<GeometryModel, string>> = {
  'schlick-ggx': 'Schlick-GGX',
  'smith-separable': 'separable Smith',
  'smith-height-correlated': 'height-correlated Smith',
};

export function curveName(key: EnergyCurveKey): string {
  return `${GEOMETRY_NAMES[key.geometry]}${key.multiScatter ? ', compensated' : ''}`;
}

/** A curve's key in the curve maps and its `data-curve` attribute: `geometry/ss` or `geometry/ms`. */
export const keyId = (k: EnergyCurveKey): string => `${k.geometry}/${k.multiScatter ? 'ms' : 'ss'}`;

/**
 * The headline sentence (markup): the highlighted model's energy, single and compensated, for
 * what `view` shows: facing the viewer, E(n·v = 1), on the albedo plot; the cosine-weighted
 * average E_avg on the average plot; both when both plots are shown.
 */
export function headlineHtml(single: EnergyHeadline, compensated: EnergyHeadline, view: EnergyValues['view']): string {
  const r = single.roughness;
  const exact = r === 1 ? ` (at roughness 1 the exact value is 1 − ln 2 = ${percent(1 - Math.LN2, 2)})` : '';
  const subject = `A white metal (F = 1) at roughness <strong>${r.toFixed(2)}</strong>, ${escapeHtml(GEOMETRY_NAMES[single.geometry])}, single scattering`;
  const kulla = 'With multiple-scattering compensation (Kulla and Conty 2017)';
  const facing = `<strong class="facing">${percent(single.facing)}</strong>`;
  const average = `<strong class="average">${percent(single.average)}</strong>`;
  const msFacing = `<strong class="ms-facing">${percent(compensated.facing)}</strong>`;
  const msAverage = `<strong class="ms-average">${percent(compensated.average)}</strong>`;
  if (view === 'albedo') {
    return (
      `${subject}: facing the viewer, its directional albedo E(n·v = 1) is ${facing}${exact}; ` +
      `<strong class="lost">${percent(single.lostFacing)}</strong> of the light is lost. ${kulla}: ${msFacing}.`
    );
  }
  if (view === 'average') {
    return (
      `${subject}: its average albedo E_avg (cosine-weighted over view directions) is ${average}; ` +
      `<strong class="lost">${percent(single.lostAverage)}</strong> of the light is lost. ${kulla}: ${msAverage}.`
    );
  }
  return (
    `${subject}: it reflects ${facing} of the light facing the viewer${exact} ` +
    `and ${average} on cosine-weighted average; <strong class="lost">${percent(single.lostAverage)}</strong> is lost. ` +
    `${kulla}: ${msFacing} and ${msAverage}.`
  );
}

/** Every curve's value at the cursor, for the slider's aria-valuetext: "Schlick-GGX 0.512; ...". */
export function cursorValuesText(r: CursorReadout): string {
  return r.values.map((v) => `${v.name} ${v.y.toFixed(3)}`).join('; ');
}

/** The plot's long description, with the values at the cursor. */
export function cursorDescription(r: CursorReadout, xName: string): string {
  return `Curves for ${r.values.map((v) => v.name).join(', ')}; the lost energy 1 − E of the highlighted model is shaded. At ${xName} ${r.x.toFixed(3)}: ${cursorValuesText(r)}.`;
}

/** The value table (markup): one row per geometry, single scattering and compensated side by side. */
export function valueTableHtml(r: CursorReadout, xName: string, yName: string): string {
  const head = `<caption>At ${escapeHtml(xName)} = <span class="cursor-x">${r.x.toFixed(3)}</span></caption>
      <thead><tr><th scope="col">Model</th><th scope="col">${escapeHtml(yName)}</th><th scope="col">lost</th><th scope="col">${escapeHtml(yName)}, compensated</th></tr></thead>`;
  const rows = ENERGY_GEOMETRIES.map((geometry) => {
    const ss = r.values.find((v) => v.geometry === geometry && !v.multiScatter);
    const ms = r.values.find((v) => v.geometry === geometry && v.multiScatter);
    const cell = (v: typeof ss, cls: string) => `<td class="${cls}" data-curve="${v ? escapeHtml(keyId(v)) : ''}">${v ? v.y.toFixed(3) : '…'}</td>`;
    return `<tr><th scope="row">${escapeHtml(GEOMETRY_NAMES[geometry])}</th>${cell(ss, 'e')}<td class="lost-cell">${ss ? (1 - ss.y).toFixed(3) : '…'}</td>${cell(ms, 'e-ms')}</tr>`;
  });
  return `${head}<tbody>${rows.join('')}</tbody>`;
}

/** Nodes of two curves closer than this at every node are drawn on top of each other. */
const COINCIDENT = 1e-6;

/**
 * Say which single-scattering curves lie on top of each other (within 1e-6 at every node), since
 * the lower one is then invisible: e.g. Schlick-GGX with k = alpha/2 equals separable Smith at
 * roughness 1 (Karis 2013's k is chosen so).
 */
export function coincidentNote(curves: ReadonlyMap<string, EnergyPoint[]>): string {
  const pairs: string[] = [];
  const keys = energyKeys().filter((k) => !k.multiScatter && curves.has(keyId(k)));
  for (let i = 0; i < keys.length; i++) {
    for (let j = i + 1; j < keys.length; j++) {
      const a = curves.get(keyId(keys[i]!))!;
      const b = curves.get(keyId(keys[j]!))!;
      if (a.length === b.length && a.every((p, n) => Math.abs(p.y - b[n]!.y) < COINCIDENT)) pairs.push(`${curveName(keys[i]!)} and ${curveName(keys[j]!)}`);
    }
  }
  return pairs.length ? `Coinciding curves: ${pairs.join('; ')}.` : '';
}

/** The curves of `map` in legend order, with their names (the readout's `albedo` and `average`). */
export function curveReadouts(map: ReadonlyMap<string, EnergyPoint[]>): EnergyCurveReadout[] {
  return energyKeys()
    .filter((k) => map.has(keyId(k)))
    .map((k) => ({ ...k, name: curveName(k), points: map.get(keyId(k))! }));
}
