/**
 * The embed page (/embed.html#w=pbr-material&s=...): one widget alone, no site chrome, sized to
 * its frame. The widget is made by the page's script (src/site/embed-page.ts) from the fragment;
 * nothing here busts frames (no X-Frame-Options, no frame-ancestors, no top-window checks).
 */
export function renderEmbedPage(): string {
  return `<!doctype html>
<html lang="en">
<head>
<meta charset="utf-8">
<meta name="viewport" content="width=device-width, initial-scale=1">
<link rel="icon" href="data:,">
<title>PBR Lab widget</title>
<meta name="description" content="One PBR Lab widget, for framing in another page.">
<script type="module" src="/src/site/embed-page.ts"></script>
</head>
<body class="embed-page">
<main id="main" class="embed-main" aria-live="polite">
<p class="embed-loading">Loading the widget…</p>
</main>
<p class="embed-open"><a id="open-in-lab" href="index.html" target="_blank" rel="noopener">Open in PBR Lab</a></p>
</body>
</html>
`;
}
