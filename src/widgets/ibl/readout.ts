/**
 * What <pbr-ibl> reports: the `readout` property's types and builder, the comparison images
 * for tests, and the words and numbers its status line, tables and text alternatives show.
 */
import type { Vec3 } from '../../brdf/index';
import type { ModeError } from '../../gl/ibl/comparison';
import { COMPARE_SIZE, PREFILTER_MAX_LOD } from '../../gl/ibl/constants';
import type { EngineStatus, IblEngine } from '../../gl/ibl/engine';
import { environmentInfo } from '../../gl/ibl/environmentList';
import type { IblParams } from '../../state/ibl';
import { sig } from '../../format';
import type { IblContext } from './views';

export interface PixelReadout {
  /** pixel of the COMPARE_SIZE^2 images, x right, y up from the bottom row */
  x: number;
  y: number;
  NdotV: number;
  roughness: number;
  splitSum: Vec3;
  groundTruth: Vec3;
  three: Vec3 | null;
  /** the GPU LUT at (n.v, roughness), bilinear between its nodes, and the TS quadrature */
  lut: { scale: number; bias: number };
  exact: { scale: number; bias: number };
  /** t of the read direction normalize(mix(R, n, t)) (dominantDirectionMix; null when bending is off) */
  directionMix: number | null;
}

export interface LutCursorReadout {
  NdotV: number;
  roughness: number;
  lut: { scale: number; bias: number };
  exact: { scale: number; bias: number };
}

/** One prefiltered mip: the roughness it is filtered for, its size and samples per texel. */
export interface MipInfo {
  level: number;
  roughness: number;
  size: number;
  samples: number;
}

export interface IblReadout {
  params: IblParams;
  environment: { id: string; label: string; loaded: boolean; error: string | null };
  status: EngineStatus | 'starting';
  /** errors against the ground truth on the same pixels, and precomputation times */
  modes: ModeError[];
  groundTruth: { samples: number; target: number; stdErrorBound: number; mean: number };
  pixels: number;
  heatMax: number;
  timings: Record<string, number>;
  lut: { size: number; source: string } | null;
  mips: MipInfo[];
  pick: PixelReadout | null;
  lutCursor: LutCursorReadout | null;
  /** Page-wide: how often each shared precomputation ran (src/gl/ibl/pipeline.ts pipelineStats). */
  shared: Record<string, number>;
}

/** The comparison images as numbers (tests): linear RGB, row 0 at the bottom, COMPARE_SIZE^2. */
export interface ComparisonImages {
  size: number;
  splitSum: number[];
  groundTruth: number[];
  three: number[] | null;
  /** pixels all views cover (where the errors are measured) */
  mask: boolean[];
}

/** The readout from the context and what the views hold (the mips, the pick, the LUT cursor). */
export function iblReadout(ctx: IblContext, views: { mips: MipInfo[]; pick: PixelReadout | null; lutCursor: LutCursorReadout | null }): IblReadout {
  const e = ctx.engine;
  const p = { ...ctx.params };
  const info = environmentInfo(p.environment);
  const st = e?.state;
  return {
    params: p,
    environment: { id: info.id, label: info.label, loaded: Boolean(e?.image), error: e?.error ?? null },
    status: e?.status ?? 'starting',
    modes: st ? st.modes.map((m) => ({ ...m })) : [],
    groundTruth: {
      samples: st?.groundTruthSamples ?? 0,
      target: p.groundTruthSamples,
      stdErrorBound: st?.groundTruthNoise ?? NaN,
      mean: st?.groundTruthMean ?? NaN,
    },
    pixels: st?.pixels ?? 0,
    heatMax: st?.heatMax ?? 0,
    timings: st ? { ...st.timings, lut: e?.lut?.ms ?? NaN } : {},
    lut: e?.lut ? { size: e.lut.size, source: e.lut.source } : null,
    ...views,
    shared: ctx.mods ? { ...ctx.mods.pipeline.pipelineStats } : {},
  };
}

/** Whether the engine has images to read (the precomputation is done). */
export function hasImages(e: IblEngine | null): e is IblEngine {
  return e !== null && e.status !== 'loading' && e.status !== 'precomputing' && e.status !== 'error';
}

/** The current images (null until the split sum has been drawn). */
export function comparisonImages(e: IblEngine | null): ComparisonImages | null {
  if (!hasImages(e)) return null;
  const n = COMPARE_SIZE * COMPARE_SIZE;
  const rgb = (a: Float32Array) => Array.from({ length: 3 * n }, (_, i) => a[4 * Math.floor(i / 3) + (i % 3)]!);
  const gt: number[] = [];
  for (let k = 0; k < n; k++) gt.push(...e.groundTruthAt(k));
  return {
    size: COMPARE_SIZE,
    splitSum: rgb(e.images.splitSum),
    groundTruth: gt,
    three: e.targets.threeReady ? rgb(e.images.three) : null,
    mask: Array.from({ length: n }, (_, k) => e.mask(k)),
  };
}

// ---- words and numbers -------------------------------------------------------------------

/** A number to 3 significant digits, or an ellipsis while it is not known yet. */
export function pending(x: number): string {
  return Number.isFinite(x) ? sig(x) : '…';
}

