/**
 * The lesson pipeline, in Node (no browser): Markdown + KaTeX at build time, `<<<` code imports
 * from real files, containers, front matter, and a real `vite build` that emits one page per
 * lesson and fails loudly on a broken one.
 */
import { expect, test } from '@playwright/test';
import { mkdirSync, readFileSync, readdirSync, rmSync, writeFileSync, existsSync } from 'node:fs';
import path from 'node:path';
import { build } from 'vite';
import { createMarkdown, renderMarkdown, type RenderEnv } from '../../src/site/markdown.ts';
import { extractRegion } from '../../src/site/codeImport.ts';
import { listLessons, renderLesson } from '../../src/site/lessons.ts';
import { lessonsPlugin } from '../../src/site/plugin.ts';

const ROOT = path.resolve(import.meta.dirname, '../..');
const env = (): RenderEnv => ({ file: 'lessons/99-test.md', lineOffset: 4, imports: [] });
const render = (src: string, root = ROOT) => renderMarkdown(createMarkdown(root), src, env());

test.describe('markdown', () => {
  test('display and inline math are typeset to KaTeX HTML with MathML', () => {
    const html = render('Inline $\\alpha = r^2$.\n\n$$\nD = \\frac{\\alpha^2}{\\pi}\n$$\n');
    expect(html).toContain('<span class="katex">');
    expect(html).toContain('class="katex-display"');
    expect(html).toContain('<math');
    expect(html).not.toContain('$');
  });

  test('\\htmlData{term=...} becomes data-term; other HTML commands and unknown terms fail', () => {
    expect(render('$\\htmlData{term=D}{D(h)}$')).toContain('data-term="D"');
    expect(() => render('$\\htmlClass{x}{D}$')).toThrow(/\\htmlClass is not allowed/);
    expect(() => render('$\\htmlData{term=Q}{D}$')).toThrow(/expected term=one of D, G, F, denominator, diffuse, specular/);
    expect(() => render('$\\htmlData{term=D,foo=1}{D}$')).toThrow(/expected term=/);
  });

  test('a LaTeX error fails loudly with the lesson file', () => {
    expect(() => render('$\\frac{1}$')).toThrow(/lessons\/99-test\.md/);
  });

  test('::: try and ::: answer render; an unknown container fails', () => {
    const html = render('::: try\nDrag it.\n:::\n\n::: answer Why $F_0 = 0.04$?\nBecause.\n:::\n');
    expect(html).toContain('<div class="callout try"><p class="callout-title">Try this</p>');
    expect(html).toMatch(/<details class="answer"><summary>Why <span class="katex">[\s\S]*<\/summary><div class="answer-body">\s*<p>Because.<\/p>/);
    expect(() => render('::: answer\nNo question.\n:::\n')).toThrow();
    expect(() => render('::: tip\nHello\n:::\n')).toThrow(/unknown or unclosed container/);
  });

  test('a widget tag alone on a line is not wrapped in a paragraph', () => {
    const html = render('Text.\n\n<pbr-material roughness="0.3"></pbr-material>\n');
    expect(html).toContain('<pbr-material roughness="0.3"></pbr-material>');
    expect(html).not.toMatch(/<p>\s*<pbr-material/);
  });
});

