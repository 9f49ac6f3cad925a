/**
 * The playground's composed material shader through glslangValidator (a real GLSL ES 3.00 front
 * end): the reference-equal reader text compiles, and every error of a broken reader text comes
 * back at the reader's own line (readerDiagnostics over the raw log), with its hint.
 */
import { spawnSync } from 'node:child_process';
import { mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { buildShader, SHADER_FILES, type ShaderFileSet } from '../../src/gl/core/shaderLoader';
import { DEFAULT_VARIANT, variantBuildOptions } from '../../src/gl/material/variants';
import { composeReaderFiles, READER_FILE, readerDiagnostics } from '../../src/gl/playground/compose';
import { GLSLANG, requireGlslang } from './glslang';

/** The raw log of one fragment shader (source-string numbers, not yet mapped). */
function rawLog(files: ShaderFileSet): { ok: boolean; log: string } {
  requireGlslang();
  const { defines, precision } = variantBuildOptions(DEFAULT_VARIANT);
  const built = buildShader('material.frag', { stage: 'fragment', precision, defines, files });
  const dir = mkdtempSync(join(tmpdir(), 'pbr-playground-'));
  try {
    const path = join(dir, 'reader.frag');
    writeFileSync(path, built.code);
    const run = spawnSync(GLSLANG, [path], { encoding: 'utf8' });
    return { ok: run.status === 0, log: `${run.stdout}\n${run.stderr}` };
  } finally {
    rmSync(dir, { recursive: true, force: true });
  }
}

/** The library's D_GGX body, as the reader would start from it. */
const REFERENCE_D_GGX = [
  'float D_GGX(float NdotH, float NxH2, float alpha) {',
  '  if (NdotH <= 0.0) return 0.0;',
  '  float a = NdotH * alpha;',
  '  float k = alpha / (NxH2 + a * a);',
  '  return k * k * INV_PI;',
  '}',
];

describe('playground composition through glslangValidator', () => {
  it("a reader's reference D_GGX, with a loop, compiles into material.frag", () => {
    const text = [...REFERENCE_D_GGX.slice(0, 4), '  float s = 0.0;', '  for (int i = 0; i < 4; i++) s += 0.0;', '  return k * k * INV_PI + s;', '}'].join(
      '\n',
    );
    const { ok, log } = rawLog(composeReaderFiles(text).files);
    expect(log).not.toMatch(/ERROR/);
    expect(ok).toBe(true);
  });

  // glslangValidator stops at the first error of these kinds ("compilation terminated"); every
  // error at once is ANGLE's behaviour, tested in Chromium (tests/e2e/playground.spec.ts).
  it.each([
    [3, '  float a = NdotH * undeclaredAlpha;', 'undeclaredAlpha', /Not declared/],
    [5, '  return k * k * INV_PI * 2;', '*', /int and float/],
    [4, '  float k = alpha / (NxH2 + a * a)', 'return', /missing ;/],
  ])('an error on reader line %i is reported there (or at the next token), at the token the message names, with its hint', (line, broken, token, hint) => {
    const lines = [...REFERENCE_D_GGX];
    lines[line - 1] = broken;
    if (line === 4) lines[4] = '  return k * k * INV_PI;';
    const { files } = composeReaderFiles(lines.join('\n'));
    const { ok, log } = rawLog(files);
    expect(ok).toBe(false);
    const diagnostics = readerDiagnostics(log, files);
    // A missing ; is found at the next token, on the next line (the driver's view, and the hint says so).
    const reported = line === 4 ? 5 : line;
    expect(diagnostics[0]).toMatchObject({ line: reported, column: lines[reported - 1]!.indexOf(token) + 1 });
    expect(diagnostics[0]!.hint).toMatch(hint);
  });

  it('an error after a guarded loop keeps its line, and its column is read in the unguarded text', () => {
    const text = [
      'float D_GGX(float NdotH, float NxH2, float alpha) {',
      '  float s = 0.0;',
      '  for (int i = 0; i < 3; i++) s += nope;',
      '  return s;',
      '}',
    ].join('\n');
    const { files } = composeReaderFiles(text);
    expect(files[READER_FILE]).not.toBe(text);
    const diagnostics = readerDiagnostics(rawLog(files).log, files);
    expect(diagnostics).toHaveLength(1);
    expect(diagnostics[0]).toMatchObject({ line: 3, column: text.split('\n')[2]!.indexOf('nope') + 1 });
  });

  it("a wrong return type is reported at the reader's function, naming the library line that calls it", () => {
    const text = ['vec3 D_GGX(float NdotH, float NxH2, float alpha) {', '  return vec3(NdotH);', '}'].join('\n');
    const { files } = composeReaderFiles(text);
    const diagnostics = readerDiagnostics(rawLog(files).log, files);
    expect(diagnostics.length).toBeGreaterThan(0);
    expect(diagnostics[0]).toMatchObject({ line: 1, message: expect.stringMatching(/^shaders\/brdf\/evaluateBrdf\.glsl:\d+: /) });
    expect(SHADER_FILES['brdf/evaluateBrdf.glsl']).toContain('t.D = D_GGX(');
  });
});
