/**
 * A page's state is the state of its widgets: which widgets a page has, the key each is known by
 * in a link, the page's state as a LinkState (src/state/link.ts), and a link's state applied
 * back to the page. The widgets' own parts (linkEntry, applyLinkEntry) are in ./element.ts.
 */
import type { LinkEntry, LinkState } from '../../state/link';
import { clip } from '../../format';

/** What this module needs of a widget (PbrElement has it; an interface keeps the imports one-way). */
export interface LinkableWidget extends HTMLElement {
  linkEntry(key: string): LinkEntry;
  applyLinkEntry(entry: LinkEntry): void;
}

/** Tags of the widgets defined on this page (defineWidget registers each). */
const widgetTags = new Set<string>();

export function registerWidgetTag(tag: string): void {
  widgetTags.add(tag);
}

/** The widgets' tags, in the order they were defined. */
export function widgetTagList(): string[] {
  return [...widgetTags];
}

/** Whether `tag` names a PBR Lab widget defined on this page. */
export function isWidgetTag(tag: string): boolean {
  return widgetTags.has(tag);
}

/** The page's widgets in document order (light DOM: a widget inside another's shadow is its own business). */
export function pageWidgets(root: ParentNode = document): LinkableWidget[] {
  if (widgetTags.size === 0) return [];
  return [...root.querySelectorAll<LinkableWidget>([...widgetTags].join(','))];
}

/**
 * The key of `el` in a link: its id, else `<tag>:<n>`, the n-th (from 1) widget of that tag
 * without an id, so adding an id elsewhere on the page does not shift the others.
 */
export function widgetKey(el: HTMLElement, widgets: readonly HTMLElement[] = pageWidgets()): string {
  if (el.id) return el.id;
  const tag = el.localName;
  const peers = widgets.filter((w) => w.localName === tag && !w.id);
  return `${tag}:${peers.indexOf(el) + 1}`;
}

/** The state of every widget on the page; `focus` is the one the link was shared from. */
export function pageState(focus?: HTMLElement): LinkState {
  const widgets = pageWidgets();
  const entries = widgets.map((w) => w.linkEntry(widgetKey(w, widgets)));
  const w = entries.filter((e) => Object.keys(e.p).length > 0 || e.a !== undefined || e.x !== undefined);
  return focus ? { w, f: widgetKey(focus, widgets) } : { w };
}

/** The state of one widget, alone (the embed page's link, an "open in PBR Lab" link). */
export function widgetState(el: LinkableWidget, key = widgetKey(el)): LinkState {
  return { w: [el.linkEntry(key)], f: key };
}

/**
 * Apply a link's state to the page's widgets. Each entry's values go through its widget's
 * schema (messages on that widget); what cannot be matched at all is returned as sentences for
 * the page to show: an entry whose widget is not on the page, or is a different widget now.
 * Returns the widget the link was shared from, when it is on the page.
 */
export function applyPageState(state: LinkState): { messages: string[]; focus: LinkableWidget | null } {
  const widgets = pageWidgets();
  const byKey = new Map(widgets.map((w) => [widgetKey(w, widgets), w] as const));
  const missing: string[] = [];
  for (const entry of state.w) {
    const el = byKey.get(entry.k);
    if (!el) missing.push(clip(entry.k));
    else if (el.localName !== entry.t) missing.push(`${clip(entry.k)} (a <${el.localName}> now, not a <${clip(entry.t)}>)`);
    else el.applyLinkEntry(entry);
  }
  const messages = missing.length
    ? [
        `This link has settings for ${missing.length === 1 ? 'a widget' : `${missing.length} widgets`} this page no longer has (${missing.slice(0, 3).join(', ')}${missing.length > 3 ? ', …' : ''}); they were left out.`,
      ]
    : [];
  return { messages, focus: (state.f !== undefined && byKey.get(state.f)) || null };
}
