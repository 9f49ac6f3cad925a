/**
 * The embed page (/embed.html#w=pbr-material&s=...): one widget alone, no site chrome, sized to
 * its frame. The widget is made by the page's script (src/site/embed-page.ts) from the fragment;
 * nothing here busts frames (no X-Frame-Options, no frame-ancestors, no top-window checks).
 */
import { pageHead } from './template.ts';

export function renderEmbedPage(): string {
  return `${pageHead({ title: 'PBR Lab widget', description: 'One PBR Lab widget, for framing in another page.', script: '/src/site/embed-page.ts', bodyClass: 'embed-page' })}
<main id="main" class="embed-main" aria-live="polite">
<p class="embed-loading">Loading the widget…</p>
</main>
<p class="embed-open"><a id="open-in-lab" href="index.html" target="_blank" rel="noopener">Open in PBR Lab</a></p>
</body>
</html>
`;
}
