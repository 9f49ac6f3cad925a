/**
 * The widgets' one string-to-HTML sink, for pages that require Trusted Types
 * (`require-trusted-types-for 'script'`): the markup is ours (each widget's template, a constant,
 * and read-outs whose every interpolated value goes through escapeHtml in src/format.ts), and it
 * goes through one policy named POLICY_NAME, which such a page lists in its `trusted-types`
 * directive (README, "Security"). Where the browser has no Trusted Types, strings are used as they are.
 */

export const POLICY_NAME = 'pbr-lab';

interface HtmlPolicy {
  createHTML(html: string): unknown;
}
interface TrustedTypesFactory {
  createPolicy(name: string, rules: { createHTML: (html: string) => string }): HtmlPolicy;
}

let policy: HtmlPolicy | null | undefined;

function htmlPolicy(): HtmlPolicy | null {
  if (policy === undefined) {
    const factory = (globalThis as { trustedTypes?: TrustedTypesFactory }).trustedTypes;
    try {
      policy = factory?.createPolicy(POLICY_NAME, { createHTML: (html) => html }) ?? null;
    } catch {
      // The page's CSP does not allow the name: the write below fails with the browser's own error.
      policy = null;
    }
  }
  return policy;
}

/** Replace `el`'s content with `html` (markup built by this code, never a page's text). */
export function setHtml(el: Element, html: string): void {
  const p = htmlPolicy();
  el.innerHTML = (p ? p.createHTML(html) : html) as string;
}
