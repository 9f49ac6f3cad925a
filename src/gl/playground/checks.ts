/**
 * The playground's checks: the reader's functions graded by physics, not by pixels. Each check
 * evaluates the reader's GLSL on the GPU (probe.ts) over fixed inputs (check-inputs.ts) and
 * compares with the physics (finite and non-negative, reciprocity, white furnace, NDF
 * normalisation) or with the TS reference (src/brdf), within a stated tolerance, and says what
 * failed in words a learner can act on.
 *
 *   const results = await runChecks(gl, exercise, readerText);   // CheckResult[]
 *
 * runChecksWith(evaluator, checks) is the same logic on any ProbeEvaluator: the unit tests run it
 * on the TS reference with deliberate mistakes (tests/unit/playground/checks.test.ts).
 *
 * Tolerances (each check's `tolerance` in its result):
 * - REFERENCE_RELATIVE_TOLERANCE 1e-3 relative, REFERENCE_ABSOLUTE_TOLERANCE 1e-6 where the
 *   reference is below 1e-3: fp32 carries 6e-8 relative per operation; a term is tens of
 *   operations, and a textbook form of D (1 - (n.h)^2 from n.h) loses up to 6e-8 / alpha^2 = 4e-5
 *   at the grid's smallest roughness. 1e-3 passes every correct way of writing a term and fails
 *   every wrong constant, exponent or argument (those are off by percent, not parts per million).
 * - RECIPROCITY_TOLERANCE 1e-3 relative: f(v, l) and f(l, v) share h, and v.h = l.h in exact
 *   arithmetic; in fp32 they differ by the rounding of |v|^2 - |l|^2 over |v + l|, which is small
 *   where v and l nearly face each other across n (|v + l| = 0.05 on the grid): 2e-6 in v.h,
 *   which Fresnel's slope turns into up to 1.1e-4 of the diffuse weight 1 - F (measured on
 *   SwiftShader with the reference's own lobes). A non-reciprocal BRDF differs by O(1).
 * - FURNACE_TOLERANCE (check-quadrature.ts) 1e-3 above 1: the albedo rule errs by < 2e-5 (ALBEDO_QUADRATURE_ERROR_BOUND)
 *   and fp32 evaluation by ~1e-6, so 1e-3 is 50x what the measurement itself can err by; a lobe
 *   that breaks energy conservation (a missing 1/pi, a missing denominator) is off by a factor.
 * - NDF_TOLERANCE 1e-3: quadrature < 1e-6 (NDF_QUADRATURE_ERROR_BOUND), fp32 textbook D ~4e-5.
 * - NEGATIVE_TOLERANCE 1e-6: the rounding of a value that is zero in exact arithmetic
 *   (1 - F with F = 1, say), not a negative BRDF.
 */
import type { Vec3 } from '../../brdf/index';
import { alphaFromRoughness, G1_Smith } from '../../brdf/index';
import type { ShaderFileSet } from '../core/shaderLoader';
import {
  brdfGrid,
  direction,
  GRID_COSINES,
  GRID_MATERIALS,
  GRID_ROUGHNESS,
  NORMAL,
  referenceBrdf,
  referenceTerms,
  termGrid,
  type GridPoint,
} from './check-inputs';
import { albedoRule, FURNACE_TOLERANCE, ndfNormalisationWeights, ndfRule, sinSquared, viewDirection, weakFurnaceRule, weightedSum } from './check-quadrature';
import { brdfSweepPlot, termSweepPlot } from './check-sweep';
import { composeReaderFiles, readerDiagnostics } from './compose';
import type { BrdfSample, BrdfSampleValue, ProbeEvaluator, TermArgs, TermValues } from './probe';
import { PlaygroundProbe } from './probe';

export const REFERENCE_RELATIVE_TOLERANCE = 1e-3;
export const REFERENCE_ABSOLUTE_TOLERANCE = 1e-6;
export const RECIPROCITY_TOLERANCE = 1e-3;
/** Defined beside the albedo rule's error bound (the energy-gain overlay uses it too). */
export { FURNACE_TOLERANCE };
export const NDF_TOLERANCE = 1e-3;
export const NEGATIVE_TOLERANCE = 1e-6;

/** The terms a check can grade (the probe's TermValues). */
export type TermName = keyof TermValues;
/** A term, or the whole BRDF as the material shader shades it. */
export type CheckTarget = TermName | 'brdf';
export type Lobe = 'diffuse' | 'specular';

/**
 * Named input sets of the reference comparison: the whole grid, or configurations where one
 * common mistake shows alone (lesson 11), so its check can name it.
 */
export type ReferenceInputs = 'grid' | 'roughness-peak';

interface CheckBase {
  /** Shown to the learner; each kind has a default. */
  name?: string;
  /** The next thing to try when this check fails. */
  hint?: string;
}

