/**
 * Typed parameter schemas: the one description of a widget parameter (name, type, range,
 * default, label, unit) from which its attribute, its property, its control and its validation
 * all derive. Nothing here touches the DOM.
 *
 * Validation never passes bad input on: a value out of range is clamped (and said so), a value
 * that cannot be read (not a number, not one of the options) is refused and the previous value
 * kept (and said so). The caller shows the message on the widget and warns in the console.
 */

import { clip, quoted } from '../format';

interface ParamBase<T> {
  /** Property name (camelCase). */
  readonly name: string;
  /** Attribute name (kebab-case). */
  readonly attribute: string;
  /** Human label for the control. */
  readonly label: string;
  /** Unit shown after the value ('' for none). */
  readonly unit: string;
  readonly default: T;
  /** One sentence for tooltips and docs. */
  readonly help?: string;
}

export interface NumberParam extends ParamBase<number> {
  readonly type: 'number';
  readonly min: number;
  readonly max: number;
  /** Slider step; also how finely keyboard arrows move it. */
  readonly step: number;
  /** Decimals in value text. */
  readonly digits: number;
  /** Whole numbers only (non-integers are rounded, with a message). */
  readonly integer?: boolean;
}

export interface BooleanParam extends ParamBase<boolean> {
  readonly type: 'boolean';
}

export interface EnumOption<T extends string> {
  readonly value: T;
  readonly label: string;
}

export interface EnumParam<T extends string = string> extends ParamBase<T> {
  readonly type: 'enum';
  readonly options: readonly EnumOption<T>[];
}

/** A colour as sRGB hex '#rrggbb' (what a colour picker speaks); convert to linear to shade. */
export interface ColorParam extends ParamBase<string> {
  readonly type: 'color';
}

/**
 * A short list of numbers (the furnace's roughness and metallic rows), written as an attribute
 * like "0.25 0.5 1" (spaces or commas) or as an array. Each element is checked as `element`
 * would be; more than `maxCount` elements keeps the first `maxCount`.
 */
export interface ListParam extends ParamBase<readonly number[]> {
  readonly type: 'list';
  readonly element: NumberParam;
  readonly maxCount: number;
}

export type ParamSpec = NumberParam | BooleanParam | EnumParam | ColorParam | ListParam;

export type Schema = Readonly<Record<string, ParamSpec>>;

type ValueOf<P extends ParamSpec> = P extends NumberParam
  ? number
  : P extends BooleanParam
    ? boolean
    : P extends EnumParam<infer T>
      ? T
      : P extends ColorParam
        ? string
        : P extends ListParam
          ? number[]
          : never;

/** The value object a schema describes: `{ roughness: number, geometry: 'schlick-ggx' | ... }`. */
export type Values<S extends Schema> = { -readonly [K in keyof S]: ValueOf<S[K]> };

export function defaults<S extends Schema>(schema: S): Values<S> {
  const out: Record<string, unknown> = {};
  for (const [key, spec] of Object.entries(schema)) out[key] = spec.type === 'list' ? [...spec.default] : spec.default;
  return out as Values<S>;
}

/** Outcome of checking one input: accepted (maybe clamped, with a message) or refused. */
export type Checked<T> = { readonly ok: true; readonly value: T; readonly message?: string } | { readonly ok: false; readonly message: string };

/** An input as a message quotes it: JSON-like, at most QUOTE_MAX characters (src/format.ts). */
function show(raw: unknown): string {
  if (typeof raw === 'string') return quoted(raw);
  if (typeof raw === 'number' || typeof raw === 'boolean' || raw === null || raw === undefined) return String(raw);
  if (typeof raw === 'bigint') return `${raw}n`;
  try {
    return clip(JSON.stringify(raw) ?? typeof raw);
  } catch {
    return typeof raw;
  }
}

/**
 * Decimal notation only (HTML's floating-point number, with an optional + and leading dot):
 * Number() alone would also read "0x10", "0o20" and "0b10000" as 16.
 */
const DECIMAL = /^[+-]?(\d+\.?\d*|\.\d+)(e[+-]?\d+)?$/i;

export function formatValue(spec: ParamSpec, value: unknown): string {
  switch (spec.type) {
    case 'number': {
      const n = typeof value === 'number' ? value.toFixed(spec.digits) : String(value);
      return spec.unit ? `${n} ${spec.unit}` : n;
    }
    case 'boolean':
      return value ? 'on' : 'off';
    case 'enum': {
      const opt = spec.options.find((o) => o.value === value);
      return opt ? opt.label : String(value);
    }
    case 'color':
      return `${String(value)} (sRGB)`;
    case 'list':
      return Array.isArray(value) ? value.join(' ') : String(value);
  }
}

