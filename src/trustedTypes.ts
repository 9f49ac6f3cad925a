/**
 * PBR Lab's one Trusted Types policy, for pages that require Trusted Types
 * (`require-trusted-types-for 'script'`), named POLICY_NAME, which such a page lists in its
 * `trusted-types` directive (README, "Security"). It passes two kinds of value, both ours:
 * - HTML: each widget's template (a constant) and read-outs whose every interpolated value goes
 *   through escapeHtml (src/format.ts); src/widgets/base/html.ts is its one sink;
 * - script URLs: the environments' worker (src/gl/ibl/prepared.ts), same origin as the page only.
 * Where the browser has no Trusted Types, values are used as they are.
 */

export const POLICY_NAME = 'pbr-lab';

interface Policy {
  createHTML(html: string): unknown;
  createScriptURL(url: string): unknown;
}
interface TrustedTypesFactory {
  createPolicy(name: string, rules: { createHTML: (html: string) => string; createScriptURL: (url: string) => string }): Policy;
}

let policy: Policy | null | undefined;

/** A worker script from anywhere but this page's origin is refused (a worker must be same-origin anyway). */
function sameOriginOnly(url: string): string {
  if (new URL(url, location.href).origin !== location.origin) throw new TypeError(`pbr-lab: refused a worker script from another origin: ${url}`);
  return url;
}

function pbrPolicy(): Policy | null {
  if (policy === undefined) {
    const factory = (globalThis as { trustedTypes?: TrustedTypesFactory }).trustedTypes;
    try {
      policy = factory?.createPolicy(POLICY_NAME, { createHTML: (html) => html, createScriptURL: sameOriginOnly }) ?? null;
    } catch {
      // The page's CSP does not allow the name: the sinks fail with the browser's own error.
      policy = null;
    }
  }
  return policy;
}

/** `html` (markup built by this code, never a page's text) as the page's HTML sinks accept it. */
export function trustedHtml(html: string): string {
  const p = pbrPolicy();
  return (p ? p.createHTML(html) : html) as string;
}

/** A script URL of ours (the environments' worker) as `new Worker` accepts it. */
export function trustedScriptUrl(url: string): string {
  const p = pbrPolicy();
  return (p ? p.createScriptURL(url) : url) as string;
}
