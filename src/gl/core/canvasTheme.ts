/**
 * What the WebGL pictures draw in the page's mode: the backdrop around a sphere or a lobe, the
 * heat maps' colours and the 3D lobe's arrows. Projector mode (src/site/projector.ts) is one
 * attribute on the root element; the CSS of the page and of the widgets follows it through
 * custom properties, and the pictures follow it through this module: a widget reads
 * canvasTheme() when it draws, and onCanvasThemeChange tells it to draw again.
 *
 * On a projector the light of the room lifts black (src/color/lab.ts withFlare), so a dark
 * backdrop turns grey and the dark ends of the colour maps run together; PhET's projector
 * profile answers with white backgrounds and darker, more saturated colours, and so does this.
 */
import { type ColorMap, ERROR_RAMP, ERROR_RAMP_PROJECTOR, INFERNO, INFERNO_PROJECTOR, VIRIDIS, VIRIDIS_PROJECTOR } from '../../color/colorMaps';
import { MODE_ATTRIBUTE } from '../../state/pageMode';

export interface CanvasTheme {
  readonly name: 'default' | 'projector';
  /** Around the sphere, the lobe and the IBL pictures (sRGB hex). */
  readonly background: string;
  /** The furnace's |1 − L| map (src/gl/furnace/heatmap.ts). */
  readonly heat: ColorMap;
  /** The IBL comparisons' error map (src/gl/ibl/constants.ts). */
  readonly error: ColorMap;
  /** The 3D lobe's surface, low to high value (src/gl/lobe3d/constants.ts). */
  readonly surface: ColorMap;
  /** Text drawn over the pictures on the backdrop (the furnace's panel titles and values). */
  readonly label: string;
  /** The 3D lobe's arrows (0xRRGGBB, sRGB). */
  readonly arrows: { readonly normal: number; readonly view: number; readonly mirror: number };
}

/** Dark, so highlights read; the arrows are Okabe and Ito's colour-blind-safe sky blue and orange, and white. */
export const DEFAULT_CANVAS_THEME: CanvasTheme = {
  name: 'default',
  background: '#1c1e22',
  heat: INFERNO,
  error: ERROR_RAMP,
  surface: VIRIDIS,
  label: '#f3f4f6',
  arrows: { normal: 0xffffff, view: 0x56b4e9, mirror: 0xe69f00 },
};

/**
 * Light grey, not white, so a white sphere's lit edge still shows against it; the maps respaced
 * for a lit room's flare (src/color/colorMaps.ts); the arrows in the darker blue and orange of
 * Okabe and Ito's palette, and black.
 */
export const PROJECTOR_CANVAS_THEME: CanvasTheme = {
  name: 'projector',
  background: '#d9dce1',
  heat: INFERNO_PROJECTOR,
  error: ERROR_RAMP_PROJECTOR,
  surface: VIRIDIS_PROJECTOR,
  label: '#000000',
  arrows: { normal: 0x000000, view: 0x0072b2, mirror: 0xd55e00 },
};

/** The theme of the page's current mode (the default one outside a browser). */
export function canvasTheme(): CanvasTheme {
  const projector = typeof document !== 'undefined' && document.documentElement.getAttribute(MODE_ATTRIBUTE) === 'projector';
  return projector ? PROJECTOR_CANVAS_THEME : DEFAULT_CANVAS_THEME;
}

const listeners = new Set<(theme: CanvasTheme) => void>();
let observer: MutationObserver | null = null;
let last: CanvasTheme = DEFAULT_CANVAS_THEME;

/**
 * Calls `listener` with the new theme whenever the page's mode changes (one observer of the
 * root element's attribute for the whole page, made on first use). Returns the unsubscribe.
 */
export function onCanvasThemeChange(listener: (theme: CanvasTheme) => void): () => void {
  if (!observer && typeof MutationObserver !== 'undefined') {
    last = canvasTheme();
    observer = new MutationObserver(notify);
    observer.observe(document.documentElement, { attributes: true, attributeFilter: [MODE_ATTRIBUTE] });
  }
  listeners.add(listener);
  return () => listeners.delete(listener);
}

function notify(): void {
  const theme = canvasTheme();
  if (theme === last) return;
  last = theme;
  for (const l of [...listeners]) l(theme);
}
