/**
 * Widgets on demand, for the site's pages: each `<pbr-*>` element's module (and what it needs:
 * three.js, the shaders, the IBL engine) is fetched only when a page has that element, so a
 * page of SVG plots loads no three.js. Every widget folder with an `element.ts`
 * (src/widgets/<noun>/element.ts, which calls `defineWidget('pbr-<noun>', ...)`) is a loader
 * here (Vite's import.meta.glob: one dynamic import per widget, so a new widget folder is
 * registered by being there; tests/unit/widgets/on-demand.test.ts holds each folder's tag equal
 * to the one its module defines). Once loaded, `customElements.get(tag)` is the class, as with
 * the eager entry (./index.ts, the widget bundle's API, which imports every widget).
 */

type Loader = () => Promise<unknown>;

/** src/widgets/<noun>/element.ts -> its module, for every widget folder (base/ is the shared base, not a widget). */
const MODULES: Readonly<Record<string, Loader>> = import.meta.glob(['./*/element.ts', '!./base/element.ts']);

/** `./<noun>/element.ts` -> `pbr-<noun>`. */
export function tagOfModule(modulePath: string): string {
  const noun = modulePath.split('/')[1];
  if (!noun) throw new Error(`not a widget module path: ${modulePath}`);
  return `pbr-${noun}`;
}

const LOADERS: ReadonlyMap<string, Loader> = new Map(Object.entries(MODULES).map(([file, load]) => [tagOfModule(file), load]));

/** Every widget tag this site has, loaded or not. */
export const WIDGET_TAGS: readonly string[] = [...LOADERS.keys()];

/** Whether `tag` names a PBR Lab widget (loaded or not). */
export function isKnownWidgetTag(tag: string): boolean {
  return LOADERS.has(tag);
}

const loading = new Map<string, Promise<void>>();

/** Load and define `tag`'s element (once; a tag that is not a widget resolves at once). */
export function loadWidget(tag: string): Promise<void> {
  const load = LOADERS.get(tag);
  if (!load || customElements.get(tag)) return Promise.resolve();
  let p = loading.get(tag);
  if (!p) {
    p = load().then(() => undefined);
    loading.set(tag, p);
  }
  return p;
}

/** The widget tags used under `root` (itself included when it is an element). */
function tagsUnder(root: ParentNode): string[] {
  const tags = WIDGET_TAGS.filter((t) => root.querySelector(t));
  if (root instanceof Element && LOADERS.has(root.localName) && !tags.includes(root.localName)) tags.push(root.localName);
  return tags;
}

/**
 * Define every widget the page uses, and from then on any widget added to the light DOM later
 * (a MutationObserver): resolves when those present now are defined.
 */
export function defineWidgetsOnDemand(doc: Document = document): Promise<void> {
  const observer = new MutationObserver((records) => {
    for (const r of records) for (const n of r.addedNodes) if (n instanceof Element) for (const t of tagsUnder(n)) void loadWidget(t);
  });
  observer.observe(doc.documentElement, { childList: true, subtree: true });
  return Promise.all(tagsUnder(doc).map(loadWidget)).then(() => undefined);
}