test.describe('code imports', () => {
  test('<<< imports a region of a real file, verbatim, without its markers', () => {
    const html = render('<<< src/color/srgb.ts#srgbToLinear\n');
    const file = readFileSync(path.join(ROOT, 'src/color/srgb.ts'), 'utf8');
    const inner = file.split('// #region srgbToLinear\n')[1]!.split('// #endregion srgbToLinear')[0]!.trimEnd();
    const escaped = inner.replace(/&/g, '&amp;').replace(/</g, '&lt;').replace(/>/g, '&gt;').replace(/"/g, '&quot;');
    expect(html).toContain(escaped);
    expect(html).not.toContain('#region');
    expect(html).toContain('From <code>src/color/srgb.ts</code> (region <code>srgbToLinear</code>)');
  });

  test('regions: nested markers dropped, common indent removed, missing ends reported', () => {
    const text = ['x', '  // #region outer', '  a', '  // #region inner', '    b', '  // #endregion inner', '  c', '  // #endregion outer'].join('\n');
    expect(extractRegion(text, 'outer', 'f')).toBe('a\n  b\nc');
    expect(extractRegion(text, 'inner', 'f')).toBe('b');
    expect(() => extractRegion(text, 'nope', 'f')).toThrow(/no "\/\/ #region nope"/);
    expect(() => extractRegion('// #region r\nx\n', 'r', 'f')).toThrow(/has no "\/\/ #endregion r"/);
  });

  test('a missing file or region fails with the lesson line (front matter counted)', () => {
    expect(() => render('Intro.\n\n<<< shaders/nope.glsl\n')).toThrow('lessons/99-test.md:7: imported file shaders/nope.glsl does not exist');
    expect(() => render('<<< src/color/srgb.ts#nope\n')).toThrow(/lessons\/99-test\.md:5: src\/color\/srgb\.ts: no "\/\/ #region nope"/);
    expect(() => render('<<< ../outside.txt\n')).toThrow(/outside the repository/);
  });
});

test.describe('lessons', () => {
  test('every lesson in lessons/ has valid front matter, a unique order and renders', () => {
    const all = listLessons(path.join(ROOT, 'lessons'), ROOT);
    expect(all.length).toBeGreaterThan(0);
    for (const l of all) {
      const page = renderLesson(l, all, ROOT);
      expect(page.html).toContain(`<h1>`);
    }
  });

  // biome-ignore lint/correctness/noEmptyPattern: Playwright's signature for a test that uses no fixture
  test('prev/next follow `order` and skip drafts', ({}, testInfo) => {
    const dir = testInfo.outputPath('lessons');
    mkdirSync(dir, { recursive: true });
    const write = (name: string, fm: string) => writeFileSync(path.join(dir, name), `---\n${fm}\n---\nBody of ${name}.\n`);
    write('01-a.md', 'title: A\norder: 1\nsummary: a.');
    write('02-b.md', 'title: B\norder: 5\nsummary: b.');
    write('03-c.md', 'title: C\norder: 3\nsummary: c.');
    write('00-draft.md', 'title: Draft\norder: 2\nsummary: d.\ndraft: true');
    const all = listLessons(dir, ROOT);
    expect(all.map((l) => l.slug)).toEqual(['01-a', '00-draft', '03-c', '02-b']);
    const c = renderLesson(all.find((l) => l.slug === '03-c')!, all, ROOT).html;
    expect(c).toContain('href="01-a.html" rel="prev"');
    expect(c).toContain('href="02-b.html" rel="next"');
    expect(c).toContain('Lesson 2 of 3');
    const d = renderLesson(all.find((l) => l.slug === '00-draft')!, all, ROOT).html;
    expect(d).not.toContain('rel="prev"');
    write('04-d.md', 'title: D\norder: 3\nsummary: clash.');
    expect(() => listLessons(dir, ROOT)).toThrow(/order 3 is already taken/);
    rmSync(path.join(dir, '04-d.md'));
    write('05-e.md', 'title: E\norder: 9');
    expect(() => listLessons(dir, ROOT)).toThrow(/05-e\.md: front matter "summary" must be one sentence/);
  });
});

test.describe('vite build', () => {
  test.setTimeout(180_000);

  // biome-ignore lint/correctness/noEmptyPattern: Playwright's signature for a test that uses no fixture
  test('emits one HTML page per lesson with typeset math, and the index lists them', async ({}, testInfo) => {
    const outDir = testInfo.outputPath('dist');
    await build({ root: ROOT, logLevel: 'error', build: { outDir, emptyOutDir: true } });
    const lessons = listLessons(path.join(ROOT, 'lessons'), ROOT);
    // Published lessons are built and listed; drafts (00-sample) are served in dev only.
    for (const l of lessons) expect(existsSync(path.join(outDir, 'lessons', `${l.slug}.html`)), l.slug).toBe(!l.draft);
    expect(lessons.some((l) => l.draft)).toBe(true);
    const index = readFileSync(path.join(outDir, 'index.html'), 'utf8');
    for (const l of lessons.filter((x) => !x.draft)) expect(index).toContain(`href="lessons/${l.slug}.html"`);
    // Lesson 2 has display math.
    const sample = readFileSync(path.join(outDir, 'lessons', '02-energy-conservation.html'), 'utf8');
    expect(sample).toContain('class="katex-display"');
    expect(sample).toMatch(/<script type="module" crossorigin src="\.\.\/assets\/lesson-page-[\w-]+\.js">/);
    const assets = readdirSync(path.join(outDir, 'assets'));
    expect(assets.some((a) => a.startsWith('KaTeX_Main-Regular'))).toBe(true);
  });

  // biome-ignore lint/correctness/noEmptyPattern: Playwright's signature for a test that uses no fixture
  test('a lesson importing a missing file fails the build, naming the lesson and line', async ({}, testInfo) => {
    const rel = path.relative(ROOT, testInfo.outputPath('broken-lessons'));
    const dir = path.join(ROOT, rel);
    mkdirSync(dir, { recursive: true });
    writeFileSync(path.join(dir, '01-broken.md'), '---\ntitle: Broken\norder: 1\nsummary: s.\n---\n\nText.\n\n<<< shaders/does-not-exist.glsl\n');
    const run = build({
      root: ROOT,
      configFile: false,
      logLevel: 'silent',
      plugins: [lessonsPlugin({ dir: rel })],
      build: { outDir: testInfo.outputPath('dist-broken'), emptyOutDir: true },
    });
    await expect(run).rejects.toThrow(/01-broken\.md:9: imported file shaders\/does-not-exist\.glsl does not exist/);
  });
});
