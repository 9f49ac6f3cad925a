/**
 * The base of every PBR Lab custom element: Lit's ReactiveElement plus the plumbing each widget
 * used to copy. Like model-viewer's base (google/model-viewer, src/model-viewer-base.ts), the
 * element class itself only wires a widget's views together; this base owns
 *
 * - the schema store (src/state/schema.ts): one ParamStore per element, built from the class's
 *   `static schema`;
 * - `observedAttributes` (the schema's attributes, the common ones below, `extraAttributes`),
 *   attribute -> store and property -> store (one accessor per schema parameter, defined by
 *   `defineWidget`), so every input is validated the same way;
 * - the `change` event: `{ name, value, source }`, bubbling and composed, for every accepted
 *   change of a parameter while connected;
 * - the message box and the console warning (one per message, when it first appears), and the
 *   unknown-attribute check, in the same words for every widget (./attributes.ts);
 * - the common attributes `compact`, `label` and `controls`, declared once here as Lit reactive
 *   properties; a widget lists the ones it has in `static commonAttributes`;
 * - `renderId`, the key of the widget in the page renderer's stats, and the renderer handle of a
 *   widget that draws with the page's one WebGL context (./renderer.ts);
 * - its part of a state link (`linkEntry`, `applyLinkEntry`; src/state/link.ts) and the tools
 *   row under it: Save (./exports.ts), Share… and Full screen (./share.ts).
 *
 * Shadow DOM is made in the constructor (the widgets' views need their elements before the
 * element is connected); the styles are adopted stylesheets (Lit's `static styles`).
 */
import { ReactiveElement, adoptStyles, type CSSResultGroup, type PropertyValues } from '@lit/reactive-element';
import type { ChangeSource, ParamChange, ParamStore, Schema, Values } from '../../state/schema';
import { ParamStore as Store, attributeToName } from '../../state/schema';
import { applyEntry, makeLinkEntry, unknownNamesMessage } from './link-entry';
import type { LinkEntry, LinkValue } from '../../state/link';
import { registerWidgetTag } from './page-state';
import { createTools } from './share';
import type { WidgetExports } from './exports';
import { unknownAttributeMessage, unknownAttributes } from './attributes';
import { renderMessageBox, type MessageAction } from './messages';
import { contextNotice } from './context-notice';
import type { ContextState } from '../../gl/core/renderer';
import { attributeText } from '../../format';
import { templateOf } from './html';

/** Attributes some widgets share, declared once: see `static commonAttributes`. */
export type CommonAttribute = 'compact' | 'label' | 'controls';

/** What a widget's `change` event carries. */
export interface ChangeDetail {
  readonly name: string;
  readonly value: unknown;
  readonly source: ChangeSource;
}

const instanceCounters = new Map<string, number>();

/** A class of PbrElement, with the statics each widget sets. */
export interface PbrElementClass {
  readonly tag: string;
  readonly schema: Schema;
  readonly commonAttributes: readonly CommonAttribute[];
  readonly extraAttributes: readonly string[];
  readonly attributeHints: Readonly<Record<string, string>>;
  readonly template: string;
  readonly observedAttributes: string[];
}

export abstract class PbrElement<S extends Schema> extends ReactiveElement {
  /** The element's tag name, `pbr-<noun>` (set by `defineWidget`). */
  static tag = '';
  /** The widget's parameters: each is an attribute, a property and (optionally) a control. */
  static schema: Schema = {};
  /** The common attributes this widget has (compact, label, controls). */
  static commonAttributes: readonly CommonAttribute[] = [];
  /** Attributes that are neither schema parameters nor common ones (for example `compare`). */
  static extraAttributes: readonly string[] = [];
  /** For names people reach for first: attribute -> what to use instead (shown as "did you mean"). */
  static attributeHints: Readonly<Record<string, string>> = {};
  /** The shadow DOM's markup, parsed once per class. */
  static template = '';

  static override properties = {
    compact: { type: Boolean, reflect: true },
    label: { type: String },
    controls: { type: String },
  };

  /** Every attribute the widget reads: the schema's, its common ones, its extra ones. */
  static override get observedAttributes(): string[] {
    // `this` is the widget's own class here (each has its own schema), not PbrElement.
    // biome-ignore lint/complexity/noThisInStatic: the subclass's statics, not PbrElement's
    const widget = this as unknown as typeof PbrElement;
    widget.finalize();
    const common = widget.commonAttributes as readonly string[];
    return [...attributeToName(widget.schema).keys(), ...common, ...widget.extraAttributes];
  }

  /** Canvas only, no panel (a widget that has `compact` in its commonAttributes). */
  declare compact: boolean;
  /** A caption under the picture, also read before its description. */
  declare label: string | undefined;
  /** Which control groups or parameters the panel shows (space-separated). */
  declare controls: string | undefined;