export type CheckSpec = CheckBase &
  (
    | { kind: 'finite'; target: CheckTarget }
    | { kind: 'reciprocity'; target: 'brdf' | 'G_SchlickGGX' | 'V_SchlickGGX' }
    /** 'conserve': every lobe reflects at most what arrives. 'violate': the exercise wants the furnace to catch a break. */
    | { kind: 'furnace'; lobes: readonly Lobe[]; goal?: 'conserve' | 'violate' }
    | { kind: 'ndf-normalisation' }
    /**
     * A white dielectric's specular over a white metal's at the same configuration: F(v.h) of
     * F0 = 0.04, whatever D and G are (they cancel), near normal incidence or toward grazing.
     */
    | { kind: 'fresnel-factor'; incidence: 'normal' | 'grazing' }
    | { kind: 'weak-furnace' }
    /** `explain`: what a failure on these inputs means, in words (before the numbers). */
    | { kind: 'reference'; target: CheckTarget; inputs?: ReferenceInputs; explain?: string }
  );

/** Where a check's worst case is: the inputs, for a plot or the sphere overlay. */
export interface CheckWhere {
  NdotV?: number;
  NdotL?: number;
  /** azimuth of l from v's plane, radians */
  phi?: number;
  roughness?: number;
  metallic?: number;
  NdotH?: number;
  VdotH?: number;
  F0?: number;
  F90?: number;
  lobe?: Lobe;
}

/**
 * A curve behind a check, for a plot: furnace albedo over n.v or the NDF's integral over
 * roughness against a limit, or (a failed reference check) the reader's value against the
 * reference's along one argument (./check-sweep.ts).
 */
export interface CheckPlot {
  xLabel: string;
  yLabel: string;
  x: number[];
  y: number[];
  /** the value the curve must stay at or below (furnace) or equal (normalisation) */
  limit?: number;
  /** the reference's values at the same x */
  reference?: number[];
  /** x of the check's worst input */
  markX?: number;
}

export interface CheckResult {
  name: string;
  passed: boolean;
  /** the worst value the check measured (an error, an integral, a count), in the units of `tolerance` */
  worst: number;
  tolerance: number;
  message: string;
  hint?: string;
  where?: CheckWhere;
  plot?: CheckPlot;
}

/** What runChecks needs of an exercise. */
export interface Checked {
  checks: readonly CheckSpec[];
}

// ---------------------------------------------------------------------------------------------
// Running

/**
 * Compile the reader's text into the library (composeReaderFiles) and run the exercise's checks
 * on the GPU of `gl` (the page's one context; its state is restored after every draw). A text
 * that does not compile gives one failed result, 'Compiles', with the first error at its line.
 */
export async function runChecks(gl: WebGL2RenderingContext, exercise: Checked, readerText: string): Promise<CheckResult[]> {
  const { files } = composeReaderFiles(readerText);
  const probe = new PlaygroundProbe(gl, files);
  try {
    try {
      await probe.compile();
    } catch (e) {
      return [compileFailure(e, files)];
    }
    return await runChecksWith(probe, exercise.checks);
  } finally {
    probe.dispose();
  }
}

function compileFailure(e: unknown, files: ShaderFileSet): CheckResult {
  const log = e instanceof Error ? e.message : String(e);
  const [first, ...rest] = readerDiagnostics(log, files);
  const where = first ? `line ${first.line}: ${first.message}` : log;
  return {
    name: 'Compiles',
    passed: false,
    worst: 1 + rest.length,
    tolerance: 0,
    message: `The checks need code that compiles; ${where}${rest.length ? ` (and ${rest.length} more)` : ''}.`,
    ...(first?.hint ? { hint: first.hint } : {}),
  };
}

/** The checks on any evaluator (the GPU probe, or the TS reference in tests). */
export async function runChecksWith(evaluator: ProbeEvaluator, checks: readonly CheckSpec[]): Promise<CheckResult[]> {
  const out: CheckResult[] = [];
  const shared = memoised(evaluator);
  for (const spec of checks) {
    const result = await runOne(shared, spec);
    out.push({ ...result, ...(spec.name ? { name: spec.name } : {}), ...(!result.passed && spec.hint ? { hint: spec.hint } : {}) });
  }
  return out;
}

function runOne(evaluator: ProbeEvaluator, spec: CheckSpec): Promise<CheckResult> {
  switch (spec.kind) {
    case 'finite':
      return checkFinite(evaluator, spec.target);
    case 'reciprocity':
      return checkReciprocity(evaluator, spec.target);
    case 'furnace':
      return checkFurnace(evaluator, spec.lobes, spec.goal ?? 'conserve');
    case 'ndf-normalisation':
      return checkNdfNormalisation(evaluator);
    case 'weak-furnace':
      return checkWeakFurnace(evaluator);
    case 'fresnel-factor':
      return checkFresnelFactor(evaluator, spec.incidence);
    case 'reference':
      return checkReference(evaluator, spec.target, spec.inputs ?? 'grid', spec.explain);
  }
}

// ---------------------------------------------------------------------------------------------
// Helpers

