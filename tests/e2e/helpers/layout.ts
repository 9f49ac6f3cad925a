/** Layout measurements for the e2e specs: the boxes of the text a reader sees inside each widget. */
import type { Page } from '@playwright/test';

export interface TextBox {
  /** The widget's tag and its index on the page, e.g. `pbr-material#2`. */
  widget: string;
  /** The text (its first 40 characters). */
  text: string;
  /** One line box of the text (a text that wraps has one per line). */
  left: number;
  top: number;
  right: number;
  bottom: number;
  /** Which text node of the widget the box belongs to (boxes of one node never count as overlapping). */
  node: number;
}

/**
 * The line boxes of every visible text node inside each widget's shadow root (HTML and SVG
 * text), from Range.getClientRects: the glyphs' boxes, one per line, not the element's box, so a
 * label whose element is wide but whose text is short is measured by its text. Skipped: text
 * that is not rendered (display: none, visibility hidden, zero size) and screen-reader-only text
 * (.sr-only, or any element clipped to 1 px).
 */
export async function leafTextBoxes(page: Page): Promise<TextBox[]> {
  return page.evaluate(() => {
    const out: TextBox[] = [];
    let node = 0;
    const hosts = [...document.querySelectorAll('*')].filter((el) => el.localName.startsWith('pbr-') && el.shadowRoot);
    const counts = new Map<string, number>();
    for (const host of hosts) {
      const n = counts.get(host.localName) ?? 0;
      counts.set(host.localName, n + 1);
      const widget = `${host.localName}#${n}`;
      const walker = document.createTreeWalker(host.shadowRoot!, NodeFilter.SHOW_TEXT);
      for (let t = walker.nextNode(); t; t = walker.nextNode()) {
        const text = t.textContent?.trim() ?? '';
        const parent = t.parentElement;
        if (!text || !parent) continue;
        const style = getComputedStyle(parent);
        if (style.visibility !== 'visible' || parent.closest('.sr-only, option, style, script, title')) continue;
        // Clipped to a pixel for screen readers only (the visually hidden pattern, whatever its class).
        const box = parent.getBoundingClientRect();
        if (box.width <= 1 || box.height <= 1) continue;
        const range = document.createRange();
        range.selectNodeContents(t);
        node++;
        for (const r of range.getClientRects()) {
          if (r.width < 1 || r.height < 1) continue;
          out.push({ widget, text: text.slice(0, 40), left: r.left, top: r.top, right: r.right, bottom: r.bottom, node });
        }
      }
    }
    return out;
  });
}

/**
 * How far two boxes may share an edge before they count as overlapping: 2 px each way. A line
 * box is the font's ascent to descent, which at line-height 1.4 leaves a gap between lines, but
 * glyph boxes of neighbouring inline texts can touch by a sub-pixel after rounding; a real
 * collision (one label drawn over another) overlaps by several pixels.
 */
const OVERLAP_TOLERANCE_PX = 2;

/** Pairs of boxes of different text nodes of one widget that overlap by more than the tolerance both ways. */
export function overlappingPairs(boxes: readonly TextBox[]): [TextBox, TextBox][] {
  const pairs: [TextBox, TextBox][] = [];
  for (let i = 0; i < boxes.length; i++) {
    for (let j = i + 1; j < boxes.length; j++) {
      const a = boxes[i]!;
      const b = boxes[j]!;
      if (a.widget !== b.widget || a.node === b.node) continue;
      const w = Math.min(a.right, b.right) - Math.max(a.left, b.left);
      const h = Math.min(a.bottom, b.bottom) - Math.max(a.top, b.top);
      if (w > OVERLAP_TOLERANCE_PX && h > OVERLAP_TOLERANCE_PX) pairs.push([a, b]);
    }
  }
  return pairs;
}
