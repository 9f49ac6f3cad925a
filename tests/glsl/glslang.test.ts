/**
 * Every shader variant the project builds, compiled by glslangValidator (Khronos' reference
 * GLSL front end, Debian package glslang-tools) as GLSL ES 3.00: material programs (see
 * variantCoverage.ts for which variants), the GPU probe for every model and precision, the DFG
 * LUT generator. Runs in Node before the browser tests (npm run test:glsl), so a shader that
 * does not compile fails in seconds, with the original file:line.
 */
import { describe, expect, it } from 'vitest';
import { allModels, GEOMETRY_MODELS } from '../../src/brdf/index';
import type { ShaderFileSet } from '../../src/gl/core/shaderLoader';
import { buildShader } from '../../src/gl/core/shaderLoader';
import { buildMaterialShaders } from '../../src/gl/material/programs';
import { coveredVariants, DIMENSIONS, pairwiseRows } from './variantCoverage';
import { buildDfgLutShaders, buildProbeShaders } from '../gpu/probePrograms';
import { DFG_LUT_STRATEGIES } from '../../src/gl/lut/defines';
import { type Checked, compileAll, report } from './glslang';

describe('glslangValidator: every shader variant compiles as GLSL ES 3.00', () => {
  it('the covering set reaches every pair of variant choices', () => {
    // Sanity of the generator itself: recount the pairs its rows contain.
    const sizes = DIMENSIONS.map((d) => d.values.length);
    const rows = pairwiseRows(sizes);
    let pairs = 0;
    for (let i = 0; i < sizes.length; i++) for (let j = i + 1; j < sizes.length; j++) pairs += sizes[i]! * sizes[j]!;
    const seen = new Set(rows.flatMap((r) => r.flatMap((a, i) => r.slice(i + 1).map((b, dj) => `${i}:${a}|${i + 1 + dj}:${b}`))));
    expect(seen.size).toBe(pairs);
  });

  it('material programs (vertex once, fragment per variant)', () => {
    const variants = coveredVariants();
    expect(variants.length).toBeGreaterThan(96);
    const shaders: Checked[] = [{ label: 'material.vert', built: buildMaterialShaders(variants[0]!).vertex }];
    for (const v of variants) shaders.push({ label: `material.frag ${JSON.stringify(v)}`, built: buildMaterialShaders(v).fragment });
    const failures = compileAll(shaders);
    expect(failures.size, report(failures)).toBe(0);
    console.log(`glslang: ${shaders.length} material shaders compiled`);
  });

  it('the GPU probe for every model, highp and mediump', () => {
    const shaders: Checked[] = [{ label: 'fullscreen.vert', built: buildProbeShaders().vertex }];
    for (const model of allModels())
      for (const precision of ['highp', 'mediump'] as const)
        shaders.push({ label: `probe.frag ${JSON.stringify(model)} ${precision}`, built: buildProbeShaders(model, precision).fragment });
    const failures = compileAll(shaders);
    expect(failures.size, report(failures)).toBe(0);
  });

  it('the DFG LUT generator for every strategy and geometry model', () => {
    const shaders: Checked[] = [];
    for (const geometry of GEOMETRY_MODELS)
      for (const strategy of DFG_LUT_STRATEGIES)
        for (const dominantDirection of [true, false])
          shaders.push({
            label: `dfgLut.frag ${geometry} ${strategy}${dominantDirection ? '' : ' (no direction)'}`,
            built: buildDfgLutShaders({ size: 32, samples: 256, strategy, geometry, dominantDirection }).fragment,
          });
    const failures = compileAll(shaders);
    expect(failures.size, report(failures)).toBe(0);
  });
});

describe('glslangValidator: errors come back as the original file and line', () => {
  const files: ShaderFileSet = {
    'entry.frag': ['#include "lib/ok.glsl"', '#include "lib/bad.glsl"', 'out highp vec4 c;', 'void main() { c = vec4(ok() + bad()); }'].join('\n'),
    'lib/ok.glsl': ['// fine', 'float ok() {', '  return 1.0;', '}'].join('\n'),
    'lib/bad.glsl': ['// line 1', 'float bad() {', '  return undeclaredThing;', '}'].join('\n'),
  };

  it('an undeclared identifier on line 3 of an included file is reported there, and only that shader fails in a batch', () => {
    const good = buildShader('lib/ok.glsl', { stage: 'fragment', files: { ...files, 'lib/ok.glsl': 'out highp vec4 c;\nvoid main() { c = vec4(1.0); }' } });
    const bad = buildShader('entry.frag', { stage: 'fragment', files });
    const failures = compileAll(
      [
        { label: 'good 1', built: good },
        { label: 'entry', built: bad },
        { label: 'good 2', built: good },
      ],
      files,
    );
    expect([...failures.keys()]).toEqual(['entry']);
    expect(failures.get('entry')).toMatch(/ERROR: shaders\/lib\/bad\.glsl:3: 'undeclaredThing' : undeclared identifier/);
  });

  it('an error in the entry after an include keeps the entry numbering', () => {
    const broken = {
      ...files,
      'lib/bad.glsl': 'float bad() { return 2.0; }',
      'entry.frag': files['entry.frag']!.replace('vec4(ok() + bad())', 'vec4(ok() + bad() + nope)'),
    };
    const failures = compileAll([{ label: 'entry', built: buildShader('entry.frag', { stage: 'fragment', files: broken }) }], broken);
    expect(failures.get('entry')).toMatch(/ERROR: shaders\/entry\.frag:4: 'nope' : undeclared identifier/);
  });
});