const TERM_LABEL: Record<CheckTarget, string> = {
  D_GGX: 'D_GGX',
  F_Schlick: 'F_Schlick(VdotH, F0, F90)',
  F_SchlickRGB: 'F_Schlick(VdotH, vec3 F0)',
  G_SchlickGGX: 'G_SchlickGGX',
  V_SchlickGGX: 'V_SchlickGGX',
  brdf: 'BRDF',
};

/** Values a target produces at one evaluation (three channels of both lobes, or one term). */
type Channels = { label: string; value: number }[];

function brdfChannels(f: BrdfSampleValue): Channels {
  const rgb = ['red', 'green', 'blue'];
  return [...f.diffuse.map((value, c) => ({ label: `diffuse ${rgb[c]}`, value })), ...f.specular.map((value, c) => ({ label: `specular ${rgb[c]}`, value }))];
}

/** An error that is NaN (a NaN value somewhere) reported as infinitely large. */
function nanAsInfinity(x: number): number {
  return Number.isNaN(x) ? Infinity : x;
}

function fmt(x: number): string {
  if (!Number.isFinite(x)) return String(x);
  if (x !== 0 && (Math.abs(x) < 1e-3 || Math.abs(x) >= 1e4)) return x.toExponential(2);
  return Number(x.toPrecision(3)).toString();
}

/** A cosine, with the digits that tell 0.9997 from 1 (where a GGX peak sits). */
function fmtCosine(x: number): string {
  return x > 0.99 && x < 1 ? String(Number(x.toFixed(5))) : fmt(x);
}

function pointWhere(p: GridPoint): CheckWhere {
  return { NdotV: p.NdotV, NdotL: p.NdotL, phi: p.phi, roughness: p.roughness };
}

function describePoint(w: CheckWhere): string {
  const parts: string[] = [];
  if (w.NdotV !== undefined) parts.push(`n.v = ${fmtCosine(w.NdotV)}`);
  if (w.NdotL !== undefined) parts.push(`n.l = ${fmtCosine(w.NdotL)}`);
  if (w.NdotH !== undefined) parts.push(`n.h = ${fmtCosine(w.NdotH)}`);
  if (w.VdotH !== undefined) parts.push(`v.h = ${fmtCosine(w.VdotH)}`);
  if (w.F0 !== undefined) parts.push(`F0 = ${fmt(w.F0)}`);
  if (w.F90 !== undefined) parts.push(`F90 = ${fmt(w.F90)}`);
  if (w.roughness !== undefined) parts.push(`roughness ${fmt(w.roughness)}`);
  if (w.metallic !== undefined) parts.push(`metallic ${fmt(w.metallic)}`);
  return parts.join(', ');
}

/** The arguments a term takes, as a CheckWhere: what a message about that term names. */
function termWhere(term: TermName, x: TermArgs, roughness: number): CheckWhere {
  switch (term) {
    case 'D_GGX':
      return { NdotH: x.NdotH, roughness };
    case 'F_Schlick':
      return { VdotH: x.VdotH, F0: x.F0, F90: x.F90 };
    case 'F_SchlickRGB':
      return { VdotH: x.VdotH, F0: x.F0 };
    case 'G_SchlickGGX':
    case 'V_SchlickGGX':
      return { NdotV: x.NdotV, NdotL: x.NdotL, roughness };
  }
}

/** |a - b| in units of the reference tolerance (1 = at the tolerance). */
export function referenceErrorRatio(value: number, reference: number): number {
  if (!Number.isFinite(value)) return Infinity;
  return Math.abs(value - reference) / Math.max(REFERENCE_RELATIVE_TOLERANCE * Math.abs(reference), REFERENCE_ABSOLUTE_TOLERANCE);
}

/** The grids, built once, with their input arrays: the same array each time, so memoised() can recognise it. */
let grids: { terms: ReturnType<typeof termGrid>; termArgs: TermArgs[]; brdf: ReturnType<typeof brdfGrid>; brdfSamples: BrdfSample[] } | undefined;
function sharedGrids() {
  if (!grids) {
    const terms = termGrid();
    const brdf = brdfGrid();
    grids = { terms, termArgs: terms.map((g) => g.args), brdf, brdfSamples: brdf.map((g) => g.sample) };
  }
  return grids;
}

/**
 * An evaluator that answers a request for an input array it has seen (the shared grids, which
 * several checks of one run evaluate) from memory, so each grid is drawn once per run.
 */
function memoised(evaluator: ProbeEvaluator): ProbeEvaluator {
  const terms = new Map<readonly TermArgs[], Promise<TermValues[]>>();
  const brdf = new Map<readonly BrdfSample[], Promise<BrdfSampleValue[]>>();
  return {
    terms: (args) => terms.get(args) ?? terms.set(args, evaluator.terms(args)).get(args)!,
    brdf: (samples) => brdf.get(samples) ?? brdf.set(samples, evaluator.brdf(samples)).get(samples)!,
  };
}

