/**
 * Where a failed reference check fails, as a curve: the reader's value and the TS reference's
 * along one swept argument, the others held at the worst input the check found, for the plot
 * beside the check (src/widgets/playground/check-plot.ts). One extra probe draw of SWEEP_POINTS
 * inputs, only for a check that failed.
 *
 * What is swept: a term's own argument (D_GGX: the angle of h from n, evenly in angle so the
 * peak at n.h = 1 is resolved; F_Schlick: v.h; G and V: n.l), the whole BRDF over n.v.
 */
import type { Vec3 } from '../../brdf/index';
import { direction, NORMAL, referenceBrdf, referenceTerms } from './check-inputs';
import { sinSquared } from './check-quadrature';
import type { BrdfSample, ProbeEvaluator, TermArgs, TermValues } from './probe';

export const SWEEP_POINTS = 33;

/** A curve of the reader's value against the reference's over one argument, and where the check's worst input lies on it. */
export interface SweepPlot {
  xLabel: string;
  yLabel: string;
  x: number[];
  /** the reader's values */
  y: number[];
  /** the reference's at the same inputs */
  reference: number[];
  /** x of the check's worst input */
  markX: number;
}

type Term = keyof TermValues;

/** The argument a term's sweep varies, and the term's arguments at each of its values. */
function termSweep(term: Term, worst: TermArgs): { xLabel: string; markX: number; args: TermArgs[]; x: number[] } {
  const t = (i: number) => i / (SWEEP_POINTS - 1);
  if (term === 'D_GGX') {
    const x = Array.from({ length: SWEEP_POINTS }, (_, i) => Math.cos((t(i) * Math.PI) / 2));
    return { xLabel: 'n.h', markX: worst.NdotH, x, args: x.map((NdotH) => ({ ...worst, NdotH, NxH2: sinSquared(NdotH) })) };
  }
  const x = Array.from({ length: SWEEP_POINTS }, (_, i) => t(i));
  if (term === 'F_Schlick' || term === 'F_SchlickRGB') return { xLabel: 'v.h', markX: worst.VdotH, x, args: x.map((VdotH) => ({ ...worst, VdotH })) };
  return { xLabel: 'n.l', markX: worst.NdotL, x, args: x.map((NdotL) => ({ ...worst, NdotL })) };
}

/** The reader's term against the reference along the term's argument, through the worst input. */
export async function termSweepPlot(evaluator: ProbeEvaluator, term: Term, worst: TermArgs, label: string): Promise<SweepPlot> {
  const { xLabel, markX, args, x } = termSweep(term, worst);
  const values = await evaluator.terms(args);
  return { xLabel, yLabel: label, x, y: values.map((v) => v[term]), reference: args.map((a) => referenceTerms(a)[term]), markX };
}

const CHANNELS = ['diffuse red', 'diffuse green', 'diffuse blue', 'specular red', 'specular green', 'specular blue'];

function channelOf(f: { diffuse: Vec3; specular: Vec3 }, channel: number): number {
  return channel < 3 ? f.diffuse[channel]! : f.specular[channel - 3]!;
}

/** The reader's BRDF (one channel, as the check named it) against the reference over n.v, l and the material held. */
export async function brdfSweepPlot(evaluator: ProbeEvaluator, worst: BrdfSample, NdotV: number, channelLabel: string): Promise<SweepPlot> {
  const channel = Math.max(0, CHANNELS.indexOf(channelLabel));
  const x = Array.from({ length: SWEEP_POINTS }, (_, i) => Math.max(1e-3, i / (SWEEP_POINTS - 1)));
  const samples: BrdfSample[] = x.map((mu) => ({ ...worst, n: NORMAL, v: direction(mu, 0) }));
  const values = await evaluator.brdf(samples);
  return {
    xLabel: 'n.v',
    yLabel: `BRDF, ${CHANNELS[channel]}`,
    x,
    y: values.map((f) => channelOf(f, channel)),
    reference: samples.map((s) => channelOf(referenceBrdf(s), channel)),
    markX: NdotV,
  };
}
