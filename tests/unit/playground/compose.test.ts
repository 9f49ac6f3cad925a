/**
 * composeReaderFiles: the reader's functions replace the library's in a built material shader,
 * the library's other functions keep working, #include from the reader resolves, and every loop
 * of the reader's text is bounded. (The driver's error lines are tested with a real compiler in
 * tests/glsl/playground-compose.test.ts; here no GLSL is compiled.)
 */
import { describe, expect, it } from 'vitest';
import { buildShader, SHADER_FILES } from '../../../src/gl/core/shaderLoader';
import { DEFAULT_VARIANT, variantBuildOptions } from '../../../src/gl/material/variants';
import { composeReaderFiles, READER_FILE, READER_LOOP_CAP } from '../../../src/gl/playground/compose';
import { functionDefinitions } from '../../../src/gl/playground/glslScan';

const READER_D_GGX = ['// my NDF', 'float D_GGX(float NdotH, float NxH2, float alpha) {', '  return 0.25; // a marker constant', '}'].join('\n');

function buildMaterialFrag(files: Readonly<Record<string, string>>): string {
  const { defines, precision } = variantBuildOptions(DEFAULT_VARIANT);
  return buildShader('material.frag', { stage: 'fragment', precision, defines, files }).code;
}

function definitionsNamed(code: string, name: string): string[] {
  return functionDefinitions(code)
    .filter((d) => d.name === name)
    .map((d) => code.slice(d.start, d.end));
}

