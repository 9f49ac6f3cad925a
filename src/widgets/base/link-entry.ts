/**
 * A widget's part of a state link (src/state/link.ts), in and out: which of its values a link
 * carries, and how a link's entry is put back through its schema. PbrElement.linkEntry and
 * applyLinkEntry call these with what they hold.
 */
import type { LinkEntry, LinkValue } from '../../state/link';
import { sameValue, type Schema } from '../../state/schema';
import { clip } from '../../format';

/** What a widget gives to make its entry. */
export interface EntrySource {
  readonly tag: string;
  readonly schema: Schema;
  readonly values: Readonly<Record<string, unknown>>;
  /** Attributes the page's markup gave the element when it first connected. */
  readonly markup: ReadonlySet<string>;
  /** Its attributes that are state but not parameters (common and extra ones). */
  readonly stateAttributes: readonly string[];
  readonly element: Element;
  readonly extras: Record<string, LinkValue> | null;
}

/**
 * The entry under `key`. A parameter is in it when it differs from its default or when the
 * markup sets it (so opening the link on that page restores a value the reader moved back to
 * the default); the other attributes as they are, and null for one the markup had that is gone.
 */
export function makeLinkEntry(src: EntrySource, key: string): LinkEntry {
  const p: Record<string, LinkValue> = {};
  for (const [name, spec] of Object.entries(src.schema)) {
    const value = src.values[name] as LinkValue;
    if (!sameValue(value, spec.default) || src.markup.has(spec.attribute) || src.element.hasAttribute(spec.attribute))
      p[name] = Array.isArray(value) ? [...value] : value;
  }
  const a: Record<string, string | null> = {};
  for (const attr of src.stateAttributes) {
    const text = src.element.getAttribute(attr);
    if (text !== null) a[attr] = text;
    else if (src.markup.has(attr)) a[attr] = null;
  }
  const x = src.extras;
  return { t: src.tag, k: key, p, ...(Object.keys(a).length ? { a } : {}), ...(x && Object.keys(x).length ? { x } : {}) };
}

/** What applying an entry needs of the widget. */
export interface EntryTarget {
  readonly schema: Schema;
  readonly stateAttributes: readonly string[];
  readonly element: Element;
  /** Write a parameter through the schema (source 'link'). */
  setParam(name: string, value: unknown): void;
  /** Apply the extras; returns the names it does not know or cannot take. */
  applyExtras(extras: Readonly<Record<string, unknown>>): string[];
}

/** Apply `entry`; returns the names the widget does not have (or cannot take). */
export function applyEntry(target: EntryTarget, entry: LinkEntry): string[] {
  const unknown: string[] = [];
  for (const [name, value] of Object.entries(entry.p)) {
    if (Object.hasOwn(target.schema, name)) target.setParam(name, value);
    else unknown.push(name);
  }
  for (const [attr, text] of Object.entries(entry.a ?? {})) {
    if (!target.stateAttributes.includes(attr)) unknown.push(attr);
    else if (text === null) target.element.removeAttribute(attr);
    else if (typeof text === 'string') target.element.setAttribute(attr, text);
    else unknown.push(attr);
  }
  if (entry.x) unknown.push(...target.applyExtras(entry.x));
  return unknown;
}

/** The one message for names a link sets that `<tag>` does not have (null when there are none). */
export function unknownNamesMessage(tag: string, unknown: readonly string[]): string | null {
  if (!unknown.length) return null;
  const names = unknown
    .slice(0, 3)
    .map((n) => clip(n))
    .join(', ');
  return `The link sets ${names}${unknown.length > 3 ? ', …' : ''}, which <${tag}> does not have; ignored.`;
}
