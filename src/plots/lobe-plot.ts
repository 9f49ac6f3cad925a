/**
 * What <pbr-lobe> plots, assembled from lobe.ts: the samples of the main model and of an optional
 * comparison model on the same angles, the mirror and peak directions, the read-out numbers
 * (degrees) and the CSV. Pure; the widget renders `buildLobePlot` and nothing else.
 */
import type { Material } from '../brdf';
import {
  findPeak,
  lobeDirectionalAlbedo,
  mirrorDirection,
  sampleAngles,
  sampleLobe,
  sliceAngleOf,
  viewDirection,
  type LobeChannel,
  type LobeModel,
  type LobeParams,
  type LobePeak,
  type LobeQuantity,
  type LobeSample,
} from './lobe';
import type { CsvTable } from './csv';
import { toHexColor } from '../color/luminance';

export const RAD_TO_DEG = 180 / Math.PI;
export const DEG_TO_RAD = Math.PI / 180;

/** Everything that decides the plotted numbers (angles in degrees, as attributes give them). */
export interface LobeInput {
  material: Material;
  lobe: LobeModel;
  compare: LobeModel | null;
  thetaDeg: number;
  phiDeg: number;
  quantity: LobeQuantity;
  channel: LobeChannel;
}

export interface LobeCurveSet {
  lobe: LobeModel;
  params: LobeParams;
  samples: LobeSample[];
  peak: LobePeak;
  specularPeak: LobePeak;
  /** the reference's E(n.v) of this model (F = 1); null for Blinn-Phong, which has no such table */
  directionalAlbedo: number | null;
}

export interface LobePlot {
  input: LobeInput;
  main: LobeCurveSet;
  compare: LobeCurveSet | null;
  /** signed slice angle of the mirror direction (its projection when phi != 0), radians */
  mirror: number;
  /** largest plotted value over every curve, for the radial axis */
  max: number;
}

function paramsFor(input: LobeInput, lobe: LobeModel): LobeParams {
  return {
    material: input.material,
    lobe,
    thetaV: input.thetaDeg * DEG_TO_RAD,
    phi: input.phiDeg * DEG_TO_RAD,
    quantity: input.quantity,
    channel: input.channel,
  };
}

function curveSet(params: LobeParams, angles: readonly number[]): LobeCurveSet {
  const samples = sampleLobe(params, angles);
  return {
    lobe: params.lobe,
    params,
    samples,
    peak: findPeak(params, 'total', samples),
    specularPeak: findPeak(params, 'specular', samples),
    directionalAlbedo: params.lobe.shading === 'blinn-phong' ? null : lobeDirectionalAlbedo(params),
  };
}

export function buildLobePlot(input: LobeInput): LobePlot {
  const mainParams = paramsFor(input, input.lobe);
  // Both models on the same angles (dense near the mirror), so the CSV has one row per angle.
  const angles = sampleAngles(mainParams);
  const main = curveSet(mainParams, angles);
  const compare = input.compare ? curveSet(paramsFor(input, input.compare), angles) : null;
  const mirror = sliceAngleOf(mirrorDirection(viewDirection(mainParams.thetaV)), mainParams.phi);
  let max = Math.max(main.peak.value, main.specularPeak.value);
  for (const s of main.samples) max = Math.max(max, s.total);
  if (compare) {
    max = Math.max(max, compare.peak.value, compare.specularPeak.value);
    for (const s of compare.samples) max = Math.max(max, s.total);
  }
  return { input, main, compare, mirror, max };
}

/** A short name of a model, for legends, titles and CSV columns. */
export function describeModel(lobe: LobeModel): string {
  if (lobe.shading === 'blinn-phong') return 'Blinn-Phong';
  const m = lobe.model;
  const geometry = { 'schlick-ggx': 'Schlick-GGX', 'smith-separable': 'separable Smith', 'smith-height-correlated': 'height-correlated Smith' }[m.geometry];
  const fresnel = m.fresnel === 'exact' ? 'exact Fresnel' : 'Schlick Fresnel';
  const diffuse = m.diffuse === 'burley' ? 'Burley' : 'Lambert';
  return `GGX, ${geometry}, ${fresnel}, ${diffuse}${m.multiScatter ? ', multi-scatter' : ''}`;
}

export interface PeakReadout {
  /** signed angle from n in the slice, degrees (positive on the mirror side) */
  angle: number;
  value: number;
}

export interface ModelReadout {
  model: string;
  peak: PeakReadout;
  specularPeak: PeakReadout;
  /** specular peak minus mirror angle, degrees: the off-specular shift */
  offSpecular: number;
  directionalAlbedo: number | null;
}

export interface LobeReadout {
  theta: number;
  phi: number;
  quantity: LobeQuantity;
  channel: LobeChannel;
  roughness: number;
  metallic: number;
  /** linear RGB */
  albedo: [number, number, number];
  albedoHex: string;
  /** signed slice angle of the mirror direction, degrees (= theta in the plane of incidence) */
  mirror: number;
  max: number;
  main: ModelReadout;
  compare: ModelReadout | null;
}

const peakDeg = (p: LobePeak): PeakReadout => ({ angle: p.t * RAD_TO_DEG, value: p.value });

function modelReadout(set: LobeCurveSet, mirrorDeg: number): ModelReadout {
  const specularPeak = peakDeg(set.specularPeak);
  return {
    model: describeModel(set.lobe),
    peak: peakDeg(set.peak),
    specularPeak,
    offSpecular: specularPeak.angle - mirrorDeg,
    directionalAlbedo: set.directionalAlbedo,
  };
}

export function lobeReadout(plot: LobePlot): LobeReadout {
  const { input } = plot;
  const mirror = plot.mirror * RAD_TO_DEG;
  const a = input.material.albedo;
  return {
    theta: input.thetaDeg,
    phi: input.phiDeg,
    quantity: input.quantity,
    channel: input.channel,
    roughness: input.material.roughness,
    metallic: input.material.metallic,
    albedo: [a[0], a[1], a[2]],
    albedoHex: toHexColor(a),
    mirror,
    max: plot.max,
    main: modelReadout(plot.main, mirror),
    compare: plot.compare ? modelReadout(plot.compare, mirror) : null,
  };
}

export const LOBE_CSV_COLUMNS = ['theta_l_deg', 'l_x', 'l_y', 'l_z', 'diffuse', 'specular', 'total'] as const;

/** The plotted samples as CSV: one row per angle; compare_* columns when a comparison is shown. */
export function lobeCsv(plot: LobePlot): CsvTable {
  const { input } = plot;
  const meta: Record<string, string> = {
    widget: 'pbr-lobe',
    quantity: input.quantity === 'fr-cos' ? 'f_r cos(theta_l)' : 'f_r',
    channel: input.channel,
    theta_v_deg: String(input.thetaDeg),
    phi_deg: String(input.phiDeg),
    roughness: String(input.material.roughness),
    metallic: String(input.material.metallic),
    albedo_linear: input.material.albedo.join(' '),
    model: describeModel(plot.main.lobe),
  };
  const columns: string[] = [...LOBE_CSV_COLUMNS];
  if (plot.compare) {
    meta.compare_model = describeModel(plot.compare.lobe);
    columns.push('compare_diffuse', 'compare_specular', 'compare_total');
  }
  const rows = plot.main.samples.map((s, i) => {
    const row = [s.t * RAD_TO_DEG, s.l[0], s.l[1], s.l[2], s.diffuse, s.specular, s.total];
    const c = plot.compare?.samples[i];
    if (c) row.push(c.diffuse, c.specular, c.total);
    return row;
  });
  return { meta, columns, rows };
}
