// @vitest-environment happy-dom
import { beforeEach, describe, expect, test } from 'vitest';
import { ALL_MATH_FONTS, MATH_FONT_URLS, preloadMathFonts } from '../../../src/app/math-fonts';

const preloads = () => [...document.head.querySelectorAll<HTMLLinkElement>('link[rel="preload"]')];

describe('preloadMathFonts', () => {
  beforeEach(() => document.head.replaceChildren());

  test('asks for each face as a CORS font preload of its woff2 file', () => {
    preloadMathFonts(ALL_MATH_FONTS);
    const links = preloads();
    expect(links.map((l) => l.href)).toEqual(ALL_MATH_FONTS.map((f) => new URL(MATH_FONT_URLS[f], document.baseURI).href));
    for (const link of links) {
      expect(link.as).toBe('font');
      expect(link.type).toBe('font/woff2');
      // Without crossorigin the browser would fetch the font again for the stylesheet.
      expect(link.getAttribute('crossorigin')).toBe('anonymous');
    }
    expect(MATH_FONT_URLS.main).toMatch(/KaTeX_Main-Regular.*\.woff2$/);
    expect(MATH_FONT_URLS['math-italic']).toMatch(/KaTeX_Math-Italic.*\.woff2$/);
  });

  test('asks once per face across routes, and for nothing when the page has no math', () => {
    preloadMathFonts(['main']);
    preloadMathFonts(['main', 'math-italic']);
    preloadMathFonts([]);
    preloadMathFonts(['math-italic', 'main']);
    expect(preloads()).toHaveLength(2);
    document.head.replaceChildren();
    preloadMathFonts([]);
    expect(preloads()).toHaveLength(0);
  });
});
