import { readFileSync, readdirSync } from 'node:fs';
import { join } from 'node:path';
import { describe, expect, test } from 'vitest';
import { AXIS_COLOR, METHOD_COLOR } from '../../../src/ui/palette';

const ROOT = join(__dirname, '../../..');
const TOKENS = readFileSync(join(ROOT, 'src/ui/tokens.css'), 'utf8');

/** The custom properties of the first (light) `:root` block of tokens.css. */
function lightTokens(): Map<string, string> {
  const block = /:root\s*\{([\s\S]*?)\n\}/.exec(TOKENS)?.[1] ?? '';
  return new Map([...block.matchAll(/(--[\w-]+):\s*([^;]+);/g)].map((m) => [m[1]!, m[2]!.trim()]));
}

describe('design tokens', () => {
  test('the three.js palette has the same axis and method colours as the CSS tokens', () => {
    const tokens = lightTokens();
    for (const [axis, c] of Object.entries(AXIS_COLOR)) {
      expect(tokens.get(`--${axis}`)).toBe(c.css);
      expect(c.hex).toBe(parseInt(c.css.slice(1), 16));
    }
    for (const [method, c] of Object.entries(METHOD_COLOR)) expect(tokens.get(`--${method}`)).toBe(c.css);
  });

  test('the dark theme redefines every colour token of the light theme', () => {
    const light = [...lightTokens().entries()].filter(([, v]) => /^#|^rgb/.test(v)).map(([k]) => k);
    const dark = /prefers-color-scheme: dark\)\s*\{\s*:root\s*\{([\s\S]*?)\}/.exec(TOKENS)?.[1] ?? '';
    const missing = light.filter((k) => !new RegExp(`${k}:`).test(dark) && !['--shadow-card'].includes(k));
    expect(missing).toEqual([]);
  });

  // px sizes are left out: in an SVG they are user units, scaled with the drawing (the phone e2e test measures those).
  test('no component stylesheet sets a font size under the 12 px floor in rem', () => {
    const cssFiles = (dir: string): string[] =>
      readdirSync(dir, { withFileTypes: true }).flatMap((e) => (e.isDirectory() ? cssFiles(join(dir, e.name)) : e.name.endsWith('.css') ? [join(dir, e.name)] : []));
    const tooSmall: string[] = [];
    for (const file of cssFiles(join(ROOT, 'src'))) {
      const screen = readFileSync(file, 'utf8').replace(/@media print\s*\{[\s\S]*?\n\}/g, '');
      for (const m of screen.matchAll(/font-size:\s*([\d.]+)(rem)/g)) {
        const px = Number(m[1]) * 16;
        if (px < 12) tooSmall.push(`${file.slice(ROOT.length)}: ${m[0]}`);
      }
    }
    expect(tooSmall).toEqual([]);
  });

  // Each size of text is one more font the browser looks up (on Linux a round trip to the browser
  // process, 1-4 ms each, in the layout that first shows it); ad hoc sizes (0.78rem, 0.88rem, ...) had
  // put 39 faces on the playground's page, and some under the 13 px floor. Slides are left out: their
  // text is set in em of the slide's own scaled font (lecture.css).
  test('component stylesheets take font sizes from the type scale only', () => {
    const cssFiles = (dir: string): string[] =>
      readdirSync(dir, { withFileTypes: true }).flatMap((e) => (e.isDirectory() ? cssFiles(join(dir, e.name)) : e.name.endsWith('.css') ? [join(dir, e.name)] : []));
    const allowed = new Set([
      'font-size: 100%', // the root: the reader's own default size
      'font-size: max(12px, 1em)', // KaTeX's script glyphs, relative to their formula
      'font-size: max(var(--text-xs), 0.92em)', // code in running text (slides scale it), relative to that text
      'font-size: calc(12.5px / var(--plot-unit, 1))', // SVG user units, scaled with the drawing
    ]);
    const adHoc: string[] = [];
    for (const dir of ['src/demos', 'src/scene', 'src/exercises', 'src/ui']) {
      for (const file of cssFiles(join(ROOT, dir))) {
        const screen = readFileSync(file, 'utf8').replace(/@media print\s*\{[\s\S]*?\n\}/g, '');
        for (const m of screen.matchAll(/font-size:\s*([^;]+)/g)) {
          const value = m[1]!.trim();
          if (!/^var\(--text-(xs|sm|md|lg|xl|2xl|3xl)\)$/.test(value) && !allowed.has(`font-size: ${value}`)) adHoc.push(`${file.slice(ROOT.length)}: ${m[0]}`);
        }
      }
    }
    expect(adHoc).toEqual([]);
  });
});
