/**
 * Offline reading: registers the service worker that vite-plugin-pwa writes into the built site
 * (dist/sw.js, configured in vite.config.ts), which precaches every page, script, stylesheet,
 * font and environment map, so the site works with no network after one visit.
 *
 * Only in a production build: the dev server has no sw.js, and a worker caching dev modules would
 * serve stale code. The built site is meant to be copied anywhere (a USB stick, an LMS, a
 * sub-path of a course server), so the worker's URL is found from this module's own, which is
 * always in the build's assets/ folder one level below the site root; its scope is then the
 * folder it sits in, the site root, whatever path that has.
 */

/** The site root of the built site: this module is bundled into `<root>/assets/*.js`. */
export function siteRoot(moduleUrl: string): URL {
  return new URL('../', moduleUrl);
}

/** Register `<root>/sw.js`; never throws: without it the page works as before, online only. */
export async function registerOffline(moduleUrl: string): Promise<ServiceWorkerRegistration | undefined> {
  // file:// pages, old browsers, and private modes that refuse workers have no serviceWorker.
  if (!('serviceWorker' in navigator)) return undefined;
  const root = siteRoot(moduleUrl);
  try {
    return await navigator.serviceWorker.register(new URL('sw.js', root), { scope: root.pathname });
  } catch (e) {
    // Insecure origin, a server without sw.js, a browser setting: the page still works online.
    console.info(`PBR Lab: offline use is not available here (${e instanceof Error ? e.message : String(e)}).`);
    return undefined;
  }
}

/** After the page has loaded: the worker's first install downloads the whole site (about 2.5 MB), which must not compete with the page's own files. */
function registerAfterLoad(): void {
  const register = () => void registerOffline(import.meta.url);
  if (document.readyState === 'complete') register();
  else window.addEventListener('load', register, { once: true });
}

if (import.meta.env.PROD) registerAfterLoad();
