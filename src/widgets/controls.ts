/**
 * The schema-driven form controls every widget builds its panel from (src/state/schema.ts
 * describes each parameter once: label, type, range, unit).
 */
import { formatValue, type ParamSpec, type ParamStore, type Schema } from '../state/schema';

export interface Control {
  row: HTMLElement;
  /** show the store's current value */
  sync(): void;
}

/**
 * One labelled control for a schema parameter: a range with an <output> for numbers, a select
 * for enums, a checkbox for booleans, a colour input with its hex value for colours.
 * User input goes to `onInput(value)`; `sync` puts a refused or clamped value back.
 */
export function schemaControl<S extends Schema>(
  store: ParamStore<S>,
  name: keyof S & string,
  idPrefix: string,
  onInput: (value: unknown) => void,
): Control {
  const spec: ParamSpec = store.schema[name]!;
  const id = `${idPrefix}-${name}`;
  const row = document.createElement('div');
  row.className = `row ${spec.type}`;
  const label = document.createElement('label');
  label.htmlFor = id;
  label.textContent = spec.label;
  if (spec.help) label.title = spec.help;
  let input: HTMLInputElement | HTMLSelectElement;
  if (spec.type === 'enum') {
    const sel = document.createElement('select');
    for (const o of spec.options) sel.add(new Option(o.label, o.value));
    sel.addEventListener('change', () => onInput(sel.value));
    input = sel;
  } else {
    const inp = document.createElement('input');
    if (spec.type === 'number') {
      inp.type = 'range';
      inp.min = String(spec.min);
      inp.max = String(spec.max);
      inp.step = String(spec.step);
      inp.addEventListener('input', () => onInput(inp.valueAsNumber));
    } else if (spec.type === 'boolean') {
      inp.type = 'checkbox';
      inp.addEventListener('change', () => onInput(inp.checked));
    } else {
      inp.type = 'color';
      inp.addEventListener('input', () => onInput(inp.value));
    }
    input = inp;
  }
  input.id = id;
  input.dataset.param = name;
  let out: HTMLOutputElement | null = null;
  if (spec.type === 'boolean') {
    row.append(input, label);
  } else if (spec.type === 'enum') {
    row.append(label, input);
  } else {
    out = document.createElement('output');
    out.htmlFor.add(id);
    row.append(label, input, out);
  }
  const sync = () => {
    const value = store.values[name];
    const text = formatValue(spec, value);
    if (input instanceof HTMLInputElement && input.type === 'checkbox') input.checked = Boolean(value);
    else if (input.value !== String(value)) input.value = String(value);
    if (spec.type === 'number') input.setAttribute('aria-valuetext', text);
    if (out) out.textContent = text;
  };
  sync();
  return { row, sync };
}

/** Attributes any HTML element may carry: never reported as unknown widget attributes. */
export const GLOBAL_ATTRIBUTE = /^(id|class|style|title|hidden|lang|dir|slot|part|tabindex|inert|translate|is|aria-.*|data-.*|on.*)$/;

/** The attributes of `el` that are neither the widget's own (`known`) nor global HTML ones. */
export function unknownAttributes(el: Element, known: readonly string[]): string[] {
  const own = new Set(known);
  return el.getAttributeNames().filter((a) => !own.has(a) && !GLOBAL_ATTRIBUTE.test(a));
}

/** Show `messages` in a widget's message box (a container with a <ul>), hidden when empty. */
export function renderMessageBox(box: HTMLElement, messages: readonly string[]): void {
  box.querySelector('ul')!.replaceChildren(...messages.map((m) => {
    const li = document.createElement('li');
    li.textContent = m;
    return li;
  }));
  box.hidden = messages.length === 0;
}
