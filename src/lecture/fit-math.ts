/**
 * Display formulas that are wider than their box. CSS first lets KaTeX's line-break points (after a
 * relation such as = or ⇒, or a binary operator) wrap (styles.css); what still does not fit, such as
 * a matrix, is scaled down here, but never so far that any of its text falls under the site's
 * smallest size. Only what cannot fit even then scrolls sideways (with the edge shadows of lecture.css).
 */

/** The floor for any text, in CSS pixels (designed text starts at the --text-xs token, 13 px). */
export const MIN_TEXT_PX = 12;

/**
 * The font-size factor for a formula `contentWidth` wide in a box `boxWidth` wide, whose smallest text
 * is `smallestPx` at factor 1: as small as needed to fit, but keeping that text at `minPx` or more.
 * Returns 1 when it fits (never enlarges).
 */
export function fitFactor(contentWidth: number, boxWidth: number, smallestPx: number, minPx = MIN_TEXT_PX): number {
  if (!(contentWidth > boxWidth) || boxWidth <= 0) return 1;
  const fit = boxWidth / contentWidth;
  const floor = smallestPx > 0 ? Math.min(1, minPx / smallestPx) : 1;
  return Math.max(fit, floor);
}

/** The smallest computed font size of visible text inside `root`, in px (Infinity if none). */
export function smallestTextPx(root: Element): number {
  let smallest = Infinity;
  const walker = document.createTreeWalker(root, NodeFilter.SHOW_TEXT);
  for (let node = walker.nextNode(); node; node = walker.nextNode()) {
    // KaTeX's struts hold zero-width spaces at tiny sizes; they are layout, not text.
    if (!/[^\s\u200b]/.test(node.textContent ?? '')) continue;
    const parent = node.parentElement;
    // Script glyphs are held at the floor by CSS (styles.css), so scaling cannot push them below it.
    if (!parent || parent.closest('.mtight')) continue;
    const size = parseFloat(getComputedStyle(parent).fontSize);
    if (size > 0 && size < smallest) smallest = size;
  }
  return smallest;
}

/** Scales each too-wide display formula under `root` to fit (see the module comment). */
export function fitDisplayMath(root: ParentNode): void {
  for (const box of root.querySelectorAll<HTMLElement>('.math-display')) {
    const display = box.querySelector<HTMLElement>('.katex-display');
    if (!display) continue;
    display.style.fontSize = '';
    const available = box.clientWidth;
    const needed = box.scrollWidth;
    if (needed <= available + 1) continue;
    const factor = fitFactor(needed, available, smallestTextPx(display));
    if (factor < 1) display.style.fontSize = `${(factor * 100).toFixed(1)}%`;
  }
}

/**
 * Keeps the formulas under `root` fitted while its width changes (rotation, resize, web fonts arriving).
 * Returns a function that stops watching.
 */
export function keepDisplayMathFitted(root: HTMLElement): () => void {
  let lastWidth = -1;
  let frame = 0;
  const refit = () => {
    cancelAnimationFrame(frame);
    frame = requestAnimationFrame(() => fitDisplayMath(root));
  };
  const observer = new ResizeObserver(() => {
    const width = root.clientWidth;
    if (width === lastWidth) return;
    lastWidth = width;
    refit();
  });
  observer.observe(root);
  void document.fonts?.ready.then(refit);
  return () => {
    cancelAnimationFrame(frame);
    observer.disconnect();
  };
}