  protected readonly store: ParamStore<S>;
  protected readonly root: ShadowRoot;
  private readonly ownMessages = new Map<string, string>();
  private messageAction: MessageAction | null = null;
  private readonly autoId: string;
  private readonly attributeWatcher = new MutationObserver(() => this.checkUnknownAttributes());
  private readonly nameByAttribute: Map<string, string>;
  /** Attributes the page's markup gave the element, noted when it first connects (see linkEntry). */
  private markupAttributes: ReadonlySet<string> | null = null;

  constructor() {
    super();
    const ctor = this.widgetClass;
    const count = (instanceCounters.get(ctor.tag) ?? 0) + 1;
    instanceCounters.set(ctor.tag, count);
    this.autoId = `${ctor.tag}-${count}`;
    this.nameByAttribute = attributeToName(ctor.schema);
    this.store = new Store(ctor.schema as S);
    this.root = this.attachShadow({ mode: 'open' });
    adoptStyles(this.root, (this.constructor as typeof ReactiveElement).elementStyles);
    this.root.append(templateOf(ctor, ctor.template).content.cloneNode(true), createTools(this, ctor.schema));
    this.store.onChange((change) => this.onStoreChange(change));
    this.store.onMessages(() => this.showMessages());
  }

  /** The shadow root made in the constructor (Lit would otherwise make one on connect). */
  protected override createRenderRoot(): ShadowRoot {
    return this.root;
  }

  /** Key of this widget in the renderer's stats: its id, or an automatic one. */
  get renderId(): string {
    return this.id || this.autoId;
  }

  /** The numbers the widget shows. */
  abstract get readout(): unknown;

  /** Messages currently shown for bad input, in schema order, then the widget's own. */
  get messages(): string[] {
    return [...this.store.allMessages(), ...this.ownMessages.values()];
  }

  /** The current values of every schema parameter (a copy). */
  get values(): Values<S> {
    return { ...this.store.values };
  }

  override connectedCallback(): void {
    super.connectedCallback();
    this.markupAttributes ??= new Set(this.getAttributeNames());
    this.checkUnknownAttributes();
    this.attributeWatcher.observe(this, { attributes: true });
  }

  override disconnectedCallback(): void {
    super.disconnectedCallback();
    this.attributeWatcher.disconnect();
  }

  override attributeChangedCallback(attr: string, old: string | null, value: string | null): void {
    const name = this.nameByAttribute.get(attr) as (keyof S & string) | undefined;
    if (name) {
      if (value === null) {
        this.store.clearMessage(name);
        this.store.set(name, this.store.schema[name]!.default, 'attribute');
      } else {
        this.store.set(name, value, 'attribute');
      }
      return;
    }
    if (this.widgetClass.extraAttributes.includes(attr)) {
      this.extraAttributeChanged(attr, value);
      return;
    }
    super.attributeChangedCallback(attr, old, value);
  }

  /**
   * Show or clear one of the widget's own messages (those that are not about a schema value:
   * a `compare` that cannot be read, an unknown attribute). The console warns when it appears.
   */
  protected setMessage(key: string, message: string | null): void {
    const had = this.ownMessages.get(key) ?? null;
    if (message === had) return;
    if (message === null) this.ownMessages.delete(key);
    else {
      this.ownMessages.set(key, message);
      console.warn(`[pbr] ${message}`);
    }
    this.showMessages();
  }

  /**
   * Write one parameter by name, through the schema as an attribute would be (a framing page's
   * postMessage uses this). Returns whether the name is a parameter; the widget's messages say
   * whether the value was clamped or refused.
   */
  setParam(name: string, value: unknown, source: ChangeSource = 'property'): boolean {
    if (!Object.hasOwn(this.widgetClass.schema, name)) return false;
    this.store.set(name as keyof S & string, value, source);
    return true;
  }

  /** What the widget can save (see ./exports.ts); a widget overrides this with what it has. */
  get exports(): WidgetExports {
    return {};
  }

  /** What the share dialog calls the widget: its label, or its tag. */
  get shareTitle(): string {
    return this.label ? `“${this.label}”` : `<${this.localName}>`;
  }

  /** Attributes that are not schema parameters but are part of the widget's state. */
  private get stateAttributes(): readonly string[] {
    const ctor = this.widgetClass;
    return [...ctor.commonAttributes, ...ctor.extraAttributes];
  }

  /** This widget's part of a state link, under `key` (./link-entry.ts says which values). */
  linkEntry(key: string): LinkEntry {
    const ctor = this.widgetClass;
    return makeLinkEntry(
      {
        tag: ctor.tag,
        schema: ctor.schema,
        values: this.store.values,
        markup: this.markupAttributes ?? new Set<string>(),
        stateAttributes: this.stateAttributes,
        element: this,
        extras: this.linkExtras(),
      },
      key,
    );
  }

  /** State that is neither a parameter nor an attribute (the lobe's 3D camera), for a link; null for none. */
  protected linkExtras(): Record<string, LinkValue> | null {
    return null;
  }

  /** Apply a link's extras (see linkExtras); returns the names this widget does not know or cannot take. */
  protected applyLinkExtras(extras: Readonly<Record<string, unknown>>): string[] {
    return Object.keys(extras);
  }

