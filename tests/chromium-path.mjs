// Where the browser for Playwright lives: CHROMIUM_PATH overrides Debian's /usr/bin/chromium.
export const DEFAULT_CHROMIUM = '/usr/bin/chromium';
export function chromiumPath() {
  return process.env.CHROMIUM_PATH || DEFAULT_CHROMIUM;
}