function checkNumber(spec: NumberParam, raw: unknown, previous: number): Checked<number> {
  let x: number;
  if (typeof raw === 'number') x = raw;
  else if (typeof raw === 'string' && DECIMAL.test(raw.trim())) x = Number(raw.trim());
  else x = Number.NaN;
  if (!Number.isFinite(x)) {
    const what = typeof raw === 'string' && Number.isFinite(Number(raw)) && raw.trim() !== '' ? 'a decimal number' : 'a number';
    return { ok: false, message: `${spec.attribute}=${show(raw)} is not ${what}; kept ${formatValue(spec, previous)}.` };
  }
  let message: string | undefined;
  if (spec.integer && !Number.isInteger(x)) {
    const r = Math.round(x);
    message = `${spec.attribute}=${show(raw)} is not a whole number; rounded to ${r}.`;
    x = r;
  }
  if (x < spec.min || x > spec.max) {
    const c = Math.min(spec.max, Math.max(spec.min, x));
    message = `${spec.attribute}=${show(raw)} is outside [${spec.min}, ${spec.max}]; clamped to ${formatValue(spec, c)}.`;
    x = c;
  }
  return message ? { ok: true, value: x, message } : { ok: true, value: x };
}

/** Attribute-style booleans: present/"" /true/on/1 and false/off/0. */
function checkBoolean(spec: BooleanParam, raw: unknown, previous: boolean): Checked<boolean> {
  if (typeof raw === 'boolean') return { ok: true, value: raw };
  if (typeof raw === 'string') {
    const s = raw.trim().toLowerCase();
    if (s === '' || s === 'true' || s === 'on' || s === '1' || s === spec.attribute) return { ok: true, value: true };
    if (s === 'false' || s === 'off' || s === '0') return { ok: true, value: false };
  }
  return {
    ok: false,
    message: `${spec.attribute}=${show(raw)} is not on/off (true/false); kept ${formatValue(spec, previous)}.`,
  };
}

function checkEnum(spec: EnumParam, raw: unknown, previous: string): Checked<string> {
  const s = typeof raw === 'string' ? raw.trim() : raw;
  const hit = spec.options.find((o) => o.value === s);
  if (hit) return { ok: true, value: hit.value };
  const names = spec.options.map((o) => o.value).join(', ');
  return { ok: false, message: `${spec.attribute}=${show(raw)} is not one of ${names}; kept ${previous}.` };
}

const HEX6 = /^#?([0-9a-f]{6})$/i;
const HEX3 = /^#?([0-9a-f])([0-9a-f])([0-9a-f])$/i;

function checkColor(spec: ColorParam, raw: unknown, previous: string): Checked<string> {
  if (typeof raw === 'string') {
    const s = raw.trim();
    const m6 = HEX6.exec(s);
    if (m6) return { ok: true, value: `#${m6[1]!.toLowerCase()}` };
    const m3 = HEX3.exec(s);
    if (m3) return { ok: true, value: `#${m3[1]}${m3[1]}${m3[2]}${m3[2]}${m3[3]}${m3[3]}`.toLowerCase() };
  }
  return { ok: false, message: `${spec.attribute}=${show(raw)} is not an sRGB colour like #cc8844; kept ${previous}.` };
}

/**
 * A list input: a string of numbers separated by spaces or commas, or an array. Each element is
 * clamped like a single value; a list longer than maxCount keeps its first maxCount; an empty
 * list or one with an unreadable element is refused (the previous list stays).
 */
function checkList(spec: ListParam, raw: unknown, previous: readonly number[]): Checked<number[]> {
  const kept = previous.join(' ');
  const tokens = Array.isArray(raw) ? raw : typeof raw === 'string' ? raw.split(/[\s,]+/).filter(Boolean) : null;
  if (!tokens || tokens.length === 0)
    return { ok: false, message: `${spec.attribute}=${show(raw ?? '')} is not a list of numbers like "0.25 0.5 1"; kept "${kept}".` };
  const values: number[] = [];
  const notes: string[] = [];
  for (const token of tokens) {
    const r = checkNumber(spec.element, token, spec.element.default);
    if (!r.ok) return { ok: false, message: `${spec.attribute}: ${show(token)} is not a number; kept "${kept}".` };
    if (r.message) notes.push(`${token} clamped to ${r.value}`);
    values.push(r.value);
  }
  let message = notes.length ? `${spec.attribute}: outside [${spec.element.min}, ${spec.element.max}]: ${notes.join(', ')}.` : undefined;
  if (values.length > spec.maxCount) {
    const extra = `${spec.attribute}: at most ${spec.maxCount} values; kept the first ${spec.maxCount}.`;
    message = message ? `${message} ${extra}` : extra;
    values.length = spec.maxCount;
  }
  return message ? { ok: true, value: values, message } : { ok: true, value: values };
}

