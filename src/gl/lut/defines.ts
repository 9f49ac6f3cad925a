/**
 * The defines of shaders/lut/dfgLut.frag, built in one place for every generator of the DFG LUT:
 * the page's shared LUT (src/gl/lut/dfgLut.ts), the benchmark's (src/gl/ibl/lut.ts) and the GPU
 * tests' raw-WebGL probe (tests/gpu/probePrograms.ts). No three.js here: the probe runs without it.
 */
import type { GeometryModel, SamplingStrategy } from '../../brdf/index';
import { gaussLegendre } from '../../brdf/integrate/gaussLegendre';
import { clippedOrder } from '../../brdf/integrate/splitSum';
import { DOMINANT_DIRECTION_ORDER } from '../../brdf/constants';
import { glslFloat } from '../core/glslConstants';
import { variantDefines, variantFromModel } from '../material/variants';

/** How the LUT shader integrates: Hammersley with NDF or VNDF sampling, or the clipped VNDF product rule. */
export type DfgLutStrategy = SamplingStrategy;
export const DFG_LUT_STRATEGIES: readonly DfgLutStrategy[] = ['ndf', 'vndf', 'vndf-clipped'];

export interface DfgLutDefineOptions {
  geometry: GeometryModel;
  size: number;
  /** Integrand evaluations per texel (the clipped rule uses clippedOrder(samples)^2 of them). */
  samples: number;
  strategy: DfgLutStrategy;
  /** Fit the dominant direction into the third channel (default true; the benchmark times the integration alone without it). */
  dominantDirection?: boolean;
}

const STRATEGY_DEFINE: Record<DfgLutStrategy, string> = {
  ndf: 'STRATEGY_NDF',
  vndf: 'STRATEGY_VNDF',
  'vndf-clipped': 'STRATEGY_VNDF_CLIPPED',
};

/** GLSL array constructor `float[n](a, b, ...)`. */
function glslFloatArray(values: ArrayLike<number>): string {
  return `float[${values.length}](${Array.from(values, glslFloat).join(', ')})`;
}

/** The n-point Gauss-Legendre rule mapped to [0, 1], as GLSL array constructors. */
function unitRule(n: number): { nodes: string; weights: string } {
  const { nodes, weights } = gaussLegendre(n);
  return {
    nodes: glslFloatArray(Array.from(nodes, (x) => (1 + x) / 2)),
    weights: glslFloatArray(Array.from(weights, (w) => w / 2)),
  };
}

/** The rule splitSumClipped uses for `samples` evaluations. */
function clippedRuleDefines(samples: number): Record<string, string> {
  const order = clippedOrder(samples);
  const rule = unitRule(order);
  return { SPLIT_SUM_ORDER: String(order), SPLIT_SUM_GL_NODES: rule.nodes, SPLIT_SUM_GL_WEIGHTS: rule.weights };
}

/** The rule dominantDirectionMix samples the true lobe with (order DOMINANT_DIRECTION_ORDER). */
function dominantDirectionDefines(): Record<string, string> {
  const rule = unitRule(DOMINANT_DIRECTION_ORDER);
  return { DFG_LUT_DOMINANT_DIRECTION: '1', DOMINANT_DIRECTION_GL_NODES: rule.nodes, DOMINANT_DIRECTION_GL_WEIGHTS: rule.weights };
}

export function dfgLutDefines(o: DfgLutDefineOptions): Record<string, string> {
  if (!(o.strategy in STRATEGY_DEFINE)) throw new RangeError(`DFG LUT: unknown strategy "${String(o.strategy)}"`);
  return {
    BRDF_GEOMETRY: variantDefines(variantFromModel({ geometry: o.geometry })).BRDF_GEOMETRY!,
    DFG_LUT_SIZE: String(o.size),
    SPLIT_SUM_SAMPLES: String(o.samples),
    SPLIT_SUM_STRATEGY: STRATEGY_DEFINE[o.strategy],
    ...(o.strategy === 'vndf-clipped' ? clippedRuleDefines(o.samples) : {}),
    ...(o.dominantDirection === false ? {} : dominantDirectionDefines()),
  };
}
