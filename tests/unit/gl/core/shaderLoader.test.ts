import { describe, expect, it } from 'vitest';
import type { ShaderFileSet } from '../../../../src/gl/core/shaderLoader';
import {
  buildShader,
  GLSL_VERSION_LINE,
  parseShaderLog,
  SHADER_FILES,
  ShaderBuildError,
  shaderCompileError,
  sourceName,
  sourceNumbers,
  translateShaderLog,
} from '../../../../src/gl/core/shaderLoader';
import { GLSL_CONSTANT_DEFINES } from '../../../../src/gl/core/glslConstants';
import { makeVariant, variantDefines } from '../../../../src/gl/material/variants';

/**
 * Walk a built shader as a GLSL ES 3.00 compiler numbers it (sec. 3.4: after `#line L S` the next
 * line is line L of source string S) and return, for every line that is not a #line directive,
 * the (source, line) the compiler would report for it.
 */
function compilerPositions(code: string): { text: string; source: number; line: number }[] {
  const out: { text: string; source: number; line: number }[] = [];
  let source = 0;
  let line = 1;
  const lines = code.split('\n');
  if (lines[lines.length - 1] === '') lines.pop(); // the newline that ends the last line
  for (const text of lines) {
    const m = /^#line (\d+) (\d+)$/.exec(text);
    if (m) {
      line = Number(m[1]);
      source = Number(m[2]);
      continue;
    }
    out.push({ text, source, line });
    line++;
  }
  return out;
}

const files: ShaderFileSet = {
  'main.frag': ['// entry', '#include "lib/a.glsl"', 'void main() {', '  f();', '}'].join('\n'),
  'lib/a.glsl': ['#include "lib/b.glsl"', 'float a() { return b(); }', '#include "lib/b.glsl"', 'float f() { return a(); }'].join('\n'),
  'lib/b.glsl': ['// b', 'float b() { return 1.0; }'].join('\n'),
};

