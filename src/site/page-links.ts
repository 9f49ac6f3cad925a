/**
 * State in the link, for the site's pages: `lessons/x.html#s=<state>` opens the page with every
 * widget as it was and scrolls to the one that was shared; a change the reader makes updates the
 * fragment in place (history.replaceState, so no history entry per slider step); each widget's
 * Share dialog gets this page's link and the embed page's link (src/widgets/base/share.ts).
 */
import { decodeLink, encodeLink, type LinkState } from '../state/link';
import { isReaderChange, type ChangeSource } from '../state/schema';
import { applyPageState, pageState, pageWidgets, widgetKey, widgetState, type LinkableWidget } from '../widgets/base/page-state';
import { setShareLinks } from '../widgets/base/share';

/** The fragment's keys: `s` the state, and on the embed page `w` the widget and `from` its page. */
export const STATE_KEY = 's';
/** How long the fragment waits after the reader's last change (a drag is one update, not 60 a second). */
const FRAGMENT_DELAY_MS = 300;

/** `url` with its fragment set to `params` (base64url needs no escaping; the rest is encoded). */
export function withFragment(url: string | URL, params: Readonly<Record<string, string>>): string {
  const u = new URL(url);
  u.hash = new URLSearchParams(params).toString();
  return u.href;
}

/** The embed page of the site whose root is `siteRoot`, with `el` alone, and where it came from. */
export function embedUrl(siteRoot: URL, el: LinkableWidget): string {
  const key = widgetKey(el);
  const from = decodeURI(location.pathname.slice(new URL(siteRoot).pathname.length));
  return withFragment(new URL('embed.html', siteRoot), { w: el.localName, [STATE_KEY]: encodeLink(widgetState(el, key)), from });
}

/** This page, with the state `state`. */
export function pageUrl(state: LinkState): string {
  return withFragment(location.href, { [STATE_KEY]: encodeLink(state) });
}

/** The `s` of the page's fragment, or null. */
export function fragmentState(hash = location.hash): string | null {
  return new URLSearchParams(hash.replace(/^#/, '')).get(STATE_KEY);
}

/**
 * Open the fragment's state on the page. What cannot be read is said in a notice at the top
 * of the page (the widgets keep their usual settings); a value a widget cannot take is said on
 * that widget, as a bad attribute would be.
 */
export function restoreFromFragment(notice: HTMLElement): void {
  const text = fragmentState();
  if (text === null) return;
  const decoded = decodeLink(text);
  if (!decoded.ok) {
    showNotice(notice, [decoded.message]);
    return;
  }
  const { messages, focus } = applyPageState(decoded.state);
  showNotice(notice, messages);
  if (focus) revealShared(focus);
}

/** Scroll the shared widget into view and mark it until the reader does something. */
function revealShared(el: HTMLElement): void {
  el.setAttribute('data-shared', '');
  // After layout: the widgets size themselves in their first frame.
  requestAnimationFrame(() => el.scrollIntoView({ block: 'center' }));
  const clear = () => el.removeAttribute('data-shared');
  el.addEventListener('pointerdown', clear, { once: true });
  el.addEventListener('keydown', clear, { once: true });
}

function showNotice(notice: HTMLElement, messages: readonly string[]): void {
  notice.replaceChildren(
    ...messages.map((m) => {
      const p = document.createElement('p');
      p.textContent = m;
      return p;
    }),
  );
  notice.hidden = messages.length === 0;
}

/** Keep the fragment equal to the page's state while the reader changes widgets. */
export function followReaderChanges(): void {
  let timer = 0;
  document.addEventListener('change', (e) => {
    const source = (e as CustomEvent<{ source?: ChangeSource }>).detail?.source;
    if (!source || !isReaderChange(source) || !pageWidgets().includes(e.target as LinkableWidget)) return;
    clearTimeout(timer);
    timer = window.setTimeout(() => history.replaceState(history.state, '', pageUrl(pageState())), FRAGMENT_DELAY_MS);
  });
}

/**
 * Everything a site page needs: share links, the fragment's state opened, and followed.
 * `siteRoot` is the URL of the site's index folder (lessons are one level below it).
 */
export function installPageLinks(siteRoot: URL): void {
  setShareLinks({ pageLink: (el) => pageUrl(pageState(el)), embedLink: (el) => embedUrl(siteRoot, el as LinkableWidget) });
  const notice = document.createElement('div');
  notice.className = 'link-notice';
  notice.setAttribute('role', 'alert');
  notice.hidden = true;
  (document.querySelector('main') ?? document.body).prepend(notice);
  restoreFromFragment(notice);
  // A link pasted into this tab changes only the fragment: open its state too.
  window.addEventListener('hashchange', () => restoreFromFragment(notice));
  followReaderChanges();
}
