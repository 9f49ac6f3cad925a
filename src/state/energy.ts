/**
 * The parameters of <pbr-energy> as a src/state schema (one description per parameter:
 * attribute, label, range, default). The model pickers reuse <pbr-material>'s entries, so the
 * same attribute reads the same way on every widget. Pure, so it is unit-tested in Node.
 */
import { MATERIAL_SCHEMA } from './material';
import type { EnumParam, NumberParam, Schema, Values } from './schema';

const num = (p: Omit<NumberParam, 'type'>): NumberParam => ({ type: 'number', ...p });
function choice<const T extends string>(p: Omit<EnumParam<T>, 'type'>): EnumParam<T> {
  return { type: 'enum', ...p };
}

export const ENERGY_SCHEMA = {
  roughness: num({
    name: 'roughness',
    attribute: 'roughness',
    label: 'Roughness',
    unit: '',
    default: 1,
    min: 0,
    max: 1,
    step: 0.01,
    digits: 2,
    help: 'Roughness of the E(n·v) curves and of the headline numbers.',
  }),
  geometry: { ...MATERIAL_SCHEMA.geometry, label: 'Highlighted model', default: 'smith-height-correlated' },
  multiScatter: { ...MATERIAL_SCHEMA.multiScatter, label: 'Highlight the compensated curve' },
  view: choice({
    name: 'view',
    attribute: 'view',
    label: 'Show',
    unit: '',
    default: 'both',
    options: [
      { value: 'both', label: 'E(n·v) and E_avg' },
      { value: 'albedo', label: 'E(n·v) only' },
      { value: 'average', label: 'E_avg(roughness) only' },
    ],
  }),
} as const satisfies Schema;

export type EnergySchema = typeof ENERGY_SCHEMA;
export type EnergyValues = Values<EnergySchema>;
export type EnergyParamName = keyof EnergySchema & string;
