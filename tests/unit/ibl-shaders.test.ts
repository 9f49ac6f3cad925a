/**
 * Every IBL program (src/gl/ibl/programs.ts) compiles as GLSL ES 3.00 under glslangValidator, for
 * every geometry model, and its errors would name shaders/ibl/<file>:<line>. Runs in Node in
 * seconds, before any browser test meets the shaders.
 */
import { spawnSync } from 'node:child_process';
import { mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { afterAll, describe, expect, it } from 'vitest';
import { GEOMETRY_MODELS } from '../../src/brdf/index';
import { translateShaderLog } from '../../src/gl/shaderLoader';
import { buildIblShaders, IBL_ENTRIES, type IblProgram } from '../../src/gl/ibl/programs';

const GLSLANG = process.env.GLSLANG_VALIDATOR ?? 'glslangValidator';
const dir = mkdtempSync(join(tmpdir(), 'pbr-ibl-glslang-'));
afterAll(() => rmSync(dir, { recursive: true, force: true }));

function compile(code: string, stage: 'vert' | 'frag'): string {
  const path = join(dir, `s${Math.random().toString(36).slice(2)}.${stage}`);
  writeFileSync(path, code);
  const run = spawnSync(GLSLANG, [path], { encoding: 'utf8' });
  if (run.error) throw new Error(`${GLSLANG} not found (apt-get install glslang-tools): ${run.error.message}`);
  return run.status === 0 ? '' : translateShaderLog(`${run.stdout}${run.stderr}`);
}

describe('IBL shaders compile (glslangValidator, GLSL ES 3.00)', () => {
  for (const program of Object.keys(IBL_ENTRIES) as IblProgram[])
    for (const geometry of GEOMETRY_MODELS)
      it(`${program} / ${geometry}`, () => {
        const { vertex, fragment } = buildIblShaders(program, geometry);
        expect(compile(vertex.code, 'vert')).toBe('');
        expect(compile(fragment.code, 'frag')).toBe('');
      });
});