async function evaluateTermGrid(evaluator: ProbeEvaluator): Promise<{ point: GridPoint; args: TermArgs; value: TermValues }[]> {
  const { terms, termArgs } = sharedGrids();
  const values = await evaluator.terms(termArgs);
  return terms.map((g, k) => ({ ...g, value: values[k]! }));
}

async function evaluateBrdfGrid(evaluator: ProbeEvaluator): Promise<{ point: GridPoint; sample: BrdfSample; value: BrdfSampleValue }[]> {
  const { brdf, brdfSamples } = sharedGrids();
  const values = await evaluator.brdf(brdfSamples);
  return brdf.map((g, k) => ({ ...g, value: values[k]! }));
}

// ---------------------------------------------------------------------------------------------
// Finite and non-negative

async function checkFinite(evaluator: ProbeEvaluator, target: CheckTarget): Promise<CheckResult> {
  const rows =
    target === 'brdf'
      ? (await evaluateBrdfGrid(evaluator)).map((r) => ({
          where: { ...pointWhere(r.point), metallic: r.sample.material.metallic },
          channels: brdfChannels(r.value),
        }))
      : (await evaluateTermGrid(evaluator)).map((r) => ({ where: pointWhere(r.point), channels: [{ label: target, value: r.value[target] }] }));
  let bad = 0;
  let first: { where: CheckWhere; label: string; value: number } | undefined;
  for (const { where, channels } of rows)
    for (const { label, value } of channels) {
      if (Number.isFinite(value) && value >= -NEGATIVE_TOLERANCE) continue;
      bad++;
      if (!first || (Number.isFinite(first.value) && !Number.isFinite(value))) first = { where, label, value };
    }
  const name = 'Finite and non-negative';
  const what = TERM_LABEL[target];
  if (!first) return { name, passed: true, worst: 0, tolerance: 0, message: `Your ${what} is finite and non-negative at all ${rows.length} test inputs.` };
  const why = Number.isNaN(first.value)
    ? 'NaN (0/0, or sqrt or pow of a negative number?)'
    : !Number.isFinite(first.value)
      ? 'infinite (a division by a cosine that reaches 0?)'
      : `negative (${fmt(first.value)}): light cannot be taken away`;
  return {
    name,
    passed: false,
    worst: bad,
    tolerance: 0,
    message: `Your ${what} is ${why} at ${describePoint(first.where)}${target === 'brdf' ? ` (${first.label})` : ''}; ${bad} bad values in all.`,
    where: first.where,
  };
}

// ---------------------------------------------------------------------------------------------
// Reciprocity

async function checkReciprocity(evaluator: ProbeEvaluator, target: 'brdf' | 'G_SchlickGGX' | 'V_SchlickGGX'): Promise<CheckResult> {
  const name = 'Reciprocity';
  let worst = { ratio: 0, where: {} as CheckWhere, a: 0, b: 0 };
  const note = (a: number, b: number, where: CheckWhere) => {
    const ratio =
      !Number.isFinite(a) || !Number.isFinite(b)
        ? Infinity
        : Math.abs(a - b) / Math.max(RECIPROCITY_TOLERANCE * Math.max(Math.abs(a), Math.abs(b)), REFERENCE_ABSOLUTE_TOLERANCE);
    if (!(ratio <= worst.ratio)) worst = { ratio, where, a, b };
  };
  if (target === 'brdf') {
    const { brdf: grid, brdfSamples } = sharedGrids();
    const swapped = grid.map(({ sample }) => ({ ...sample, v: sample.l, l: sample.v }));
    const [fwd, back] = await Promise.all([evaluator.brdf(brdfSamples), evaluator.brdf(swapped)]);
    grid.forEach((g, k) => {
      const a = brdfChannels(fwd[k]!);
      const b = brdfChannels(back[k]!);
      a.forEach((c, i) => {
        note(c.value, b[i]!.value, { ...pointWhere(g.point), metallic: g.sample.material.metallic });
      });
    });
  } else {
    const { terms: grid, termArgs } = sharedGrids();
    const swapped = grid.map(({ args }) => ({ ...args, NdotV: args.NdotL, NdotL: args.NdotV }));
    const [fwd, back] = await Promise.all([evaluator.terms(termArgs), evaluator.terms(swapped)]);
    grid.forEach((g, k) => {
      note(fwd[k]![target], back[k]![target], pointWhere(g.point));
    });
  }
  const what = TERM_LABEL[target];
  const relative = worst.ratio * RECIPROCITY_TOLERANCE;
  if (worst.ratio <= 1)
    return { name, passed: true, worst: relative, tolerance: RECIPROCITY_TOLERANCE, message: `Your ${what} stays the same when light and viewer swap places.` };
  return {
    name,
    passed: false,
    worst: relative,
    tolerance: RECIPROCITY_TOLERANCE,
    message:
      `Your ${what} changes when light and viewer swap places: ${fmt(worst.a)} one way, ${fmt(worst.b)} the other, at ${describePoint(worst.where)}. ` +
      'A BRDF must be symmetric in v and l (Helmholtz reciprocity): whatever you do with n.v, do the same with n.l.',
    where: worst.where,
  };
}