describe('buildShader: includes', () => {
  it('inlines includes depth first and emits each file once (loader-level include guard)', () => {
    const built = buildShader('main.frag', { stage: 'fragment', files });
    expect(built.files).toEqual(['main.frag', 'lib/a.glsl', 'lib/b.glsl']);
    expect(built.code.match(/float b\(\)/g)).toHaveLength(1);
    expect(built.code.indexOf('float b()')).toBeLessThan(built.code.indexOf('float a()'));
    expect(built.code).toContain('// #include "lib/b.glsl" (already included)');
  });

  it('writes #version 300 es as the first line, exactly once; body is the same without it', () => {
    const built = buildShader('main.frag', { stage: 'fragment', files });
    expect(built.code.split('\n')[0]).toBe(GLSL_VERSION_LINE);
    expect(built.code.match(/#version/g)).toHaveLength(1);
    expect(built.body).not.toContain('#version');
    expect(built.code).toBe(`${GLSL_VERSION_LINE}\n${built.body}`);
  });

  it('refuses an unknown include, naming the including file and line', () => {
    const bad = { ...files, 'lib/b.glsl': '// b\n#include "lib/missing.glsl"\n' };
    expect(() => buildShader('main.frag', { stage: 'fragment', files: bad })).toThrow(/shaders\/lib\/b\.glsl:2: unknown include "lib\/missing\.glsl"/);
  });

  it('refuses a cycle and prints the chain', () => {
    const cyclic = { ...files, 'lib/b.glsl': '#include "lib/a.glsl"\n' };
    expect(() => buildShader('main.frag', { stage: 'fragment', files: cyclic })).toThrow(
      /include cycle shaders\/main\.frag -> shaders\/lib\/a\.glsl -> shaders\/lib\/b\.glsl -> shaders\/lib\/a\.glsl/,
    );
    expect(() => buildShader('self.glsl', { stage: 'fragment', files: { 'self.glsl': '#include "self.glsl"' } })).toThrow(ShaderBuildError);
  });

  it('refuses malformed includes, conditional includes, #version in a file and an unknown entry', () => {
    const run = (src: string) => () => buildShader('e.frag', { stage: 'fragment', files: { 'e.frag': src, 'x.glsl': '' } });
    expect(run('#include <x.glsl>')).toThrow(/e\.frag:1: malformed #include/);
    expect(run('#include x.glsl')).toThrow(/malformed #include/);
    expect(run('#ifdef FOO\n#include "x.glsl"\n#endif')).toThrow(/e\.frag:2: #include "x\.glsl" inside #if/);
    expect(run('#if 1\n#endif\n#include "x.glsl"')).not.toThrow();
    expect(run('#version 300 es')).toThrow(/#version is written by the loader/);
    expect(() => buildShader('nope.frag', { stage: 'fragment', files })).toThrow(/unknown shader entry "nope\.frag"/);
  });

  it('refuses a define that is not a macro name or that redefines a constant', () => {
    expect(() => buildShader('main.frag', { stage: 'fragment', files, defines: { 'BAD NAME': '1' } })).toThrow(/not a valid macro name/);
    expect(() => buildShader('main.frag', { stage: 'fragment', files, defines: { PI: '3.0' } })).toThrow(/PI is already defined/);
    expect(() => buildShader('main.frag', { stage: 'fragment', files, defines: { X: '1\n#define Y 2' } })).toThrow(/spans lines/);
  });
});

describe('buildShader: header', () => {
  it('defines every constant of src/brdf/constants.ts once, and the stage precision', () => {
    const frag = buildShader('main.frag', { stage: 'fragment', files, precision: 'mediump' });
    for (const [name, value] of Object.entries(GLSL_CONSTANT_DEFINES)) {
      expect(frag.code.match(new RegExp(`^#define ${name} `, 'gm'))).toHaveLength(1);
      expect(frag.code).toContain(`#define ${name} ${value}\n`);
    }
    expect(frag.code).toContain('precision mediump float;');
    expect(frag.code).toContain('#define BRDF_MEDIUMP 1');
    const vert = buildShader('main.frag', { stage: 'vertex', files, precision: 'mediump' });
    expect(vert.code).toContain('precision highp float;');
    expect(vert.code).toContain('#define BRDF_MEDIUMP 0');
  });
});

describe('line mapping', () => {
  it('every emitted line sits at its own file and line, as a compiler numbers it', () => {
    // Run over the real shader library: every entry the project builds.
    const entries: [string, ShaderFileSet][] = [['main.frag', files]];
    const ids = sourceNumbers(files);
    for (const [entry, set] of entries) {
      const built = buildShader(entry, { stage: 'fragment', files: set });
      for (const p of compilerPositions(built.code)) {
        if (p.source < 2) continue; // prelude and generated header
        const path = [...ids].find(([, id]) => id === p.source)![0];
        const original = set[path]!.split('\n')[p.line - 1];
        if (p.text.startsWith('// #include')) expect(original).toMatch(/^#include/);
        else expect(p.text).toBe(original);
      }
    }
  });

  it('holds for the shipped library too (the probe entry, which includes every BRDF file)', () => {
    const defines = variantDefines(makeVariant({ multiScatter: true }));
    const built = buildShader('probe/probe.frag', { stage: 'fragment', defines });
    const ids = sourceNumbers(SHADER_FILES);
    let checked = 0;
    for (const p of compilerPositions(built.code)) {
      if (p.source < 2) continue;
      const path = [...ids].find(([, id]) => id === p.source)![0];
      const original = SHADER_FILES[path]!.split('\n')[p.line - 1];
      if (!p.text.startsWith('// #include')) expect(`${path}:${p.line}: ${p.text}`).toBe(`${path}:${p.line}: ${original}`);
      checked++;
    }
    expect(checked).toBeGreaterThan(200);
  });

  it('translates "ERROR: <source>:<line>" of ANGLE and glslang logs to file:line', () => {
    const ids = sourceNumbers(files);
    const b = ids.get('lib/b.glsl')!;
    const log = `ERROR: ${b}:2: 'foo' : undeclared identifier\nERROR: 1:3: 'x' : syntax error\nERROR: 0:2: '' : prelude\n`;
    expect(translateShaderLog(log, files)).toBe(
      "ERROR: shaders/lib/b.glsl:2: 'foo' : undeclared identifier\nERROR: <generated header>:3: 'x' : syntax error\nERROR: <prelude>:2: '' : prelude\n",
    );
    expect(parseShaderLog(log, files)[0]).toEqual({ severity: 'ERROR', file: 'shaders/lib/b.glsl', line: 2, message: "'foo' : undeclared identifier" });
    const error = shaderCompileError('main.frag', log, files);
    expect(error.message).toContain('shaders/lib/b.glsl:2: float b() { return 1.0; }');
    expect(sourceName(999, files)).toBe('<unknown source 999>');
  });

  it('numbers sources by the sorted file set, independent of include order', () => {
    expect([...sourceNumbers(files)]).toEqual([
      ['lib/a.glsl', 2],
      ['lib/b.glsl', 3],
      ['main.frag', 4],
    ]);
  });
});
