/**
 * The panel of <pbr-ibl>: one fieldset per group of IBL_CONTROL_GROUPS, a schema control per
 * parameter, except the sample counts, whose sliders move in powers of two.
 */
import { IBL_CONTROL_GROUPS, IBL_GROUP_LABELS, IBL_SCHEMA, SAMPLE_PARAMS, type IblParamName, type IblSchema } from '../../state/ibl';
import type { ParamStore } from '../../state/schema';
import { fieldset, moreDisclosure, schemaControl, type Control } from '../base/controls';

type SampleParam = (typeof SAMPLE_PARAMS)[number];

const isSampleParam = (name: string): name is SampleParam => (SAMPLE_PARAMS as readonly string[]).includes(name);

/**
 * The `selected` parameters' fieldsets, then every other control behind "More controls", keeping
 * each control in `into` (by name) for syncing.
 */
export function buildIblPanel(
  store: ParamStore<IblSchema>,
  into: Map<IblParamName, Control>,
  idPrefix: string,
  selected: ReadonlySet<IblParamName>,
): HTMLElement[] {
  into.clear();
  const shown = groupFieldsets(store, into, idPrefix, (n) => selected.has(n));
  const rest = groupFieldsets(store, into, idPrefix, (n) => !selected.has(n));
  const count = Object.values(IBL_CONTROL_GROUPS).flat().length - selected.size;
  return rest.length ? [...shown, ...moreDisclosure(rest, `${idPrefix}-more`, count)] : shown;
}

function groupFieldsets(
  store: ParamStore<IblSchema>,
  into: Map<IblParamName, Control>,
  idPrefix: string,
  keep: (name: IblParamName) => boolean,
): HTMLFieldSetElement[] {
  return Object.entries(IBL_CONTROL_GROUPS)
    .map(([group, all]) => [group, all.filter(keep)] as const)
    .filter(([, names]) => names.length > 0)
    .map(([group, names]) =>
      fieldset(
        IBL_GROUP_LABELS[group] ?? group,
        names.map((name) => {
          const onInput = (value: unknown) => {
            store.set(name, value, 'control');
            into.get(name)?.sync(); // a refused value snaps the control back
          };
          const control = isSampleParam(name) ? sampleControl(store, name, idPrefix, onInput) : schemaControl(store, name, idPrefix, onInput);
          into.set(name, control);
          return control.row;
        }),
      ),
    );
}

/** A slider over log2 of a sample count (1, 2, 4, ... max), its value text "128 samples". */
function sampleControl(store: ParamStore<IblSchema>, name: SampleParam, idPrefix: string, onInput: (value: number) => void): Control {
  const spec = IBL_SCHEMA[name];
  const id = `${idPrefix}-${name}`;
  const row = document.createElement('div');
  row.className = 'row number';
  const label = document.createElement('label');
  label.htmlFor = id;
  label.textContent = spec.label;
  if (spec.help) label.title = spec.help;
  const input = document.createElement('input');
  input.type = 'range';
  input.id = id;
  input.min = String(Math.ceil(Math.log2(spec.min)));
  input.max = String(Math.floor(Math.log2(spec.max)));
  input.step = '1';
  input.dataset.param = name;
  const out = document.createElement('output');
  out.htmlFor.add(id);
  input.addEventListener('input', () => onInput(2 ** input.valueAsNumber));
  row.append(label, input, out);
  const sync = () => {
    const v = store.values[name];
    input.value = String(Math.round(Math.log2(Math.max(1, v))));
    input.setAttribute('aria-valuetext', `${v} sample${v === 1 ? '' : 's'}`);
    out.textContent = String(v);
  };
  sync();
  return { row, sync };
}