// ---------------------------------------------------------------------------------------------
// White furnace

/** n.v and roughness of the furnace: the albedo rule's accuracy is measured on these ranges. */
export const FURNACE_NDOTV = [0.1, 0.25, 0.5, 0.75, 1];
export const FURNACE_ROUGHNESS = [0.2, 0.5, 1];
/** The furnace's white materials: a white dielectric shows the diffuse lobe, a white metal (F = 1) the specular. */
const FURNACE_MATERIAL: Record<Lobe, { albedo: Vec3; metallic: number }> = {
  diffuse: GRID_MATERIALS[0]!,
  specular: GRID_MATERIALS[3]!,
};

interface Albedo {
  lobe: Lobe;
  NdotV: number;
  roughness: number;
  E: number;
}

/**
 * Directional albedo of each lobe, E(v) = integral f (n.l) dω_l with a white material (the white
 * furnace: uniform white light all round, Heitz 2014 sec. 5), over the furnace's n.v and roughness.
 */
export async function furnaceAlbedos(evaluator: ProbeEvaluator, lobes: readonly Lobe[]): Promise<Albedo[]> {
  const cases: { lobe: Lobe; NdotV: number; roughness: number; from: number; weights: number[] }[] = [];
  const samples: BrdfSample[] = [];
  for (const lobe of lobes)
    for (const roughness of FURNACE_ROUGHNESS)
      for (const NdotV of FURNACE_NDOTV) {
        const rule = albedoRule(NdotV, alphaFromRoughness(roughness));
        const v = viewDirection(NdotV);
        cases.push({ lobe, NdotV, roughness, from: samples.length, weights: rule.map((r) => r.w) });
        for (const { l } of rule) samples.push({ material: { ...FURNACE_MATERIAL[lobe], roughness }, n: NORMAL, v, l });
      }
  const values = await evaluator.brdf(samples);
  return cases.map(({ lobe, NdotV, roughness, from, weights }) => {
    const f = weights.map((_, k) => {
      const value = values[from + k]!;
      return lobe === 'diffuse' ? value.diffuse[0] : value.specular[0];
    });
    return { lobe, NdotV, roughness, E: weightedSum(f, weights) };
  });
}

async function checkFurnace(evaluator: ProbeEvaluator, lobes: readonly Lobe[], goal: 'conserve' | 'violate'): Promise<CheckResult> {
  const albedos = await furnaceAlbedos(evaluator, lobes);
  const name = goal === 'violate' ? 'White furnace catches the break' : 'White furnace';
  const unweighable = albedos.find((a) => !Number.isFinite(a.E));
  if (unweighable)
    return {
      name,
      passed: false,
      worst: Infinity,
      tolerance: 1 + FURNACE_TOLERANCE,
      message: `Your ${unweighable.lobe} lobe is not finite somewhere at n.v = ${fmt(unweighable.NdotV)} and roughness ${fmt(unweighable.roughness)} (NaN or infinity), so the furnace cannot weigh it: make it finite first.`,
      where: { NdotV: unweighable.NdotV, roughness: unweighable.roughness, lobe: unweighable.lobe },
    };
  let worst = albedos[0]!;
  for (const a of albedos) if (!(a.E <= worst.E)) worst = a;
  const plot: CheckPlot = {
    xLabel: 'n.v',
    yLabel: `${worst.lobe} albedo at roughness ${fmt(worst.roughness)}`,
    x: FURNACE_NDOTV,
    y: albedos.filter((a) => a.lobe === worst.lobe && a.roughness === worst.roughness).map((a) => a.E),
    limit: 1,
  };
  const where: CheckWhere = { NdotV: worst.NdotV, roughness: worst.roughness, lobe: worst.lobe };
  const broken = !(worst.E <= 1 + FURNACE_TOLERANCE);
  const at = `at n.v = ${fmt(worst.NdotV)} and roughness ${fmt(worst.roughness)}`;
  const lobeNames = lobes.map((l) => `${l} lobe`).join(' and ');
  const excess = broken ? `your ${worst.lobe} lobe reflects ${fmt(worst.E)} times the white light that arrives ${at}${furnaceDiagnosis(worst, albedos)}` : '';
  const common = { name, worst: worst.E, tolerance: 1 + FURNACE_TOLERANCE, where, plot };
  if (goal === 'violate')
    return broken
      ? { ...common, passed: true, message: `Caught: ${excess}. No real surface can do that.` }
      : {
          ...common,
          passed: false,
          message: `Not broken yet: the ${lobeNames} reflect at most ${fmt(worst.E)} of the light that arrives (${at}). Make one reflect more than 1.`,
        };
  return broken
    ? { ...common, passed: false, message: `Energy from nowhere: ${excess}.` }
    : { ...common, passed: true, message: `The ${lobeNames} reflect at most ${fmt(worst.E)} of the white light that arrives (${at}): energy is conserved.` };
}

