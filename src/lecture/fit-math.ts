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

/**
 * Scales each too-wide display formula under `root` to fit (see the module comment). All sizes are
 * read before any is written: a write between two reads makes the browser lay the page out again for
 * the second, and on a phone's slide with a dozen formulas that was 230 ms of layouts in one task.
 */
export function fitDisplayMath(root: ParentNode): void {
  const displays: { box: HTMLElement; display: HTMLElement }[] = [];
  for (const box of root.querySelectorAll<HTMLElement>('.math-display')) {
    const display = box.querySelector<HTMLElement>('.katex-display');
    if (display) displays.push({ box, display });
  }
  for (const { display } of displays) display.style.fontSize = '';
  const tooWide = displays
    .map(({ box, display }) => ({ display, available: box.clientWidth, needed: box.scrollWidth }))
    .filter(({ available, needed }) => needed > available + 1);
  const factors = tooWide.map(({ display, available, needed }) => fitFactor(needed, available, smallestTextPx(display)));
  tooWide.forEach(({ display }, i) => {
    if (factors[i]! < 1) display.style.fontSize = `${(factors[i]! * 100).toFixed(1)}%`;
  });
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
