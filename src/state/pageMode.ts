/**
 * The page's mode at load, before anything is painted. Projector mode is one attribute on the
 * root element, MODE_ATTRIBUTE: the site's CSS (src/site/projector.css) and the widgets' WebGL
 * pictures (src/gl/core/canvasTheme.ts) follow it. The mode comes from the URL
 * (`?projector` or `?projector=1` on, `?projector=0` off), else from what the reader chose last
 * (localStorage), else off.
 *
 * The page's module scripts run after the first paint on a slow connection (measured on the
 * built site: 2.6 s of the default look, then the jump to projector's larger type), so every
 * page with the projector toggle starts with a small classic script in its head
 * (earlyModeScript, injected by the projectorEarly Vite plugin) that sets the attribute as the
 * head is parsed; src/site/projector.ts runs the same function again as a module and wires the
 * toggles.
 */
/** The root element's attribute that says the page's mode ("projector", or absent). */
export const MODE_ATTRIBUTE = 'data-pbr-mode';

export type PageMode = 'default' | 'projector';

export interface ModeNames {
  /** The root element's attribute. */
  readonly attribute: string;
  /** The localStorage key of the reader's last choice. */
  readonly storageKey: string;
  /** The query parameter of a link. */
  readonly urlParam: string;
  /** Values of the parameter that turn the mode off (anything else turns it on). */
  readonly offValues: readonly string[];
}

export const MODE_NAMES: ModeNames = {
  attribute: MODE_ATTRIBUTE,
  storageKey: 'pbr-lab:mode',
  urlParam: 'projector',
  offValues: ['0', 'false', 'off', 'no'],
};

/**
 * Works out the mode at load from the query string and storage, and sets the root's attribute.
 * Self-contained (it names nothing outside its own body), because earlyModeScript inlines its
 * source into the pages' heads.
 */
export function applyModeAtLoad(names: ModeNames, search: string): { mode: PageMode; fromUrl: boolean } {
  const params = new URLSearchParams(search);
  const fromUrl = params.has(names.urlParam);
  let mode: PageMode = 'default';
  if (fromUrl) {
    const value = (params.get(names.urlParam) ?? '').trim().toLowerCase();
    mode = names.offValues.includes(value) ? 'default' : 'projector';
  } else {
    try {
      if (localStorage.getItem(names.storageKey) === 'projector') mode = 'projector';
    } catch {
      // Storage refused (private mode, a sandboxed frame): the default.
    }
  }
  if (mode === 'projector') document.documentElement.setAttribute(names.attribute, 'projector');
  else document.documentElement.removeAttribute(names.attribute);
  return { mode, fromUrl };
}

/** The classic script for a page's head: applyModeAtLoad on the page's own query string. */
export function earlyModeScript(): string {
  return `(${applyModeAtLoad.toString()})(${JSON.stringify(MODE_NAMES)}, location.search);`;
}
