/**
 * Controls from the reader's source: a uniform annotated in its line comment gets a control.
 *
 *   uniform float uSheen; // @slider 0 1 0.5 "Sheen"     min max default, label optional
 *   uniform vec3 uTint;   // @color #ff8800 "Tint"       sRGB hex default; the uniform gets linear RGB
 *   uniform bool uSharp;  // @toggle on "Sharp rim"      on/off or true/false (bool, int or float uniform)
 *
 * Each becomes a schema parameter (src/state/schema.ts), so its control, clamping and messages
 * are the widgets' usual ones. A bad annotation (unknown word, a number that is not one, min not
 * below max, a default outside them, an annotation on a uniform of the wrong type or on a line
 * with no uniform) is a message at its line, and gives no control: never a silent default.
 */
import type { ColorParam, BooleanParam, NumberParam, ParamSpec } from '../../state/schema';
import { blankCommentsAndDirectives } from './glslScan';

export type AnnotationKind = 'slider' | 'color' | 'toggle';

export interface Annotated {
  /** The uniform's name: also the parameter's name and attribute. */
  uniform: string;
  glslType: string;
  kind: AnnotationKind;
  param: ParamSpec;
  line: number;
}

export interface AnnotationProblem {
  line: number;
  column: number;
  message: string;
}

const ANNOTATION = /@(\w+)\b(.*)$/;
const UNIFORM = /\buniform\s+(?:(?:highp|mediump|lowp)\s+)?(\w+)\s+(\w+)\s*;/;
const KINDS: Readonly<Record<AnnotationKind, readonly string[]>> = {
  slider: ['float'],
  color: ['vec3'],
  toggle: ['bool', 'int', 'float'],
};
/** Decimals shown for a slider: enough for a hundredth of its range. */
function digitsFor(range: number): number {
  return Math.max(0, Math.min(4, Math.ceil(-Math.log10(range / 100))));
}

/** Split `0 1 0.5 "Sheen"` into words and the quoted label. */
function words(rest: string): { words: string[]; label: string | undefined } {
  const label = /"([^"]*)"/.exec(rest)?.[1];
  return {
    words: rest
      .replace(/"[^"]*"/, ' ')
      .trim()
      .split(/\s+/)
      .filter(Boolean),
    label,
  };
}

function sliderParam(uniform: string, args: string[], label: string): NumberParam | string {
  if (args.length !== 3) return `@slider needs min, max and default (got ${args.length} number${args.length === 1 ? '' : 's'}): // @slider 0 1 0.5 "Label"`;
  const [min, max, value] = args.map(Number) as [number, number, number];
  const bad = args.find((a) => !Number.isFinite(Number(a)));
  if (bad !== undefined) return `@slider: "${bad}" is not a number`;
  if (!(min < max)) return `@slider: min ${min} must be below max ${max}`;
  if (value < min || value > max) return `@slider: the default ${value} is outside ${min} to ${max}`;
  const range = max - min;
  return { type: 'number', name: uniform, attribute: uniform, label, unit: '', default: value, min, max, step: range / 1000, digits: digitsFor(range) };
}

function colorParam(uniform: string, args: string[], label: string): ColorParam | string {
  const hex = args[0];
  if (args.length !== 1 || hex === undefined || !/^#[0-9a-fA-F]{6}$/.test(hex)) return '@color needs one sRGB hex default: // @color #ff8800 "Label"';
  return { type: 'color', name: uniform, attribute: uniform, label, unit: '', default: hex.toLowerCase() };
}

function toggleParam(uniform: string, args: string[], label: string): BooleanParam | string {
  const word = args[0]?.toLowerCase();
  if (args.length !== 1 || !['on', 'off', 'true', 'false'].includes(word ?? '')) return '@toggle needs on or off: // @toggle on "Label"';
  return { type: 'boolean', name: uniform, attribute: uniform, label, unit: '', default: word === 'on' || word === 'true' };
}

/** One line's annotation: a control, a problem, or null (no annotation on the line). */
function annotationOn(raw: string, code: string, line: number): Annotated | AnnotationProblem | null {
  const comment = raw.indexOf('//');
  if (comment < 0) return null;
  const m = ANNOTATION.exec(raw.slice(comment + 2));
  if (!m) return null;
  const column = comment + 2 + m.index + 1;
  const problem = (message: string): AnnotationProblem => ({ line, column, message });
  const kind = m[1] as AnnotationKind;
  if (!Object.hasOwn(KINDS, kind)) return problem(`@${m[1]} is not an annotation: use @slider, @color or @toggle`);
  const u = UNIFORM.exec(code);
  if (!u) return problem(`@${kind} belongs on the line of a uniform declaration: uniform float uName; // @${kind} ...`);
  const [, glslType, uniform] = u as unknown as [string, string, string];
  if (!KINDS[kind].includes(glslType)) return problem(`@${kind} needs a ${KINDS[kind].join(' or ')} uniform; ${uniform} is ${glslType}`);
  const { words: args, label } = words(m[2] ?? '');
  const name = label?.trim() || uniform;
  const param = kind === 'slider' ? sliderParam(uniform, args, name) : kind === 'color' ? colorParam(uniform, args, name) : toggleParam(uniform, args, name);
  if (typeof param === 'string') return problem(param);
  return { uniform, glslType, kind, param, line };
}

/** The annotated uniforms of a text and the problems of its bad annotations, both in the text's lines. */
export function parseAnnotations(text: string): { controls: Annotated[]; problems: AnnotationProblem[] } {
  const code = blankCommentsAndDirectives(text).split('\n');
  const controls: Annotated[] = [];
  const problems: AnnotationProblem[] = [];
  text.split('\n').forEach((raw, index) => {
    const found = annotationOn(raw, code[index] ?? '', index + 1);
    if (found === null) return;
    if ('message' in found) problems.push(found);
    else if (controls.some((c) => c.uniform === found.uniform))
      problems.push({ line: found.line, column: 1, message: `${found.uniform} already has a control` });
    else controls.push(found);
  });
  return { controls, problems };
}
