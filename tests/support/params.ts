/**
 * For link round-trip tests (tests/unit/state/link.test.ts, tests/e2e/share.spec.ts): every
 * widget's schema, and for each parameter a valid value other than its default, so a round
 * trip that dropped or defaulted any parameter would show.
 */
import { ENERGY_SCHEMA } from '../../src/state/energy';
import { FURNACE_SCHEMA } from '../../src/state/furnace';
import { IBL_SCHEMA } from '../../src/state/ibl';
import { LOBE_SCHEMA } from '../../src/state/lobe';
import { MATERIAL_SCHEMA } from '../../src/state/material';
import type { LinkValue } from '../../src/state/link';
import type { NumberParam, ParamSpec, Schema } from '../../src/state/schema';

export const WIDGET_SCHEMAS: Readonly<Record<string, Schema>> = {
  'pbr-material': MATERIAL_SCHEMA,
  'pbr-lobe': LOBE_SCHEMA,
  'pbr-energy': ENERGY_SCHEMA,
  'pbr-furnace': FURNACE_SCHEMA,
  'pbr-ibl': IBL_SCHEMA,
};

/** A value of `spec` on its step grid, near the middle of its range, that is not its default. */
function otherNumber(spec: NumberParam): number {
  const snap = (x: number) => {
    const v = spec.min + Math.round((x - spec.min) / spec.step) * spec.step;
    return Number((spec.integer ? Math.round(v) : v).toFixed(6));
  };
  const middle = snap((spec.min + spec.max) / 2);
  if (middle !== spec.default) return middle;
  return spec.min !== spec.default ? spec.min : spec.max;
}

export function otherValue(spec: ParamSpec): LinkValue {
  switch (spec.type) {
    case 'number':
      return otherNumber(spec);
    case 'boolean':
      return !spec.default;
    case 'enum':
      return spec.options.find((o) => o.value !== spec.default)!.value;
    case 'color':
      return spec.default === '#123456' ? '#abcdef' : '#123456';
    case 'list': {
      const ends = [spec.element.min, spec.element.max].slice(0, spec.maxCount);
      return ends.join() === spec.default.join() ? [spec.element.max] : ends;
    }
  }
}

/** Every parameter of `schema` set to its other value. */
export function allOtherValues(schema: Schema): Record<string, LinkValue> {
  return Object.fromEntries(Object.entries(schema).map(([name, spec]) => [name, otherValue(spec)]));
}
