/**
 * The shader playground's own page (/playground.html, a generated page: ./pages.ts): a free
 * playground that starts from the library's D_GGX, and one for the exercises, which the page's
 * script (./playground-page.ts) fills from ?exercise=<id> and lists with links.
 */
import { PROJECTOR_TOGGLE, pageHead } from './template.ts';

export function renderPlaygroundPage(): string {
  return `${pageHead({
    title: 'Shader playground · PBR Lab',
    description: 'Write the BRDF terms in GLSL and see them beside the reference, with every compile error at its line and exercises graded by physics.',
    script: '/src/site/playground-page.ts',
    bodyClass: 'playground-page',
  })}
<a class="skip-link" href="#main">Skip to the playground</a>
<header class="site-header">
<a class="site-name" href="index.html">PBR Lab</a>
<span class="site-where">Shader playground</span>
${PROJECTOR_TOGGLE}
</header>
<main id="main">
<h1>Shader playground</h1>
<p class="intro">Write any of the library's BRDF functions in GLSL ES 3.00 (<code>D_GGX</code>, <code>G_SchlickGGX</code>, <code>V_SmithGGXCorrelated</code>, <code>F_Schlick</code>, <code>Fd_Lambert</code>, <code>Fd_Burley</code>) with the library's signature: your version takes the library's place in the material shader, and your sphere is drawn beside the reference. <code>#include "brdf/…"</code> works, every error is shown at its line, and <code>uniform float uX; // @slider 0 1 0.5 "Label"</code> gives you a slider.</p>
<h2 id="free">Free playground</h2>
<pbr-playground id="free-playground" label="Your BRDF beside the reference"></pbr-playground>
<h2 id="exercises">Exercises</h2>
<p>Each exercise is graded by physics, not by pixels: the checks run your function on the GPU over many directions and roughnesses and compare it with the reference and with energy conservation.</p>
<nav aria-label="Exercises"><ol class="exercise-list"></ol></nav>
<pbr-playground id="exercise-playground" exercise="fresnel-schlick"></pbr-playground>
</main>
<footer class="site-footer"><p>PBR Lab: your text is kept in this browser (localStorage), per exercise.</p></footer>
</body>
</html>
`;
}
