/**
 * The energy-gain overlay's table (./energy-lookup.ts says what it holds and how a pixel reads
 * it): the reader's BRDF evaluated by the checks' GPU probe at the nodes of the checks' albedo
 * rule (./check-quadrature.ts albedoRule) at each table n.v, summed in float64. Computed once per
 * compile and material-slider change; loaded on demand with the probe.
 */
import type { Material, Vec3 } from '../../brdf/index';
import { alphaFromRoughness } from '../../brdf/index';
import { NORMAL } from './check-inputs';
import { albedoRule, viewDirection } from './check-quadrature';
import { ENERGY_TABLE_MIN_NDOTV, ENERGY_TABLE_SIZE, energyTableNdotV } from './energy-lookup';
import type { ShaderFileSet } from '../core/shaderLoader';
import { type BrdfSample, PlaygroundProbe, type ProbeEvaluator } from './probe';

/** The probe the table is evaluated with: the reader's file set on the page's context (brdf mode only is compiled, on first use). */
export function energyProbe(gl: WebGL2RenderingContext, files: ShaderFileSet): PlaygroundProbe {
  return new PlaygroundProbe(gl, files);
}

/** The albedo rule at every table node, for one lobe width (alpha): light directions and weights. */
type TableRules = { l: Vec3[]; w: number[] }[];

/** Rules of the last few lobe widths (a roughness slider moved back and forth costs nothing the second time). */
const rulesByAlpha = new Map<number, TableRules>();
const RULES_KEPT = 4;

/** The next task: the rules are built a node at a time, so no one task holds the page for long. */
const nextTask = () => new Promise<void>((resolve) => setTimeout(resolve, 0));

/** The rules at every node for alpha, built a node per task (a few to 100 ms each on SwiftShader's CPU here), or from the cache. */
async function tableRules(alpha: number): Promise<TableRules> {
  const hit = rulesByAlpha.get(alpha);
  if (hit) return hit;
  const rules: TableRules = [];
  for (let k = 0; k < ENERGY_TABLE_SIZE; k++) {
    const rule = albedoRule(Math.max(energyTableNdotV(k), ENERGY_TABLE_MIN_NDOTV), alpha);
    rules.push({ l: rule.map((r) => r.l), w: rule.map((r) => r.w) });
    await nextTask();
  }
  if (rulesByAlpha.size >= RULES_KEPT) rulesByAlpha.delete(rulesByAlpha.keys().next().value!);
  rulesByAlpha.set(alpha, rules);
  return rules;
}

/**
 * The table of a material: E of the largest channel (diffuse + specular, red, green or blue)
 * at each node. NaN where the BRDF is not finite at some sample (the NaN overlay marks those).
 */
export async function energyTable(evaluator: ProbeEvaluator, material: Material): Promise<Float32Array> {
  const rules = await tableRules(alphaFromRoughness(material.roughness));
  const samples: BrdfSample[] = [];
  rules.forEach(({ l }, k) => {
    const v = viewDirection(Math.max(energyTableNdotV(k), ENERGY_TABLE_MIN_NDOTV));
    for (const lk of l) samples.push({ material, n: NORMAL, v, l: lk });
  });
  const values = await evaluator.brdf(samples);
  const table = new Float32Array(ENERGY_TABLE_SIZE);
  let from = 0;
  rules.forEach(({ w }, k) => {
    const E = [0, 0, 0];
    for (let i = 0; i < w.length; i++) {
      const f = values[from + i]!;
      for (let c = 0; c < 3; c++) E[c]! += (f.diffuse[c]! + f.specular[c]!) * w[i]!;
    }
    from += w.length;
    table[k] = E.some(Number.isNaN) ? Number.NaN : Math.max(...E);
  });
  return table;
}