/** A guess at the cause of a lobe's excess, from the shape of its albedo. */
function furnaceDiagnosis(worst: Albedo, all: readonly Albedo[]): string {
  if (worst.lobe === 'diffuse') {
    const normal = all.find((a) => a.lobe === 'diffuse' && a.NdotV === 1 && a.roughness === worst.roughness);
    if (normal && Math.abs(normal.E / Math.PI - 1) < 0.05) return ': about pi, so the 1/pi of Lambert is missing';
    return '';
  }
  const grazing = all.find((a) => a.lobe === 'specular' && a.NdotV === FURNACE_NDOTV[0] && a.roughness === worst.roughness);
  const normal = all.find((a) => a.lobe === 'specular' && a.NdotV === 1 && a.roughness === worst.roughness);
  if (grazing && normal && grazing.E > 2 * normal.E) return ': worst toward grazing, so look at how n.v and n.l enter (G, and the 4 (n.l)(n.v) denominator)';
  return '';
}

// ---------------------------------------------------------------------------------------------
// NDF normalisation and the weak white furnace

/** Roughness of the NDF checks (from 0.2, as the grid: see GRID_ROUGHNESS). */
export const NDF_ROUGHNESS = [0.2, 0.35, 0.5, 0.75, 1];
/** n.v of the weak white furnace. */
export const WEAK_FURNACE_NDOTV = [0.2, 0.5, 0.8, 1];

/** The reader's D at the nodes of a rule in n.h, for each roughness. */
async function ndfValues(evaluator: ProbeEvaluator, mus: readonly number[], roughness: readonly number[]): Promise<number[][]> {
  const args: TermArgs[] = [];
  for (const r of roughness)
    for (const mu of mus) args.push({ NdotV: 1, NdotL: 1, NdotH: mu, NxH2: sinSquared(mu), VdotH: 1, alpha: alphaFromRoughness(r), F0: 0.04, F90: 1 });
  const values = await evaluator.terms(args);
  return roughness.map((_, j) => values.slice(j * mus.length, (j + 1) * mus.length).map((v) => v.D_GGX));
}

/** integral D(h) (n.h) dω_h of the reader's D at each NDF_ROUGHNESS. */
export async function ndfIntegrals(evaluator: ProbeEvaluator): Promise<number[]> {
  const rule = ndfRule();
  const weights = ndfNormalisationWeights(rule);
  const d = await ndfValues(
    evaluator,
    rule.map((n) => n.x),
    NDF_ROUGHNESS,
  );
  return d.map((values) => weightedSum(values, weights));
}

async function checkNdfNormalisation(evaluator: ProbeEvaluator): Promise<CheckResult> {
  const integrals = await ndfIntegrals(evaluator);
  let j = 0;
  integrals.forEach((x, k) => {
    if (!(Math.abs(x - 1) <= Math.abs(integrals[j]! - 1))) j = k;
  });
  const worstIntegral = integrals[j]!;
  const error = Math.abs(worstIntegral - 1);
  const plot: CheckPlot = { xLabel: 'roughness', yLabel: 'integral of D (n.h) over the hemisphere', x: NDF_ROUGHNESS, y: integrals, limit: 1 };
  const common = { name: 'NDF normalisation', worst: nanAsInfinity(error), tolerance: NDF_TOLERANCE, where: { roughness: NDF_ROUGHNESS[j]! }, plot };
  return error <= NDF_TOLERANCE
    ? {
        ...common,
        passed: true,
        message: 'Your D integrates to 1 over the hemisphere (projected onto n) at every roughness: the microfacets cover exactly the surface.',
      }
    : {
        ...common,
        passed: false,
        message: `Your D integrates to ${fmt(worstIntegral)} instead of 1 at roughness ${fmt(NDF_ROUGHNESS[j]!)}${ndfDiagnosis(integrals)}.`,
      };
}

/** The usual wrong normalisations, recognised by the integrals' ratio to 1. */
function ndfDiagnosis(integrals: readonly number[]): string {
  const near = (x: number, target: number) => integrals.every((i) => Math.abs(i / target - 1) < 0.02) && x > 0;
  if (!integrals.every(Number.isFinite)) return ': it is not finite everywhere (a division by zero at n.h = 1 or 0?)';
  if (near(1, Math.PI)) return ': the 1/π factor is missing';
  if (near(1, 1 / Math.PI)) return ': it is divided by π once too often';
  if (near(1, 4)) return ': it is 4 times too large (the 1/4 belongs to the BRDF, not to D)';
  const spread = Math.max(...integrals) / Math.min(...integrals);
  if (spread > 1.05) return ': the error changes with roughness, so look at the powers of alpha (alpha^2 on top, the square of the bracket below)';
  return `: a constant factor of ${fmt(integrals[0]!)} is off`;
}

