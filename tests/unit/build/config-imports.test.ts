// Vite's `configLoader: 'native'` (planned to become the default) loads vite.config.ts and everything it
// imports with Node's own loader, which needs every relative import to name a file: `./schema.ts`, not
// `./schema`, and `../math/index.ts`, not `../math`. Vite warns once per such import on every vite and
// vitest command (about 130 lines that buried the dev server's URL). This walks the import graph from the
// config with a small regex-based reader and fails on any relative specifier that does not name a file.
import { describe, expect, it } from 'vitest';
import { existsSync, readFileSync, statSync } from 'node:fs';
import { dirname, join, relative, resolve } from 'node:path';

const root = resolve(__dirname, '../../..');
const configs = ['vite.config.ts', 'vitest.config.ts', 'vitest.config.mts', 'vitest.config.js'].filter((f) => existsSync(join(root, f)));

/** Blanks out comments (keeping line breaks, so positions stay right) before specifiers are read. */
function stripComments(src: string): string {
  return src
    .replace(/\/\*[\s\S]*?\*\//g, (m) => m.replace(/[^\n]/g, ' '))
    .replace(/(^|[^:'"`\\])\/\/.*$/gm, '$1');
}

/** Every module specifier in `src`: static imports and re-exports (type-only too), side-effect imports, import(). */
function specifiers(src: string): string[] {
  const re =
    /(?:^|[;\s}])(?:import|export)\s*[^'"`;]*?\sfrom\s*(['"])([^'"]+)\1|(?:^|[;\s])import\s*(['"])([^'"]+)\3|import\(\s*(['"])([^'"]+)\5\s*\)/gm;
  return [...stripComments(src).matchAll(re)].map((m) => m[2] ?? m[4] ?? m[6]);
}

const CODE = /\.(?:m?ts|tsx|m?js)$/;

/** Walks relative imports from `entries`; returns the files reached and the specifiers that do not name a file. */
function walk(entries: string[]): { files: string[]; problems: string[] } {
  const seen = new Set<string>();
  const problems: string[] = [];
  const queue = entries.map((e) => join(root, e));
  while (queue.length > 0) {
    const file = queue.shift()!;
    if (seen.has(file)) continue;
    seen.add(file);
    if (!CODE.test(file)) continue;
    for (const spec of specifiers(readFileSync(file, 'utf8'))) {
      if (!spec.startsWith('.')) continue;
      const target = resolve(dirname(file), spec.replace(/\?.*$/, ''));
      const where = `${relative(root, file)}: "${spec}"`;
      if (existsSync(target) && statSync(target).isDirectory()) {
        problems.push(`${where} is a directory: import its index file (…/index.ts)`);
        const index = ['index.ts', 'index.js'].map((i) => join(target, i)).find((i) => existsSync(i));
        if (index) queue.push(index);
      } else if (existsSync(target)) {
        queue.push(target);
      } else {
        const guess = ['.ts', '.tsx', '.mts', '.js', '.mjs', '.json'].map((e) => target + e).find((t) => existsSync(t));
        problems.push(guess ? `${where} has no file extension: write "${spec}${guess.slice(target.length)}"` : `${where} names no file`);
        if (guess) queue.push(guess);
      }
    }
  }
  return { files: [...seen].map((f) => relative(root, f)), problems };
}

describe('imports reachable from the Vite config name files (no configLoader notices)', () => {
  it('the reader finds every kind of specifier and skips comments', () => {
    const src = [
      "import { a } from './a';",
      "import type { B } from '../b/index.ts';",
      'import {\n  c,\n  d,\n} from "./c";',
      "export * as e from './e';",
      "export { f } from './f.ts';",
      "import './side-effect.css';",
      "const g = await import('./g');",
      "// import { no } from './commented';",
      "/* import { no } from './blocked'; */",
      "const url = 'https://example.org/x'; import { h } from './h.ts';",
    ].join('\n');
    expect(specifiers(src)).toEqual(['./a', '../b/index.ts', './c', './e', './f.ts', './side-effect.css', './g', './h.ts']);
  });

  it('walks the build plugins into src/ and finds no import without an extension or of a directory', () => {
    expect(configs).toContain('vite.config.ts');
    const { files, problems } = walk(configs);
    // The walk is not vacuous: it reaches the exercise compiler and the modules it shares with the site.
    expect(files).toEqual(
      expect.arrayContaining([
        'build/exercises-plugin.ts',
        'build/exercises/compile.ts',
        'src/exercises/grading/index.ts',
        'src/notation/index.ts',
        'src/math/index.ts',
      ]),
    );
    expect(files.length).toBeGreaterThan(30);
    expect(problems).toEqual([]);
  });
});
