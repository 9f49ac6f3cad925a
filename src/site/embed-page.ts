/**
 * Entry of the embed page (/embed.html#w=<tag>&s=<state>&from=<page>&origin=<origins>): one
 * widget, made from the fragment, sized to its frame, with the postMessage API
 * (./embed-bridge.ts) and an "Open in PBR Lab" link that carries its state back to its page.
 */
import './embed.css';
import { WIDGET_TAGS, isKnownWidgetTag, loadWidget } from '../widgets/on-demand';
import { decodeLink, encodeLink, type LinkEntry } from '../state/link';
import { widgetState, type LinkableWidget } from '../widgets/base/page-state';
import { setShareLinks } from '../widgets/base/share';
import type { PbrElement } from '../widgets/base/element';
import type { Schema } from '../state/schema';
import { installBridge } from './embed-bridge';
import { STATE_KEY, withFragment } from './page-links';
import { clip } from '../format';

/** The widget an embed link without `w` shows. */
const DEFAULT_TAG = 'pbr-material';

interface EmbedParams {
  readonly tag: string;
  readonly state: string | null;
  /** The site page the widget was shared from, relative to the site root. */
  readonly from: string | null;
  /** Origins allowed to drive the widget (null: any). */
  readonly origins: readonly string[] | null;
}

function readEmbedParams(hash: string): EmbedParams {
  const q = new URLSearchParams(hash.replace(/^#/, ''));
  const origins = q.get('origin');
  return {
    tag: q.get('w') ?? DEFAULT_TAG,
    state: q.get(STATE_KEY),
    from: q.get('from'),
    origins: origins === null ? null : origins.split(/\s+/).filter(Boolean),
  };
}

/** A site-relative page path, or null for anything else (another origin, a script URL). */
function sitePage(from: string | null, root: URL): URL | null {
  if (from === null || !/^[\w./-]+\.html$/.test(from) || from.includes('..')) return null;
  const url = new URL(from, root);
  return url.origin === root.origin ? url : null;
}

function say(main: HTMLElement, messages: readonly string[]): void {
  const box = document.createElement('div');
  box.className = 'link-notice';
  box.setAttribute('role', 'alert');
  for (const m of messages) {
    const p = document.createElement('p');
    p.textContent = m;
    box.append(p);
  }
  if (messages.length) main.prepend(box);
}

async function start(): Promise<void> {
  const main = document.getElementById('main')!;
  const root = new URL('.', location.href);
  const params = readEmbedParams(location.hash);
  const messages: string[] = [];
  let tag = params.tag;
  if (!isKnownWidgetTag(tag)) {
    messages.push(`${clip(tag)} is not a PBR Lab widget (${WIDGET_TAGS.join(', ')}); showing <${DEFAULT_TAG}>.`);
    tag = DEFAULT_TAG;
  }
  // Defined before it is made, so the link's state goes to the widget's own properties.
  await loadWidget(tag);
  const el = document.createElement(tag) as PbrElement<Schema> & LinkableWidget;
  let entry: LinkEntry | undefined;
  if (params.state !== null) {
    const decoded = decodeLink(params.state);
    if (!decoded.ok) messages.push(decoded.message);
    else {
      entry = decoded.state.w.find((e) => e.t === tag);
      if (!entry && decoded.state.w.length) messages.push(`This link's saved state is for another widget; <${tag}> shows its usual settings.`);
    }
  }
  main.replaceChildren(el);
  if (entry) el.applyLinkEntry(entry);
  say(main, messages);
  const key = entry?.k ?? `${tag}:1`;
  const here = () => withFragment(location.href, { w: tag, [STATE_KEY]: encodeLink(widgetState(el, key)), ...(params.from ? { from: params.from } : {}) });
  setShareLinks({ pageLink: here, embedLink: here });
  const open = document.getElementById('open-in-lab') as HTMLAnchorElement;
  const page = sitePage(params.from, root);
  const updateOpen = () => {
    open.href = page ? withFragment(page, { [STATE_KEY]: encodeLink(widgetState(el, key)) }) : root.href;
  };
  updateOpen();
  el.addEventListener('change', updateOpen);
  installBridge(el, params.origins);
}

void start();
