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
});