/** Equal stored values: the same number, string or flag, or lists with the same elements. */
export function sameValue(a: unknown, b: unknown): boolean {
  if (Array.isArray(a) && Array.isArray(b)) return a.length === b.length && a.every((x, i) => Object.is(x, b[i]));
  return Object.is(a, b);
}

/**
 * Check one input (an attribute string, a property value, a control value) against its spec.
 * `previous` is what stays if the input is refused (it is named in the message).
 */
export function check<P extends ParamSpec>(spec: P, raw: unknown, previous: ValueOf<P>): Checked<ValueOf<P>> {
  switch (spec.type) {
    case 'number':
      return checkNumber(spec, raw, previous as number) as Checked<ValueOf<P>>;
    case 'boolean':
      return checkBoolean(spec, raw, previous as boolean) as Checked<ValueOf<P>>;
    case 'enum':
      return checkEnum(spec, raw, previous as string) as Checked<ValueOf<P>>;
    case 'color':
      return checkColor(spec, raw, previous as string) as Checked<ValueOf<P>>;
    case 'list':
      return checkList(spec, raw, previous as number[]) as Checked<ValueOf<P>>;
  }
}

export function attributeToName(schema: Schema): Map<string, string> {
  const map = new Map<string, string>();
  for (const [key, spec] of Object.entries(schema)) map.set(spec.attribute, key);
  return map;
}

/**
 * Where a change came from: the page (an attribute or property write), the reader (a control,
 * the pointer, the keyboard), a state link being opened, or a framing page's postMessage.
 */
export type ChangeSource = 'attribute' | 'property' | 'control' | 'pointer' | 'keyboard' | 'link' | 'message';

/** A change the reader made by hand (what a shared link should follow, what may be announced). */
export function isReaderChange(source: ChangeSource): boolean {
  return source === 'control' || source === 'pointer' || source === 'keyboard';
}

export interface ParamChange {
  readonly name: string;
  readonly value: unknown;
  readonly source: ChangeSource;
}

/**
 * The live values of one widget, behind validation. Every write goes through `set`, which
 * clamps or refuses; messages are kept per parameter until a good value replaces them.
 */
export class ParamStore<S extends Schema> {
  readonly values: Values<S>;
  private readonly messages = new Map<keyof S & string, string>();
  private readonly listeners = new Set<(change: ParamChange) => void>();
  private readonly messageListeners = new Set<() => void>();

  constructor(readonly schema: S) {
    this.values = defaults(schema);
  }

  get<K extends keyof S & string>(name: K): Values<S>[K] {
    return this.values[name];
  }

  /**
   * Write `raw` to `name`. Returns true when the stored value changed. A refused or clamped
   * input records a message (and warns in the console); a clean one clears it.
   */
  set<K extends keyof S & string>(name: K, raw: unknown, source: ChangeSource): boolean {
    const spec = this.schema[name];
    if (!spec) throw new Error(`unknown parameter ${name}`);
    const previous = this.values[name];
    const result = check(spec, raw, previous as never);
    this.setMessage(name, result.message);
    if (!result.ok) return false;
    if (sameValue(result.value, previous)) return false;
    this.values[name] = result.value as Values<S>[K];
    for (const l of this.listeners) l({ name, value: result.value, source });
    return true;
  }

  /** Drop a parameter's message (e.g. when its attribute is removed). */
  clearMessage(name: keyof S & string): void {
    this.setMessage(name, undefined);
  }

  private setMessage(name: keyof S & string, message: string | undefined): void {
    const had = this.messages.get(name);
    if (message === had) return;
    if (message) {
      this.messages.set(name, message);
      console.warn(`[pbr] ${message}`);
    } else {
      this.messages.delete(name);
    }
    for (const l of this.messageListeners) l();
  }

  /** Current messages, in schema order. */
  allMessages(): string[] {
    const out: string[] = [];
    for (const key of Object.keys(this.schema)) {
      const m = this.messages.get(key as keyof S & string);
      if (m) out.push(m);
    }
    return out;
  }

  onChange(listener: (change: ParamChange) => void): () => void {
    this.listeners.add(listener);
    return () => this.listeners.delete(listener);
  }

  onMessages(listener: () => void): () => void {
    this.messageListeners.add(listener);
    return () => this.messageListeners.delete(listener);
  }
}