export function rgbText(v: Vec3): string {
  return v.map(pending).join(', ');
}

/** The status line: what the pipeline is doing. */
export function statusText(e: IblEngine | null, p: IblParams): string {
  const info = environmentInfo(p.environment);
  const st = e?.state;
  switch (e?.status ?? 'starting') {
    case 'starting':
      return 'Starting the IBL pipeline…';
    case 'loading':
      return info.kind === 'exr' ? `Decoding ${info.label}…` : `Generating ${info.label}…`;
    case 'error':
      return e?.error ?? 'Something went wrong.';
    case 'precomputing':
      return `Precomputing ${info.label}: cube map, irradiance, prefiltered mips…`;
    case 'converging':
      return `Ground truth: ${st?.groundTruthSamples ?? 0} of ${p.groundTruthSamples} samples per pixel${e?.targets.threeReady ? '' : '; three.js’s PMREM next'}…`;
    default:
      return `Ground truth converged: ${st?.groundTruthSamples ?? 0} samples per pixel.`;
  }
}

/** What one side of `compare` shows, in words. */
export function imageWord(x: string | undefined): string {
  return x === 'split-sum' ? 'split sum' : x === 'three' ? 'three.js' : 'ground truth';
}

/** The scene and material, for the comparison views' text alternatives. */
export function sceneWords(p: IblParams): string {
  const material = `albedo ${p.albedo}, metallic ${p.metallic.toFixed(2)}, roughness ${p.roughness.toFixed(2)}`;
  return `${p.scene === 'floor' ? 'A floor seen at a grazing angle' : 'A sphere'} in ${environmentInfo(p.environment).label}, ${material}`;
}

const MODE_NAMES: Readonly<Record<string, string>> = { 'split-sum': 'Split sum (ours)', 'three-pmrem': 'three.js PMREM' };
const NO_NUMBERS = { rmse: NaN, maxAbsError: NaN, precomputeMs: NaN };

/** The error table's rows: mode, its name, RMSE, max error, precomputation time. */
export function errorRows(modes: readonly ModeError[]): { mode: string; cells: [string, string, string, string] }[] {
  const rows: readonly ModeError[] = modes.length
    ? modes
    : [
        { name: 'split-sum', ...NO_NUMBERS },
        { name: 'three-pmrem', ...NO_NUMBERS },
      ];
  return rows.map((m) => ({
    mode: m.name,
    cells: [MODE_NAMES[m.name] ?? m.name, pending(m.rmse), pending(m.maxAbsError), Number.isFinite(m.precomputeMs) ? `${m.precomputeMs.toFixed(0)} ms` : '…'],
  }));
}

/** The current pixel's table rows (`picked`: chosen by a click, not the centre). */
export function pickRows(r: PixelReadout, picked: boolean, alphaSquared: number): [string, string][] {
  const four = (x: number) => x.toFixed(4);
  return [
    ['pixel', `${r.x}, ${r.y}${picked ? '' : ' (centre; click a view to pick)'}`],
    ['n·v, roughness', `${r.NdotV.toFixed(3)}, ${r.roughness.toFixed(2)}`],
    ['LUT (scale, bias)', `${four(r.lut.scale)}, ${four(r.lut.bias)} (exact ${four(r.exact.scale)}, ${four(r.exact.bias)})`],
    [
      'prefiltered map read along',
      r.directionMix === null ? 'R (bending off)' : `mix(R, n, t), t = ${r.directionMix.toFixed(3)} (fitted; Filament's α² = ${alphaSquared.toFixed(3)})`,
    ],
    ['split sum (r, g, b)', rgbText(r.splitSum)],
    ['ground truth (r, g, b)', rgbText(r.groundTruth)],
    ['three.js (r, g, b)', r.three ? rgbText(r.three) : '…'],
  ];
}

/** The LUT read-out under the cursor. */
export function lutSentence(r: LutCursorReadout | null): string {
  if (!r) return 'Point at the LUT (or focus it and use the arrow keys) to read it.';
  const four = (x: number) => x.toFixed(4);
  return `n·v ${r.NdotV.toFixed(3)}, roughness ${r.roughness.toFixed(3)}: scale ${four(r.lut.scale)}, bias ${four(r.lut.bias)} (exact ${four(r.exact.scale)}, ${four(r.exact.bias)}).`;
}

export function mipCaption(m: MipInfo): string {
  return `mip ${m.level}: roughness ${m.roughness.toFixed(3)}, ${m.size}², ${m.samples} sample${m.samples === 1 ? '' : 's'}`;
}

export function mipLabel(m: MipInfo): string {
  return `Prefiltered environment, mip ${m.level}, filtered for roughness ${m.roughness.toFixed(3)}${m.level === 0 ? ' (the mirror)' : ''}, ${m.size} texels a side.`;
}

/** Which mip this material reads, under the chain. */
export function lodNote(roughness: number, lod: number): string {
  return `This material (roughness ${roughness.toFixed(2)}) reads lod = ${PREFILTER_MAX_LOD} r (2 − r) = ${lod.toFixed(2)}, between the highlighted mips.`;
}
