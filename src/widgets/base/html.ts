/**
 * The widgets' one string-to-HTML sink. On pages that require Trusted Types the markup goes
 * through PBR Lab's one policy (src/trustedTypes.ts).
 */
import { trustedHtml } from '../../trustedTypes';

/** Replace `el`'s content with `html` (markup built by this code, never a page's text). */
export function setHtml(el: Element, html: string): void {
  el.innerHTML = trustedHtml(html);
}

const templates = new WeakMap<object, HTMLTemplateElement>();

/** The template element of `owner` (a widget class), parsed from `markup` once. */
export function templateOf(owner: object, markup: string): HTMLTemplateElement {
  let t = templates.get(owner);
  if (!t) {
    t = document.createElement('template');
    setHtml(t, markup);
    templates.set(owner, t);
  }
  return t;
}
