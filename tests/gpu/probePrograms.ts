/**
 * How the probe and LUT programs are built: shared by the probe page (tests/gpu/probe.ts) and
 * the glslangValidator check (tests/glsl), so both compile exactly the same sources.
 */
import type { Model, GeometryModel } from '../../src/brdf/index';
import type { BuiltShader } from '../../src/gl/core/shaderLoader';
import { buildShader } from '../../src/gl/core/shaderLoader';
import { dfgLutDefines, type DfgLutStrategy } from '../../src/gl/lut/defines';
import type { MaterialVariant, VariantPrecision } from '../../src/gl/material/variants';
import { makeVariant, variantBuildOptions, variantFromModel, variantKey } from '../../src/gl/material/variants';

/** Lesson switches a probe may turn (everything else of the variant is the model's). */
export type ProbeSwitches = Partial<
  Pick<
    MaterialVariant,
    | 'shading'
    | 'termD'
    | 'termG'
    | 'termF'
    | 'termDiffuse'
    | 'termSpecular'
    | 'mistakeLinearRoughness'
    | 'mistakeNoFresnel'
    | 'mistakeZeroF0'
    | 'mistakeBakedLighting'
  >
>;

export interface ProbeProgramSources {
  key: string;
  vertex: BuiltShader;
  fragment: BuiltShader;
}

/**
 * The probe for a TS Model: the fragment stage is built from the material variant that the site
 * uses for that model (variantFromModel: every term on, no mistake), so the parity tests test
 * the define set the site compiles. `switches` turns lesson switches (terms, mistakes) on top.
 */
export function buildProbeShaders(model: Model = {}, precision: VariantPrecision = 'highp', switches: ProbeSwitches = {}): ProbeProgramSources {
  const variant = variantFromModel(model, makeVariant({ ...switches, precision }));
  const { defines } = variantBuildOptions(variant);
  return {
    key: variantKey(variant),
    vertex: buildShader('fullscreen.vert', { stage: 'vertex' }),
    fragment: buildShader('probe/probe.frag', { stage: 'fragment', precision, defines }),
  };
}

export type LutStrategy = DfgLutStrategy;

export interface DfgLutOptions {
  size: number;
  samples: number;
  strategy: LutStrategy;
  geometry: GeometryModel;
  /** Fit the dominant direction into the third channel (default true). */
  dominantDirection?: boolean;
}

export function buildDfgLutShaders(o: DfgLutOptions): ProbeProgramSources {
  return {
    key: `dfg/${o.geometry}/${o.strategy}/${o.samples}/${o.size}/${o.dominantDirection !== false}`,
    vertex: buildShader('fullscreen.vert', { stage: 'vertex' }),
    fragment: buildShader('lut/dfgLut.frag', { stage: 'fragment', defines: dfgLutDefines(o) }),
  };
}