async function checkWeakFurnace(evaluator: ProbeEvaluator): Promise<CheckResult> {
  const rules = WEAK_FURNACE_NDOTV.map((mu) => weakFurnaceRule(mu));
  const mus = rules.flatMap((r) => r.rule.map((n) => n.x));
  const d = await ndfValues(evaluator, mus, NDF_ROUGHNESS);
  let worst = { value: 1, NdotV: 1, roughness: 1 };
  NDF_ROUGHNESS.forEach((roughness, j) => {
    let from = 0;
    rules.forEach(({ weights }, i) => {
      const NdotV = WEAK_FURNACE_NDOTV[i]!;
      const values = d[j]!.slice(from, from + weights.length);
      from += weights.length;
      const value = (weightedSum(values, weights) * G1_Smith(NdotV, alphaFromRoughness(roughness))) / NdotV;
      if (!(Math.abs(value - 1) <= Math.abs(worst.value - 1))) worst = { value, NdotV, roughness };
    });
  });
  const error = Math.abs(worst.value - 1);
  const common = {
    name: 'Weak white furnace (= 1)',
    worst: nanAsInfinity(error),
    tolerance: NDF_TOLERANCE,
    where: { NdotV: worst.NdotV, roughness: worst.roughness },
  };
  return error <= NDF_TOLERANCE
    ? {
        ...common,
        passed: true,
        message: "Seen from any direction, your microfacets project to exactly the surface's area (with Smith's masking, the weak white furnace is 1).",
      }
    : {
        ...common,
        passed: false,
        message: `Seen from n.v = ${fmt(worst.NdotV)} at roughness ${fmt(worst.roughness)}, your microfacets project to ${fmt(worst.value)} times the surface's area instead of 1 (the weak white furnace with Smith's masking G1).`,
      };
}

// ---------------------------------------------------------------------------------------------
// Agreement with the TS reference

function pointsAndSamples(points: { point: GridPoint; sample: BrdfSample }[]) {
  return { points, samples: points.map((p) => p.sample) };
}

/** n.v of the roughness-peak inputs: from 0.5 up, where a reader looks for the highlight. */
const PEAK_NDOTV = GRID_COSINES.filter((mu) => mu >= 0.5);

/**
 * A white metal (F0 = 1, so F = 1 whatever the Fresnel term) in the mirror configuration
 * (l the reflection of v, h = n) at every grid roughness: D V there depends on alpha alone.
 */
function roughnessPeak() {
  const white = GRID_MATERIALS[3]!;
  const points: { point: GridPoint; sample: BrdfSample }[] = [];
  for (const roughness of GRID_ROUGHNESS)
    for (const mu of PEAK_NDOTV) {
      const v = direction(mu, 0);
      const l = direction(mu, Math.PI);
      points.push({ point: { NdotV: mu, NdotL: mu, phi: Math.PI, roughness, v, l }, sample: { material: { ...white, roughness }, n: NORMAL, v, l } });
    }
  return pointsAndSamples(points);
}

/** Grid points of a named input set (see ReferenceInputs), with their samples. */
function referencePoints(inputs: ReferenceInputs): { points: { point: GridPoint; sample: BrdfSample }[]; samples: BrdfSample[] } {
  const { brdf: grid, brdfSamples } = sharedGrids();
  switch (inputs) {
    case 'grid':
      return { points: grid, samples: brdfSamples };
    case 'roughness-peak':
      return roughnessPeak();
  }
}

async function checkReference(evaluator: ProbeEvaluator, target: CheckTarget, inputs: ReferenceInputs, explain?: string): Promise<CheckResult> {
  type Input = { sample: BrdfSample; NdotV: number } | { args: TermArgs };
  let worst: { ratio: number; where: CheckWhere; value: number; reference: number; label: string; input?: Input } = {
    ratio: 0,
    where: {},
    value: 0,
    reference: 0,
    label: '',
  };
  const note = (value: number, reference: number, where: CheckWhere, label: string, input: Input) => {
    const ratio = referenceErrorRatio(value, reference);
    if (!(ratio <= worst.ratio)) worst = { ratio, where, value, reference, label, input };
  };
  if (target === 'brdf') {
    const { points, samples } = referencePoints(inputs);
    const values = await evaluator.brdf(samples);
    points.forEach((p, k) => {
      const mine = brdfChannels(values[k]!);
      const ref = brdfChannels(referenceBrdf(p.sample));
      mine.forEach((c, i) => {
        note(c.value, ref[i]!.value, { ...pointWhere(p.point), metallic: p.sample.material.metallic }, c.label, { sample: p.sample, NdotV: p.point.NdotV });
      });
    });
  } else {
    const grid = await evaluateTermGrid(evaluator);
    for (const g of grid) note(g.value[target], referenceTerms(g.args)[target], termWhere(target, g.args, g.point.roughness), target, { args: g.args });
  }
  const what = TERM_LABEL[target];
  const name = explain ? `Matches the reference (${inputs.replace('-', ' ')})` : `Matches the reference ${what}`;
  const relative = Math.abs(worst.value - worst.reference) / Math.max(Math.abs(worst.reference), REFERENCE_ABSOLUTE_TOLERANCE);
  if (worst.ratio <= 1)
    return {
      name,
      passed: true,
      worst: relative,
      tolerance: REFERENCE_RELATIVE_TOLERANCE,
      message: `Your ${what} agrees with the reference everywhere it was tested.`,
    };
  const how = Number.isFinite(worst.value) ? `yours ${fmt(worst.value)}, the reference ${fmt(worst.reference)}` : `yours is ${worst.value}`;
  return {
    name,
    passed: false,
    worst: nanAsInfinity(relative),
    tolerance: REFERENCE_RELATIVE_TOLERANCE,
    message: `${explain ? `${explain} ` : ''}Your ${what}${target === 'brdf' ? ` (${worst.label})` : ''} differs from the reference at ${describePoint(worst.where)}: ${how}.`,
    where: worst.where,
    ...(worst.input ? { plot: await referencePlot(evaluator, target, worst.input, worst.label) } : {}),
  };
}

