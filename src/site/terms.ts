/**
 * Equation links: a KaTeX term written `\htmlData{term=D}{D(\mathbf{h})}` carries data-term="D".
 * Pointing at it (hover) shows that term alone in every <pbr-material> on the page and says so;
 * leaving restores. KaTeX's visual HTML is aria-hidden (screen readers read its MathML), so the
 * terms themselves cannot take keyboard focus without hiding focus from assistive technology;
 * instead each equation with linked terms gets a row of real buttons after it ("Show alone:
 * D, G, F ...") that do the same on focus and hover, and toggle on press.
 */
import { LINKABLE_TERMS, TERM_NAMES, type LinkableTerm } from '../state/material';
import type { PbrMaterial } from '../widgets/material/element';

const isTerm = (t: string | undefined): t is LinkableTerm => !!t && (LINKABLE_TERMS as readonly string[]).includes(t);

function widgets(): PbrMaterial[] {
  return [...document.querySelectorAll('pbr-material')];
}

let active: LinkableTerm | null = null;
let pinned = false;

function show(term: LinkableTerm | null): void {
  if (term === active) return;
  active = term;
  for (const w of widgets()) w.showTermAlone(term);
  for (const el of document.querySelectorAll<HTMLElement>('[data-term]')) {
    el.classList.toggle('term-active', term !== null && el.dataset.term === term);
  }
  for (const b of document.querySelectorAll<HTMLButtonElement>('button[data-show-term]')) {
    b.setAttribute('aria-pressed', String(term !== null && b.dataset.showTerm === term && pinned));
  }
}

/** The block an equation sits in: a display equation's paragraph, or the inline math's paragraph. */
function equationBlock(katexRoot: Element): Element {
  return katexRoot.closest('.katex-display')?.parentElement ?? katexRoot.closest('p, li, td, dd, figcaption') ?? katexRoot.parentElement ?? katexRoot;
}

function buttonRow(terms: LinkableTerm[]): HTMLElement {
  const row = document.createElement('div');
  row.className = 'term-buttons';
  const label = document.createElement('span');
  label.className = 'term-buttons-label';
  label.textContent = 'Show alone in the widgets:';
  row.append(label);
  for (const t of terms) {
    const b = document.createElement('button');
    b.type = 'button';
    b.dataset.showTerm = t;
    b.setAttribute('aria-pressed', 'false');
    b.textContent = t === 'denominator' ? '4 (n·l)(n·v)' : t;
    b.setAttribute('aria-label', `Show ${TERM_NAMES[t]} alone`);
    row.append(b);
  }
  return row;
}

/**
 * The innermost term whose box contains the point. Geometric, not event targets: KaTeX stacks a
 * fraction's rows in absolutely placed spans whose boxes overlap, so the numerator's row covers
 * the denominator and a denominator term would never receive the pointer.
 */
function termAt(terms: readonly HTMLElement[], x: number, y: number): LinkableTerm | null {
  let best: { term: LinkableTerm; area: number } | null = null;
  for (const el of terms) {
    const r = el.getBoundingClientRect();
    if (x < r.left || x > r.right || y < r.top || y > r.bottom) continue;
    const area = r.width * r.height;
    const t = el.dataset.term;
    if (isTerm(t) && (!best || area < best.area)) best = { term: t, area };
  }
  return best?.term ?? null;
}

function bindEquation(katexRoot: HTMLElement, terms: HTMLElement[]): void {
  katexRoot.addEventListener('pointermove', (e) => {
    if (!pinned) show(termAt(terms, e.clientX, e.clientY));
  });
  katexRoot.addEventListener('pointerleave', () => {
    if (!pinned) show(null);
  });
}

export function installTermLinks(root: ParentNode = document): void {
  const byBlock = new Map<Element, Set<LinkableTerm>>();
  for (const katexRoot of root.querySelectorAll<HTMLElement>('.katex')) {
    const terms = [...katexRoot.querySelectorAll<HTMLElement>('.katex-html [data-term]')].filter((el) => isTerm(el.dataset.term));
    if (!terms.length) continue;
    for (const el of terms) el.classList.add('term-link');
    bindEquation(katexRoot, terms);
    const block = equationBlock(katexRoot);
    const set = byBlock.get(block) ?? new Set<LinkableTerm>();
    for (const el of terms) set.add(el.dataset.term as LinkableTerm);
    byBlock.set(block, set);
  }
  for (const [block, set] of byBlock) {
    const row = buttonRow(LINKABLE_TERMS.filter((t) => set.has(t)));
    block.after(row);
    for (const b of row.querySelectorAll<HTMLButtonElement>('button')) {
      const t = b.dataset.showTerm as LinkableTerm;
      b.addEventListener('pointerenter', () => {
        if (!pinned) show(t);
      });
      b.addEventListener('pointerleave', () => {
        if (!pinned) show(null);
      });
      b.addEventListener('focus', () => {
        if (!pinned) show(t);
      });
      b.addEventListener('blur', () => {
        if (!pinned) show(null);
      });
      b.addEventListener('click', () => {
        pinned = !(pinned && active === t);
        active = null; // force a refresh of pressed states
        show(pinned ? t : null);
      });
    }
  }
  document.addEventListener('keydown', (e) => {
    if (e.key === 'Escape' && active) {
      pinned = false;
      show(null);
    }
  });
}
