/**
 * The schema-driven form controls every widget builds its panel from (src/state/schema.ts
 * describes each parameter once: label, type, range, unit).
 */
import { formatValue, type ParamSpec, type ParamStore, type Schema } from '../../state/schema';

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
export function schemaControl<S extends Schema>(store: ParamStore<S>, name: keyof S & string, idPrefix: string, onInput: (value: unknown) => void): Control {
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
    } else if (spec.type === 'list') {
      inp.type = 'text';
      inp.inputMode = 'decimal';
      inp.addEventListener('change', () => onInput(inp.value));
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
    else if (spec.type === 'list') input.value = text;
    else if (input.value !== String(value)) input.value = String(value);
    if (spec.type === 'number') input.setAttribute('aria-valuetext', text);
    if (out) out.textContent = text;
  };
  sync();
  return { row, sync };
}

/** Control groups of a widget's panel, in layout order: group name -> parameter names. */
export type ControlGroups<S extends Schema> = Readonly<Record<string, readonly (keyof S & string)[]>>;

export interface ControlSelection<S extends Schema> {
  names: Set<keyof S & string>;
  /** The tokens that are neither a group nor a parameter, as a message, or null. */
  message: string | null;
}

/**
 * Read a `controls` attribute: space- or comma-separated group or parameter names, or "none".
 * Without the attribute, `defaults` (group names) apply.
 */
export function selectControls<S extends Schema>(
  raw: string | null | undefined,
  groups: ControlGroups<S>,
  schema: S,
  defaults: readonly string[],
): ControlSelection<S> {
  const tokens = raw === null || raw === undefined ? [...defaults] : raw.split(/[\s,]+/).filter(Boolean);
  const names = new Set<keyof S & string>();
  const unknown: string[] = [];
  for (const token of tokens) {
    // A parameter by its attribute name (light-azimuth) or its property name (lightAzimuth).
    const tok = token.replace(/-([a-z0-9])/g, (_, c: string) => c.toUpperCase());
    const group = Object.hasOwn(groups, tok) ? groups[tok] : undefined;
    if (group) for (const n of group) names.add(n);
    else if (Object.hasOwn(schema, tok)) names.add(tok as keyof S & string);
    else if (tok !== 'none') unknown.push(token);
  }
  const message = unknown.length ? `controls="${raw}": ${unknown.join(', ')} is not a control group or parameter; ignored.` : null;
  return { names, message };
}

/**
 * The panel: one fieldset per group (legend from `labels`) with a control for each selected
 * parameter, the controls kept in `into` (by name) so a change from elsewhere can sync them.
 */
export function buildControlPanel<S extends Schema>(
  store: ParamStore<S>,
  groups: ControlGroups<S>,
  labels: Readonly<Record<string, string>>,
  selected: ReadonlySet<keyof S & string>,
  into: Map<keyof S & string, Control>,
  idPrefix = 'c',
): HTMLFieldSetElement[] {
  into.clear();
  const out: HTMLFieldSetElement[] = [];
  for (const [group, names] of Object.entries(groups)) {
    const shown = names.filter((n) => selected.has(n));
    if (!shown.length) continue;
    const rows = shown.map((name) => {
      const control = schemaControl(store, name, idPrefix, (value) => {
        store.set(name, value, 'control');
        control.sync(); // a refused value snaps the control back
      });
      into.set(name, control);
      return control.row;
    });
    out.push(fieldset(labels[group] ?? group, rows));
  }
  return out;
}

export function fieldset(legendText: string, children: HTMLElement[]): HTMLFieldSetElement {
  const fs = document.createElement('fieldset');
  const legend = document.createElement('legend');
  legend.textContent = legendText;
  fs.append(legend, ...children);
  return fs;
}

/**
 * The panel a lesson chose, and every other control behind a "More controls" button: the
 * `selected` parameters' fieldsets first, then a button (aria-expanded, aria-controls) that shows
 * or hides the rest. Every control, shown or not, is kept in `into` so a change from elsewhere
 * syncs it. Without a rest there is no button.
 */
export function buildPanelWithMore<S extends Schema>(
  store: ParamStore<S>,
  groups: ControlGroups<S>,
  labels: Readonly<Record<string, string>>,
  selected: ReadonlySet<keyof S & string>,
  into: Map<keyof S & string, Control>,
  idPrefix = 'c',
): HTMLElement[] {
  const rest = new Set(Object.values(groups).flatMap((names) => names.filter((n) => !selected.has(n))));
  const shown = buildControlPanel(store, groups, labels, selected, into, idPrefix);
  const more = new Map<keyof S & string, Control>();
  const hidden = buildControlPanel(store, groups, labels, rest, more, idPrefix);
  for (const [name, control] of more) into.set(name, control);
  return hidden.length ? [...shown, ...moreDisclosure(hidden, `${idPrefix}-more`, rest.size)] : shown;
}

/** A "More controls (n)" toggle button and the box it opens (hidden until pressed). */
export function moreDisclosure(content: HTMLElement[], id: string, count: number): [HTMLButtonElement, HTMLDivElement] {
  const box = document.createElement('div');
  box.className = 'more-controls';
  box.id = id;
  box.hidden = true;
  box.append(...content);
  const button = document.createElement('button');
  button.type = 'button';
  button.className = 'more-toggle';
  button.setAttribute('aria-expanded', 'false');
  button.setAttribute('aria-controls', id);
  const label = (open: boolean) => `${open ? 'Fewer' : 'More'} controls (${count})`;
  button.textContent = label(false);
  button.addEventListener('click', () => {
    const open = box.hidden !== false;
    box.hidden = !open;
    button.setAttribute('aria-expanded', String(open));
    button.textContent = label(open);
  });
  return [button, box];
}