describe('composeReaderFiles', () => {
  it("puts the reader's D_GGX in material.frag in place of the library's: one definition, the reader's", () => {
    const { files, overridden, readerFunctions } = composeReaderFiles(READER_D_GGX);
    expect(overridden).toEqual(['brdf/D_GGX.glsl']);
    expect(readerFunctions).toEqual(['D_GGX']);
    const code = buildMaterialFrag(files);
    const defs = definitionsNamed(code, 'D_GGX');
    expect(defs).toHaveLength(1);
    expect(defs[0]).toContain('return 0.25;');
    // The library's body (its INV_PI normalisation) is gone, and the reader's file is emitted once.
    expect(code).not.toContain('saturateMediump(k * k * INV_PI)');
    expect(code.split(`// my NDF`).length - 1).toBe(1);
  });

  it('keeps the other overloads of a file working when the reader defines only one of them', () => {
    const reader = 'vec3 F_Schlick(float VdotH, vec3 F0) {\n  return F0;\n}';
    const { files, overridden } = composeReaderFiles(reader);
    expect(overridden).toEqual(['brdf/F_Schlick.glsl']);
    const code = buildMaterialFrag(files);
    const overloads = functionDefinitions(code).filter((d) => d.name === 'F_Schlick');
    expect(overloads.map((d) => d.signature).sort()).toEqual(['F_Schlick(float, float)', 'F_Schlick(float, float, float)', 'F_Schlick(float, vec3)']);
    expect(code.slice(overloads.find((d) => d.signature === 'F_Schlick(float, vec3)')!.start)).toMatch(
      /^vec3 F_Schlick\(float VdotH, vec3 F0\) \{\n {2}return F0;/,
    );
    // F_avg_Schlick, after the cut, still defined (and declared before the reader's text, which may call it).
    expect(definitionsNamed(code, 'F_avg_Schlick')).toHaveLength(1);
    expect(code.indexOf('vec3 F_avg_Schlick(vec3 F0);')).toBeLessThan(code.indexOf('return F0;'));
  });

  it("resolves the reader's #include of the library, and an include of a file it overrides becomes a comment (same line count)", () => {
    const reader = [
      '#include "brdf/Lambda_GGX.glsl"',
      '#include "brdf/V_SmithGGXCorrelated.glsl"',
      'float V_SmithGGXCorrelated(float NdotV, float NdotL, float alpha) {',
      '  return 0.25 / (1.0 + Lambda_GGX(NdotV, alpha) + Lambda_GGX(NdotL, alpha)) / (NdotV * NdotL);',
      '}',
    ].join('\n');
    const { files } = composeReaderFiles(reader);
    expect(files[READER_FILE]!.split('\n')).toHaveLength(reader.split('\n').length);
    expect(files[READER_FILE]!.split('\n')[1]).toMatch(/^\/\/ #include "brdf\/V_SmithGGXCorrelated.glsl"/);
    const code = buildMaterialFrag(files);
    expect(definitionsNamed(code, 'Lambda_GGX')).toHaveLength(1);
    expect(code.indexOf('float Lambda_GGX(')).toBeLessThan(code.indexOf('return 0.25 / (1.0 + Lambda_GGX'));
    // G_SmithHeightCorrelated, the file's other function, stays.
    expect(definitionsNamed(code, 'G_SmithHeightCorrelated')).toHaveLength(1);
  });

  it("a reader text defining two files' functions is emitted once, before the first caller", () => {
    const reader = `${READER_D_GGX}\nfloat Fd_Lambert() {\n  return 0.3;\n}`;
    const { files, overridden } = composeReaderFiles(reader);
    expect(overridden).toEqual(['brdf/D_GGX.glsl', 'brdf/Fd_Lambert.glsl']);
    const code = buildMaterialFrag(files);
    expect(definitionsNamed(code, 'Fd_Lambert')).toEqual(['float Fd_Lambert() {\n  return 0.3;\n}']);
    expect(code.indexOf('return 0.3;')).toBeLessThan(code.indexOf('Fd_Lambert() * c'));
  });

  it('a function named like the library one but with other parameters replaces nothing and is reported', () => {
    const reader = 'float D_GGX(float NdotH, float alpha) {\n  return 1.0;\n}';
    const { overridden, mismatched } = composeReaderFiles(reader);
    expect(overridden).toEqual([]);
    expect(mismatched).toEqual([
      { line: 1, declaration: 'float D_GGX(float NdotH, float alpha)', expected: ['float D_GGX(float NdotH, float NxH2, float alpha)'] },
    ]);
  });

  it('bounds every loop of the reader (for, for(;;), while, do-while) without moving a line', () => {
    const reader = [
      'float D_GGX(float NdotH, float NxH2, float alpha) {',
      '  float s = 0.0;',
      '  for (int i = 0; i >= 0; i++) s += 1.0; // never ends by itself',
      '  for (;;) { s += 1.0; }',
      '  while (true) s += 1.0;',
      '  do { s += 1.0; } while (s > 0.0 || NdotH > 0.0);',
      '  /* for (;;) in a comment is not code */',
      '  return s;',
      '}',
    ].join('\n');
    const text = composeReaderFiles(reader).files[READER_FILE]!;
    const lines = text.split('\n');
    expect(lines).toHaveLength(9);
    expect(lines[2]).toBe('  for (int i = 0; pgLoopTick() && ( i >= 0)/*pgLoopCap*/; i++) s += 1.0; // never ends by itself');
    expect(lines[3]).toBe('  for (; pgLoopTick();) { s += 1.0; }');
    expect(lines[4]).toBe('  while (pgLoopTick() && (true)/*pgLoopCap*/) s += 1.0;');
    // the guard parenthesises the whole condition, so || cannot escape it
    expect(lines[5]).toBe('  do { s += 1.0; } while (pgLoopTick() && (s > 0.0 || NdotH > 0.0)/*pgLoopCap*/);');
    expect(lines[6]).toBe('  /* for (;;) in a comment is not code */');
    const cap = composeReaderFiles(reader).files['playground/loopCap.glsl']!;
    expect(cap).toContain(`return pgLoopIterations <= ${READER_LOOP_CAP};`);
  });

  it('leaves the library untouched when the reader defines none of its functions', () => {
    const { files, overridden } = composeReaderFiles('float helper(float x) { return x; }');
    expect(overridden).toEqual([]);
    for (const path of Object.keys(SHADER_FILES)) expect(files[path]).toBe(SHADER_FILES[path]);
  });
});
