/**
 * The widgets' one string-to-HTML sink. On pages that require Trusted Types the markup goes
 * through PBR Lab's one policy (src/trustedTypes.ts).
 */
import { trustedHtml } from '../../trustedTypes';

/** Replace `el`'s content with `html` (markup built by this code, never a page's text). */
export function setHtml(el: Element, html: string): void {
  el.innerHTML = trustedHtml(html);
}
