/**
 * Every parameter of every widget schema against what a hostile or careless page may hand it:
 * no input throws, none is passed on unchecked (the stored value is always one the schema
 * allows), numbers are decimal notation only, and a message quotes at most QUOTE_MAX characters
 * of the input, however long it is.
 */
import { describe, expect, test, vi } from 'vitest';
import { QUOTE_MAX } from '../../../src/format';
import { ENERGY_SCHEMA } from '../../../src/state/energy';
import { FURNACE_SCHEMA } from '../../../src/state/furnace';
import { IBL_SCHEMA } from '../../../src/state/ibl';
import { LOBE_SCHEMA, parseCompare } from '../../../src/state/lobe';
import { MATERIAL_SCHEMA } from '../../../src/state/material';
import { ParamStore, type ParamSpec, type Schema } from '../../../src/state/schema';

const SCHEMAS: Record<string, Schema> = {
  material: MATERIAL_SCHEMA,
  lobe: LOBE_SCHEMA,
  energy: ENERGY_SCHEMA,
  furnace: FURNACE_SCHEMA,
  ibl: IBL_SCHEMA,
};
const LONG = 'x'.repeat(100_000);
const HOSTILE: unknown[] = [
  Symbol('s'),
  10n,
  {},
  [],
  [Symbol('t')],
  null,
  undefined,
  Number.NaN,
  Number.POSITIVE_INFINITY,
  '0x10',
  '0o20',
  '0b10000',
  LONG,
  `0.5${LONG}`,
  () => 1,
  Object.create(null),
  {
    toString: () => {
      throw new Error('no');
    },
  },
  new Date(0),
  '<img src=x onerror=alert(1)>',
];
/** Longest message text besides the quoted input (the longest is the list's, with its kept list). */
const MESSAGE_BUDGET = 240;

/** The stored value is one the schema could have produced from good input. */
function allowed(spec: ParamSpec, value: unknown): boolean {
  switch (spec.type) {
    case 'number':
      return typeof value === 'number' && value >= spec.min && value <= spec.max;
    case 'boolean':
      return typeof value === 'boolean';
    case 'enum':
      return spec.options.some((o) => o.value === value);
    case 'color':
      return typeof value === 'string' && /^#[0-9a-f]{6}$/.test(value);
    case 'list':
      return (
        Array.isArray(value) &&
        value.length >= 1 &&
        value.length <= spec.maxCount &&
        value.every((x) => typeof x === 'number' && x >= spec.element.min && x <= spec.element.max)
      );
  }
}

describe('hostile input to every schema parameter', () => {
  for (const [widget, schema] of Object.entries(SCHEMAS)) {
    test(`${widget}: nothing throws, every stored value is allowed, every message is short`, () => {
      const warn = vi.spyOn(console, 'warn').mockImplementation(() => {});
      try {
        for (const [name, spec] of Object.entries(schema)) {
          for (const raw of HOSTILE) {
            const store = new ParamStore(schema);
            for (const source of ['attribute', 'property'] as const) expect(() => store.set(name, raw, source), `${widget}.${name}`).not.toThrow();
            expect(allowed(spec, store.get(name)), `${widget}.${name} = ${String(store.get(name))}`).toBe(true);
            for (const m of store.allMessages()) expect(m.length, m.slice(0, 120)).toBeLessThanOrEqual(QUOTE_MAX + MESSAGE_BUDGET);
          }
        }
      } finally {
        warn.mockRestore();
      }
    });
  }

  test('numbers are decimal notation only: 0x10, 0o20 and 0b10000 are refused, with the reason', () => {
    vi.spyOn(console, 'warn').mockImplementation(() => {});
    const store = new ParamStore(MATERIAL_SCHEMA);
    for (const raw of ['0x10', '0o20', '0b10000', ' 0X1 ']) {
      expect(store.set('roughness', raw, 'attribute')).toBe(false);
      expect(store.get('roughness')).toBe(MATERIAL_SCHEMA.roughness.default);
      expect(store.allMessages().join(' ')).toContain('is not a decimal number');
    }
    for (const [raw, value] of [
      ['.5', 0.5],
      ['+0.25', 0.25],
      ['5e-1', 0.5],
      ['1.', 1],
      [' 0.75 ', 0.75],
    ] as const) {
      expect(store.set('roughness', raw, 'attribute'), raw).toBe(true);
      expect(store.get('roughness')).toBe(value);
    }
    const furnace = new ParamStore(FURNACE_SCHEMA);
    expect(furnace.set('roughness', '0.5 0x1', 'attribute')).toBe(false);
    vi.restoreAllMocks();
  });

  test('a message quotes a long input cut to QUOTE_MAX characters, with its length', () => {
    vi.spyOn(console, 'warn').mockImplementation(() => {});
    const store = new ParamStore(MATERIAL_SCHEMA);
    store.set('geometry', LONG, 'attribute');
    const [m] = store.allMessages();
    expect(m).toContain(`(${LONG.length} characters)`);
    expect(m!.length).toBeLessThan(QUOTE_MAX + MESSAGE_BUDGET);
    expect(parseCompare(`geometry:${LONG}`).message!.length).toBeLessThan(QUOTE_MAX + MESSAGE_BUDGET);
    vi.restoreAllMocks();
  });
});
