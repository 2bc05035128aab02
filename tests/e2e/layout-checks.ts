/**
 * Layout checks that run in the page: horizontal overflow of the page, visible text below a size, and
 * popups outside the viewport. Each returns a list of readable problems (empty when all is well), so a
 * failing test says what and where.
 */
import type { Page } from '@playwright/test';

/** The smallest text allowed anywhere on the site, in CSS px (KaTeX and SVG charts included). */
export const MIN_TEXT_PX = 12;

/** Problems if the page itself scrolls sideways (content inside its own scroll box does not count). */
export async function pageOverflow(page: Page): Promise<string[]> {
  return page.evaluate(() => {
    const width = document.documentElement.clientWidth;
    const scroll = Math.max(document.documentElement.scrollWidth, document.body.scrollWidth);
    if (scroll <= width + 1) return [];
    // Name the widest culprits: elements whose right edge passes the viewport and that are not clipped by a scroller.
    const culprits: string[] = [];
    for (const el of document.body.querySelectorAll<HTMLElement>('*')) {
      const r = el.getBoundingClientRect();
      if (r.right <= width + 1 || r.width === 0) continue;
      let clipped = false;
      for (let p = el.parentElement; p && p !== document.body; p = p.parentElement) {
        const o = getComputedStyle(p).overflowX;
        if (o !== 'visible') {
          clipped = true;
          break;
        }
      }
      if (!clipped) culprits.push(`${el.tagName.toLowerCase()}${el.className && typeof el.className === 'string' ? '.' + el.className.split(' ')[0] : ''} right=${Math.round(r.right)}`);
      if (culprits.length >= 5) break;
    }
    return [`page is ${scroll}px wide in a ${width}px viewport: ${culprits.join(', ')}`];
  });
}

/**
 * Visible text smaller than `minPx`: every text node with letters whose box is on screen and not
 * clipped away (screen-reader-only text is 1×1 px). SVG text is measured as drawn (font size times the
 * SVG's scale on screen).
 */
export async function smallText(page: Page, minPx = MIN_TEXT_PX): Promise<string[]> {
  return page.evaluate((min) => {
    const found: string[] = [];
    const walker = document.createTreeWalker(document.body, NodeFilter.SHOW_TEXT);
    const range = document.createRange();
    for (let node = walker.nextNode(); node; node = walker.nextNode()) {
      const text = node.textContent ?? '';
      if (!/[^\s\u200b\u2060]/.test(text)) continue;
      const el = node.parentElement;
      if (!el || !el.checkVisibility({ opacityProperty: true, visibilityProperty: true })) continue;
      // Screen-reader-only copies (KaTeX's MathML, visually hidden spans) are clipped to nothing.
      if (el.closest('.katex-mathml, .visually-hidden')) continue;
      range.selectNodeContents(node);
      const rect = range.getBoundingClientRect();
      if (rect.width < 2 || rect.height < 2) continue;
      let size = parseFloat(getComputedStyle(el).fontSize);
      const drawn: Element = el;
      if (drawn instanceof SVGGraphicsElement) {
        const m = drawn.getScreenCTM();
        if (m) size *= Math.sqrt(Math.abs(m.a * m.d - m.b * m.c));
      }
      if (size < min - 0.05) found.push(`"${text.trim().slice(0, 30)}" at ${size.toFixed(1)}px in <${el.tagName.toLowerCase()} class="${el.getAttribute('class') ?? ''}">`);
    }
    // One line per distinct problem is enough to act on.
    return [...new Set(found)].slice(0, 12);
  }, minPx);
}

/** Problems if any box matched by `selector` (visible) reaches outside the viewport. */
export async function outsideViewport(page: Page, selector: string): Promise<string[]> {
  return page.evaluate((sel) => {
    const w = document.documentElement.clientWidth;
    const problems: string[] = [];
    for (const el of document.querySelectorAll<HTMLElement>(sel)) {
      if (!el.checkVisibility()) continue;
      const r = el.getBoundingClientRect();
      if (r.left < -0.5 || r.right > w + 0.5) problems.push(`${sel} spans x ${Math.round(r.left)}…${Math.round(r.right)} in a ${w}px viewport`);
      // Its items must not be cut either (long demo titles wrap inside the menu instead).
      for (const item of el.querySelectorAll<HTMLElement>('a, button')) {
        if (item.scrollWidth > item.clientWidth + 1) problems.push(`"${item.textContent?.trim()}" is cut in ${sel}`);
      }
    }
    return problems;
  }, selector);
}

/**
 * Problems if a chart's text (ticks, axis labels, notes) reaches past the sides of its SVG. The SVG
 * draws outside its box (overflow: visible; a note above the top is by design), but a chart is as wide
 * as a phone's panel: past its sides the text runs into the screen's edge ("720°", a tick label
 * centred on the last gridline, was cut there).
 */
export async function clippedChartText(page: Page): Promise<string[]> {
  return page.evaluate(() => {
    const problems: string[] = [];
    for (const chart of document.querySelectorAll<SVGSVGElement>('svg.plot-svg')) {
      if (!chart.checkVisibility()) continue;
      const box = chart.getBoundingClientRect();
      for (const text of chart.querySelectorAll('text')) {
        const r = text.getBoundingClientRect();
        if (r.width === 0) continue;
        if (r.left < box.left - 0.5 || r.right > box.right + 0.5) {
          problems.push(`"${text.textContent}" spans x ${Math.round(r.left - box.left)}…${Math.round(r.right - box.left)} of a ${Math.round(box.width)}px chart "${chart.getAttribute('aria-label')}"`);
        }
      }
    }
    return problems;
  });
}

/** A rectangle on the screen with the text it holds (a 3D label as the stage placed it, a caption, a chip). */
export interface TextBox {
  text: string;
  x: number;
  y: number;
  w: number;
  h: number;
}

/** Each pair of `boxes` that overlaps by more than 1 px both ways, as `"a" overlaps "b"`. */
export function overlappingPairs(boxes: readonly TextBox[]): string[] {
  const apart = (a: TextBox, b: TextBox) => a.x + a.w <= b.x + 1 || b.x + b.w <= a.x + 1 || a.y + a.h <= b.y + 1 || b.y + b.h <= a.y + 1;
  const hits: string[] = [];
  for (let i = 0; i < boxes.length; i++) for (let j = 0; j < i; j++) if (!apart(boxes[i]!, boxes[j]!)) hits.push(`"${boxes[i]!.text}" overlaps "${boxes[j]!.text}"`);
  return hits;
}

/** A layout shift the page recorded: its score and the class names of the elements that moved. */
export interface Shift {
  value: number;
  sources: string[];
}

/**
 * Records the page's layout shifts without recent input on `window.__shifts` (run in the page); with
 * `buffered`, from the page's load on (an init script), else from now (the page open before is not counted).
 */
export function recordShifts(buffered: boolean): void {
  const shifts: Shift[] = [];
  (window as unknown as { __shifts: Shift[] }).__shifts = shifts;
  new PerformanceObserver((list) => {
    for (const entry of list.getEntries() as unknown as { value: number; hadRecentInput: boolean; sources: { node: Node | null }[] }[]) {
      if (!entry.hadRecentInput) shifts.push({ value: entry.value, sources: entry.sources.map((s) => (s.node instanceof Element ? s.node.className : String(s.node?.nodeName))) });
    }
  }).observe({ type: 'layout-shift', buffered });
}

/** The shifts `recordShifts` has recorded in `page` so far. */
export function recordedShifts(page: Page): Promise<Shift[]> {
  return page.evaluate(() => (window as unknown as { __shifts: Shift[] }).__shifts);
}