  /**
   * Apply a link's entry: every value through the schema, as an attribute would be (so a value
   * out of range is clamped and said so), every other attribute set or removed. Names the widget
   * does not have are reported in one message and ignored.
   */
  applyLinkEntry(entry: LinkEntry): void {
    const unknown = applyEntry(
      {
        schema: this.widgetClass.schema,
        stateAttributes: this.stateAttributes,
        element: this,
        setParam: (name, value) => this.store.set(name as keyof S & string, value, 'link'),
        applyExtras: (extras) => this.applyLinkExtras(extras),
      },
      entry,
    );
    this.setMessage(LINK_KEY, unknownNamesMessage(this.localName, unknown));
  }

  /** The page's WebGL context was lost, gave up coming back, or works again (./renderer.ts tells). */
  contextStateChanged(state: ContextState): void {
    const { message, action } = contextNotice(state);
    this.messageAction = action;
    // Not setMessage: the page renderer warns once for the page, not once per widget.
    if (message) this.ownMessages.set(CONTEXT_KEY, message);
    else this.ownMessages.delete(CONTEXT_KEY);
    this.showMessages();
  }

  /** A parameter took a new value: the widget updates what shows it (before `change` fires). */
  protected abstract paramChanged(change: ParamChange): void;

  /** One of `extraAttributes` changed. */
  protected extraAttributeChanged(_attr: string, _value: string | null): void {}

  /** A property write can hand `label` or `controls` anything: what is kept is its text. */
  protected override willUpdate(changed: PropertyValues<this>): void {
    super.willUpdate(changed);
    for (const key of ['label', 'controls'] as const) {
      const value: unknown = this[key];
      if (value !== undefined && value !== null && typeof value !== 'string') this[key] = attributeText(value);
    }
  }

  /** The common attributes changed (compact, label, controls): Lit batches them per microtask. */
  protected override updated(changed: PropertyValues<this>): void {
    super.updated(changed);
    if (changed.has('label')) this.showLabel();
  }

  /** Write the caption (the element with class "caption", if the template has one). */
  protected showLabel(): void {
    const caption = this.root.querySelector<HTMLElement>('.caption');
    if (!caption) return;
    caption.textContent = this.label ?? '';
    caption.hidden = !this.label;
  }

  /** Re-render the message box (the element with class "messages"). */
  protected showMessages(): void {
    const box = this.root.querySelector<HTMLElement>('.messages');
    if (box) renderMessageBox(box, this.messages, this.messageAction);
  }

  /** Fire `change` for a value that is not a schema parameter (the lobe's `compare`). */
  protected fireChange(name: string, value: unknown, source: ChangeSource): void {
    if (!this.isConnected) return;
    this.dispatchEvent(new CustomEvent<ChangeDetail>('change', { bubbles: true, composed: true, detail: { name, value, source } }));
  }

  private get widgetClass(): PbrElementClass {
    return this.constructor as unknown as PbrElementClass;
  }

  private onStoreChange(change: ParamChange): void {
    this.paramChanged(change);
    this.fireChange(change.name, this.store.values[change.name as keyof S & string], change.source);
  }

  private checkUnknownAttributes(): void {
    const ctor = this.widgetClass;
    const known = ctor.observedAttributes;
    const unknown = new Set(unknownAttributes(this, known));
    for (const key of [...this.ownMessages.keys()]) {
      if (key.startsWith(ATTRIBUTE_KEY) && !unknown.has(key.slice(ATTRIBUTE_KEY.length))) this.setMessage(key, null);
    }
    for (const attr of unknown) this.setMessage(`${ATTRIBUTE_KEY}${attr}`, unknownAttributeMessage(attr, ctor.tag, known, ctor.attributeHints));
  }
}

const ATTRIBUTE_KEY = 'attribute:';
const LINK_KEY = 'link';
const CONTEXT_KEY = 'context';

/**
 * Register a widget class under its tag (once: a second bundle on the page keeps the first),
 * with one property per schema parameter that reads and writes through the validating store.
 */
export function defineWidget<S extends Schema>(
  tag: string,
  ctor: (abstract new () => PbrElement<S>) & { schema: S; tag: string; styles?: CSSResultGroup },
): void {
  ctor.tag = tag;
  registerWidgetTag(tag);
  for (const name of Object.keys(ctor.schema)) {
    if (Object.hasOwn(ctor.prototype, name)) continue;
    Object.defineProperty(ctor.prototype, name, {
      configurable: true,
      enumerable: true,
      get(this: { store: ParamStore<S> }) {
        const value: unknown = this.store.values[name as keyof S & string];
        // A list is handed out as a copy: changing it must go through the setter's validation.
        return Array.isArray(value) ? [...value] : value;
      },
      set(this: { store: ParamStore<S> }, value: unknown) {
        this.store.set(name as keyof S & string, value, 'property');
      },
    });
  }
  if (!customElements.get(tag)) customElements.define(tag, ctor as unknown as CustomElementConstructor);
}