/** The failed comparison as a curve through its worst input (check-sweep.ts). */
function referencePlot(
  evaluator: ProbeEvaluator,
  target: CheckTarget,
  input: { sample: BrdfSample; NdotV: number } | { args: TermArgs },
  label: string,
): Promise<CheckPlot> {
  if ('sample' in input) return brdfSweepPlot(evaluator, input.sample, input.NdotV, label);
  return termSweepPlot(evaluator, target as TermName, (input as { args: TermArgs }).args, TERM_LABEL[target]);
}

// ---------------------------------------------------------------------------------------------
// The Fresnel factor, apart from D and G

/** Mirror configurations (h = n, so v.h = n.v) of the Fresnel-factor check, by incidence. */
export const FRESNEL_FACTOR_NDOTV: Record<'normal' | 'grazing', readonly number[]> = {
  normal: [0.9, 0.95, 1],
  grazing: [0.05, 0.1, 0.2],
};
const FRESNEL_FACTOR_ROUGHNESS = 0.5;

async function checkFresnelFactor(evaluator: ProbeEvaluator, incidence: 'normal' | 'grazing'): Promise<CheckResult> {
  const cosines = FRESNEL_FACTOR_NDOTV[incidence];
  const dielectric = GRID_MATERIALS[0]!;
  const metal = GRID_MATERIALS[3]!;
  const samples: BrdfSample[] = cosines.flatMap((mu) => {
    const v = viewDirection(mu);
    const l: Vec3 = [-v[0], 0, v[2]];
    return [dielectric, metal].map((m) => ({ material: { ...m, roughness: FRESNEL_FACTOR_ROUGHNESS }, n: NORMAL, v, l }));
  });
  const values = await evaluator.brdf(samples);
  let worst = { ratio: 0, NdotV: 1, mine: 0, reference: 0 };
  cosines.forEach((NdotV, k) => {
    const factor = (f: BrdfSampleValue[], i: number) => f[i]!.specular[0] / f[i + 1]!.specular[0];
    const mine = factor(values, 2 * k);
    const refs = [samples[2 * k]!, samples[2 * k + 1]!].map(referenceBrdf);
    const reference = factor(refs, 0);
    const ratio = Number.isFinite(mine) ? referenceErrorRatio(mine, reference) : Infinity;
    if (!(ratio <= worst.ratio)) worst = { ratio, NdotV, mine, reference };
  });
  const name = incidence === 'normal' ? 'Dielectric F0' : 'Fresnel toward grazing';
  const where: CheckWhere = { NdotV: worst.NdotV, VdotH: worst.NdotV, roughness: FRESNEL_FACTOR_ROUGHNESS, metallic: 0 };
  const relative = Math.abs(worst.mine - worst.reference) / Math.max(worst.reference, REFERENCE_ABSOLUTE_TOLERANCE);
  const result = { name, worst: nanAsInfinity(relative), tolerance: REFERENCE_RELATIVE_TOLERANCE, where };
  const mine = Number.isFinite(worst.mine) ? fmt(worst.mine) : 'not a number';
  if (worst.ratio <= 1)
    return {
      ...result,
      passed: true,
      message:
        incidence === 'normal'
          ? "Seen head-on, a white dielectric's highlight is 0.04 of a white metal's: F0 = 0.04, as for glass or plastic."
          : "Toward grazing, a dielectric's highlight grows toward a metal's, as Fresnel says.",
    };
  return {
    ...result,
    passed: false,
    message:
      incidence === 'normal'
        ? `Seen head-on (v.h = ${fmt(worst.NdotV)}), a white dielectric's highlight should be ${fmt(worst.reference)} of a white metal's (F0 = 0.04 for glass, plastic, paint); yours is ${mine}.`
        : `Toward grazing (v.h = ${fmt(worst.NdotV)}), a dielectric's highlight should grow to ${fmt(worst.reference)} of a metal's (Fresnel: F rises from F0 to 1); yours is ${mine}.`,
  };
}
