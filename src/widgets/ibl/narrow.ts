/**
 * <pbr-ibl> on a narrow screen (a phone): the pipeline ("The pipeline, step by step", a <details>)
 * starts folded, so the page below the comparison is not 700 px of intermediates the reader has not
 * asked for yet (issue 14's phone heights); its summary stays in view and opens it, laid out densely
 * (./styles.css, the same 34rem as its container query). A wide widget shows it open, as before.
 * Until the reader opens or closes it, the fold follows the widget's width (a phone turned
 * sideways, a window resized); after that the reader's choice stands.
 */

/** The widget width, in rem of the page's root font size, at or below which the pipeline starts folded. */
export const NARROW_REM = 34;

function isNarrow(width: number): boolean {
  const rem = Number.parseFloat(getComputedStyle(document.documentElement).fontSize) || 16;
  return width <= NARROW_REM * rem;
}

/** Fold `details` while `host` is narrow, until the reader toggles it. */
export function foldWhenNarrow(host: HTMLElement, details: HTMLDetailsElement): void {
  /** The state last set here; a toggle to any other state is the reader's. */
  let set: boolean | null = null;
  let readerChose = false;
  /** The width last decided for: opening or closing changes the height only, and is no reason to decide again. */
  let decidedFor = -1;
  details.addEventListener('toggle', () => {
    if (set !== null && details.open !== set) readerChose = true;
  });
  const observer = new ResizeObserver((entries) => {
    const width = entries[entries.length - 1]!.contentRect.width;
    if (readerChose) {
      observer.disconnect();
      return;
    }
    // Not laid out (off the page, display: none), or no wider or narrower: nothing to decide.
    if (width <= 0 || width === decidedFor) return;
    decidedFor = width;
    const open = !isNarrow(width);
    set = open;
    if (details.open !== open) details.open = open;
  });
  observer.observe(host);
}
