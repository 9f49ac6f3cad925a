/**
 * What the widget reference says about one schema parameter (src/state/schema.ts): its
 * TypeScript type, its default as a JavaScript literal, its range or options and one sentence
 * of description. The custom-elements.json manifest (./reference-manifest.ts) and the reference
 * page (./reference-template.ts) both take their words from here, so they cannot differ from
 * each other or from the schemas that validate the attributes. Types only from src/state: the
 * site's Vite config imports this (through ./pages.ts), and keeps out of the schemas' modules.
 */
import type { NumberParam, ParamSpec } from '../state/schema.ts';

/** The property's TypeScript type, as the element's declarations spell it. */
export function typeText(spec: ParamSpec): string {
  switch (spec.type) {
    case 'number':
      return 'number';
    case 'boolean':
      return 'boolean';
    case 'enum':
      return spec.options.map((o) => `'${o.value}'`).join(' | ');
    case 'color':
      return 'string';
    case 'list':
      return 'number[]';
  }
}

/** The default as a JavaScript literal (the manifest's `default` is source text). */
export function defaultText(spec: ParamSpec): string {
  switch (spec.type) {
    case 'enum':
    case 'color':
      return `'${spec.default}'`;
    case 'list':
      return `[${spec.default.join(', ')}]`;
    default:
      return String(spec.default);
  }
}

function numberRange(spec: NumberParam): string {
  const span = `${spec.min} to ${spec.max}`;
  return spec.integer ? `whole numbers ${span}` : `${span}, step ${spec.step}`;
}

/** What the attribute accepts, in words: a range, the options, the colour or list form. */
export function rangeText(spec: ParamSpec): string {
  switch (spec.type) {
    case 'number':
      return numberRange(spec);
    case 'boolean':
      return 'on or off (present alone: on; "off", "false" or "0": off)';
    case 'enum':
      return spec.options.map((o) => `${o.value} (${o.label})`).join(', ');
    case 'color':
      return 'sRGB hex colour, #rrggbb or #rgb';
    case 'list':
      return `up to ${spec.maxCount} numbers separated by spaces or commas, each ${numberRange(spec.element)}`;
  }
}

/** The label with its unit, then the help sentence: what a control and a tooltip say. */
export function describeParam(spec: ParamSpec): string {
  const label = spec.unit ? `${spec.label} (${spec.unit})` : spec.label;
  return spec.help ? `${label}. ${spec.help}` : `${label}.`;
}

/** The manifest's one description of a parameter: the words, then what it accepts. */
export function manifestDescription(spec: ParamSpec): string {
  return `${describeParam(spec)} Accepts ${rangeText(spec)}.`;
}
