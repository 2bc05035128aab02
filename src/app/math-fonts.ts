/**
 * Asks for the KaTeX fonts a page's math will use as soon as its route is known. Found only by the
 * page's first layout, they came after it: the slide was laid out with fallback fonts (on Linux each
 * a font lookup through the browser process), then laid out again and its formulas re-fitted when
 * they arrived. Measured at a phone's size in headless Chromium, #/slide/47's layouts took 130 ms
 * before and 80 ms with the fonts asked for first (median of 5 first visits).
 */
import type { SlideInfo } from 'virtual:slides-index';
// The same files that KaTeX's stylesheet names (Vite emits each asset once), so nothing is fetched twice.
import main from 'katex/dist/fonts/KaTeX_Main-Regular.woff2?url';
import mathItalic from 'katex/dist/fonts/KaTeX_Math-Italic.woff2?url';

/** One of the two KaTeX faces nearly every formula needs. */
export type MathFont = SlideInfo['mathFonts'][number];

/** The built file of each face. */
export const MATH_FONT_URLS: Readonly<Record<MathFont, string>> = { main, 'math-italic': mathItalic };

/** Every face: what an exercise page uses (its statement and feedback are formulas). */
export const ALL_MATH_FONTS: readonly MathFont[] = ['main', 'math-italic'];

/**
 * Puts a `<link rel="preload" as="font">` into the document's head for each of `fonts` not asked for
 * yet. A font is fetched in CORS mode, so the preload is too (`crossorigin`), or the browser would
 * fetch the file a second time for the stylesheet.
 */
export function preloadMathFonts(fonts: readonly MathFont[], doc: Document = document): void {
  for (const font of fonts) {
    const href = new URL(MATH_FONT_URLS[font], doc.baseURI).href;
    const asked = [...doc.head.querySelectorAll<HTMLLinkElement>('link[rel="preload"][as="font"]')].some((link) => link.href === href);
    if (asked) continue;
    const link = doc.createElement('link');
    link.rel = 'preload';
    link.as = 'font';
    link.type = 'font/woff2';
    link.crossOrigin = 'anonymous';
    link.href = href;
    doc.head.append(link);
  }
}
