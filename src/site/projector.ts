/**
 * Projector mode: larger type, thicker plot lines, darker colours on white, bigger controls, for a
 * classroom screen (PhET's projector colour profile is the model). The mode is one attribute on
 * the root element, `data-pbr-mode="projector"`; ./projector.css turns it into the page's sizes
 * and into the widgets' `--pbr-*` custom properties, which inherit into their shadow roots, so
 * the widgets follow without script.
 *
 * The mode comes from the URL (`?projector` or `?projector=1` on, `?projector=0` off), else from
 * what the reader chose last (localStorage), else off; a choice from the URL is remembered too.
 * Every `.projector-toggle` button (the page header's) switches it and shows it in aria-pressed.
 * A change fires MODE_EVENT on the document, for anything drawn by script that must follow.
 */
import './projector.css';

export type PageMode = 'default' | 'projector';

export const MODE_ATTRIBUTE = 'data-pbr-mode';
export const MODE_STORAGE_KEY = 'pbr-lab:mode';
export const MODE_URL_PARAM = 'projector';
/** Fired on `document` when the mode changes; `detail` is the new PageMode. */
export const MODE_EVENT = 'pbr-modechange';
const TOGGLE_SELECTOR = '.projector-toggle';
const OFF_VALUES = new Set(['0', 'false', 'off', 'no']);

/** The mode a query string asks for (`?projector`, `?projector=0`, ...), or null when it says nothing. */
export function modeFromSearch(search: string): PageMode | null {
  const params = new URLSearchParams(search);
  if (!params.has(MODE_URL_PARAM)) return null;
  const value = (params.get(MODE_URL_PARAM) ?? '').trim().toLowerCase();
  return OFF_VALUES.has(value) ? 'default' : 'projector';
}

/** The mode the reader chose last, or null (nothing stored, or storage refused). */
export function storedMode(): PageMode | null {
  try {
    const v = localStorage.getItem(MODE_STORAGE_KEY);
    return v === 'projector' || v === 'default' ? v : null;
  } catch {
    return null;
  }
}

function storeMode(mode: PageMode): void {
  try {
    localStorage.setItem(MODE_STORAGE_KEY, mode);
  } catch {
    // Storage refused (private mode, a sandboxed frame): the mode lasts for this page only.
  }
}

/** The page's current mode. */
export function currentMode(): PageMode {
  return document.documentElement.getAttribute(MODE_ATTRIBUTE) === 'projector' ? 'projector' : 'default';
}

function syncToggles(mode: PageMode): void {
  for (const b of document.querySelectorAll<HTMLButtonElement>(TOGGLE_SELECTOR)) {
    b.setAttribute('aria-pressed', String(mode === 'projector'));
  }
}

/** Applies a mode to the page (attribute, toggles, event) and, unless told not to, remembers it. */
export function setMode(mode: PageMode, remember = true): void {
  const before = currentMode();
  const root = document.documentElement;
  if (mode === 'projector') root.setAttribute(MODE_ATTRIBUTE, 'projector');
  else root.removeAttribute(MODE_ATTRIBUTE);
  syncToggles(mode);
  if (remember) storeMode(mode);
  if (mode !== before) document.dispatchEvent(new CustomEvent<PageMode>(MODE_EVENT, { detail: mode }));
}

/**
 * Drops `?projector` from the address (same entry, fragment kept), so that after the reader
 * toggles, a reload keeps their choice instead of the link's.
 */
function forgetUrlMode(): void {
  const url = new URL(location.href);
  if (!url.searchParams.has(MODE_URL_PARAM)) return;
  url.searchParams.delete(MODE_URL_PARAM);
  history.replaceState(history.state, '', url);
}

/** Wires the header's toggle buttons (native buttons: Enter and Space work). */
export function installProjectorToggles(): void {
  for (const b of document.querySelectorAll<HTMLButtonElement>(TOGGLE_SELECTOR)) {
    b.addEventListener('click', () => {
      setMode(currentMode() === 'projector' ? 'default' : 'projector');
      forgetUrlMode();
    });
  }
  syncToggles(currentMode());
}

/** The mode at load: the URL's (remembered), else the stored one, else off. */
export function initProjectorMode(): void {
  const fromUrl = modeFromSearch(location.search);
  setMode(fromUrl ?? storedMode() ?? 'default', fromUrl !== null);
  installProjectorToggles();
}

// Run on import: the page entries import this module first, so the mode is set before the
// widgets are defined and before the deferred module scripts finish.
initProjectorMode();
