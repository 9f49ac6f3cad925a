/**
 * Projector mode: larger type, thicker plot lines, darker colours on white, bigger controls, for a
 * classroom screen (PhET's projector colour profile is the model). The mode is one attribute on
 * the root element, `data-pbr-mode="projector"`; ./projector.css turns it into the page's sizes
 * and into the widgets' `--pbr-*` custom properties, which inherit into their shadow roots, so
 * the widgets follow without script.
 *
 * The mode at load comes from src/state/pageMode.ts (the URL, else the reader's last choice, else
 * off); a choice from the URL is remembered too.
 * Every `.projector-toggle` button (the page header's) switches it and shows it in aria-pressed.
 * A change fires MODE_EVENT on the document, for anything drawn by script that must follow.
 */
import './projector.css';
import { applyModeAtLoad, MODE_ATTRIBUTE, MODE_NAMES, type PageMode } from '../state/pageMode';

export type { PageMode };
export { MODE_ATTRIBUTE };
/** Fired on `document` when the mode changes; `detail` is the new PageMode. */
export const MODE_EVENT = 'pbr-modechange';
const TOGGLE_SELECTOR = '.projector-toggle';

function storeMode(mode: PageMode): void {
  try {
    localStorage.setItem(MODE_NAMES.storageKey, mode);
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
  if (!url.searchParams.has(MODE_NAMES.urlParam)) return;
  url.searchParams.delete(MODE_NAMES.urlParam);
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

/** The mode at load (src/state/pageMode.ts; the head's early script has set it already), a link's choice remembered, and the toggles wired. */
export function initProjectorMode(): void {
  const { mode, fromUrl } = applyModeAtLoad(MODE_NAMES, location.search);
  setMode(mode, fromUrl);
  installProjectorToggles();
}

// Run on import: the page entries import this module first, so the mode is set before the
// widgets are defined and before the deferred module scripts finish.
initProjectorMode();
