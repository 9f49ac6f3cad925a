/**
 * The energy-gain overlay's table (./energy-lookup.ts says what it holds and how a pixel reads
 * it): the reader's BRDF evaluated by the checks' GPU probe at the nodes of the checks' albedo
 * rule (./check-quadrature.ts albedoRule) at each table n.v, summed in float64. Computed once per
 * compile and material-slider change; loaded on demand with the probe.
 */
import type { Material, Vec3 } from '../../brdf/index';
import { alphaFromRoughness } from '../../brdf/index';
import { NORMAL } from './check-inputs';
import { albedoRule, viewDirection, weightedSum } from './check-quadrature';
import { ENERGY_TABLE_MIN_NDOTV, ENERGY_TABLE_SIZE, energyTableNdotV } from './energy-lookup';
import type { ShaderFileSet } from '../core/shaderLoader';
import { type BrdfSample, PlaygroundProbe, type ProbeEvaluator } from './probe';

/** The probe the table is evaluated with: the reader's file set on the page's context (brdf mode only is compiled, on first use). */
export function energyProbe(gl: WebGL2RenderingContext, files: ShaderFileSet): PlaygroundProbe {
  return new PlaygroundProbe(gl, files);
}

/** The rule's samples for one material: per node, where its samples start and their weights. */
function tableSamples(material: Material): { samples: BrdfSample[]; nodes: { from: number; weights: number[] }[] } {
  const samples: BrdfSample[] = [];
  const nodes: { from: number; weights: number[] }[] = [];
  const alpha = alphaFromRoughness(material.roughness);
  for (let k = 0; k < ENERGY_TABLE_SIZE; k++) {
    const mu = Math.max(energyTableNdotV(k), ENERGY_TABLE_MIN_NDOTV);
    const rule = albedoRule(mu, alpha);
    const v = viewDirection(mu);
    nodes.push({ from: samples.length, weights: rule.map((r) => r.w) });
    for (const { l } of rule) samples.push({ material, n: NORMAL, v, l });
  }
  return { samples, nodes };
}

/**
 * The table of a material: E of the largest channel (diffuse + specular, red, green or blue)
 * at each node. NaN where the BRDF is not finite at some sample (the NaN overlay marks those).
 */
export async function energyTable(evaluator: ProbeEvaluator, material: Material): Promise<Float32Array> {
  const { samples, nodes } = tableSamples(material);
  const values = await evaluator.brdf(samples);
  const table = new Float32Array(ENERGY_TABLE_SIZE);
  nodes.forEach(({ from, weights }, k) => {
    const channel = (c: number) =>
      weightedSum(
        weights.map((_, i) => {
          const f = values[from + i]!;
          return f.diffuse[c]! + f.specular[c]!;
        }),
        weights,
      );
    const E: Vec3 = [channel(0), channel(1), channel(2)];
    table[k] = E.some(Number.isNaN) ? Number.NaN : Math.max(...E);
  });
  return table;
}
