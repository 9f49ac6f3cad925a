/** Controls from the reader's source: good annotations become schema parameters, bad ones a message at their line. */
import { describe, expect, it } from 'vitest';
import { parseAnnotations } from '../../../src/gl/playground/annotations';

describe('parseAnnotations', () => {
  it('a @slider, @color and @toggle on uniforms become a number, colour and boolean parameter', () => {
    const text = [
      'uniform float uSheen; // @slider 0 2 0.5 "Sheen"',
      'uniform vec3 uTint;   // @color #FF8800 "Tint"',
      'uniform bool uSharp;  // @toggle on',
      'float D_GGX(float NdotH, float NxH2, float alpha) { return uSheen; }',
    ].join('\n');
    const { controls, problems } = parseAnnotations(text);
    expect(problems).toEqual([]);
    expect(controls.map((c) => [c.uniform, c.kind, c.line])).toEqual([
      ['uSheen', 'slider', 1],
      ['uTint', 'color', 2],
      ['uSharp', 'toggle', 3],
    ]);
    expect(controls[0]!.param).toMatchObject({ type: 'number', min: 0, max: 2, default: 0.5, label: 'Sheen' });
    expect(controls[1]!.param).toMatchObject({ type: 'color', default: '#ff8800', label: 'Tint' });
    // Without a label the uniform's name is the label.
    expect(controls[2]!.param).toMatchObject({ type: 'boolean', default: true, label: 'uSharp' });
  });

  it.each([
    ['uniform float uA; // @slider 1 0 0.5', /min 1 must be below max 0/],
    ['uniform float uA; // @slider 0 1 2', /default 2 is outside 0 to 1/],
    ['uniform float uA; // @slider 0 one 0.5', /"one" is not a number/],
    ['uniform float uA; // @slider 0 1', /needs min, max and default/],
    ['uniform vec3 uA; // @slider 0 1 0.5', /needs a float uniform; uA is vec3/],
    ['uniform vec3 uA; // @color red', /one sRGB hex default/],
    ['uniform float uA; // @toggle maybe', /on or off/],
    ['uniform float uA; // @slidr 0 1 0.5', /@slidr is not an annotation/],
    ['float x = 1.0; // @slider 0 1 0.5', /belongs on the line of a uniform/],
  ])('%s: no control, a message at its line and column', (line, message) => {
    const { controls, problems } = parseAnnotations(`// line 1\n${line}`);
    expect(controls).toEqual([]);
    expect(problems).toHaveLength(1);
    expect(problems[0]).toMatchObject({ line: 2, column: line.indexOf('@') + 1 });
    expect(problems[0]!.message).toMatch(message);
  });

  it('an annotation inside a block comment is not read as a uniform declaration', () => {
    const { controls, problems } = parseAnnotations('/* uniform float uA; */ // @slider 0 1 0.5');
    expect(controls).toEqual([]);
    expect(problems[0]!.message).toMatch(/belongs on the line of a uniform/);
  });
});
