/**
 * Every program of <pbr-furnace> (ground truth and fast path for each geometry model, with and
 * without multi-scatter, and the display), compiled by glslangValidator as GLSL ES 3.00, so a
 * broken furnace shader fails here in seconds with its original file:line instead of in a browser.
 */
import { spawnSync } from 'node:child_process';
import { mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { afterAll, describe, expect, it } from 'vitest';
import { GEOMETRY_MODELS } from '../../src/brdf/index';
import { buildFurnaceShaders } from '../../src/gl/furnace';
import { translateShaderLog } from '../../src/gl/shaderLoader';

const GLSLANG = process.env.GLSLANG_VALIDATOR ?? 'glslangValidator';
const dir = mkdtempSync(join(tmpdir(), 'pbr-furnace-glsl-'));
afterAll(() => rmSync(dir, { recursive: true, force: true }));

function compile(name: string, code: string, stage: 'vert' | 'frag'): string {
  const path = join(dir, `${name}.${stage}`);
  writeFileSync(path, code);
  const run = spawnSync(GLSLANG, [path], { encoding: 'utf8' });
  if (run.error) throw new Error(`${GLSLANG} not found (apt-get install glslang-tools): ${run.error.message}`);
  return run.status === 0 ? '' : translateShaderLog(`${run.stdout}${run.stderr}`);
}

describe('furnace shaders compile (glslangValidator, GLSL ES 3.00)', () => {
  const cases: [string, ReturnType<typeof buildFurnaceShaders>][] = [['display', buildFurnaceShaders('display')]];
  for (const geometry of GEOMETRY_MODELS)
    for (const ms of [false, true])
      for (const entry of ['truth', 'fast'] as const) cases.push([`${entry}-${geometry}-${ms ? 'ms' : 'ss'}`, buildFurnaceShaders(entry, geometry, ms)]);

  it.each(cases)('%s', (name, { vertex, fragment }) => {
    expect(compile(`${name}-vs`, vertex.code, 'vert')).toBe('');
    expect(compile(`${name}-fs`, fragment.code, 'frag')).toBe('');
  });
});
