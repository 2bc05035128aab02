/**
 * Vite plugin for the lecture: turns the slide content files `src/lecture/slides/<n>.md` into modules.
 * `virtual:slides-index` lists every slide (number, title, added) without its content.
 */
import { readdirSync, readFileSync } from 'node:fs';
import { join, resolve } from 'node:path';
import type { Plugin } from 'vite';

const SLIDES_DIR = resolve(__dirname, '../src/lecture/slides');
const INDEX_ID = 'virtual:slides-index';

/** Reads the number, title and `added` flag of every slide file, in deck order. */
export function readSlideIndex(dir = SLIDES_DIR): { n: number; title: string; added: boolean }[] {
  return readdirSync(dir)
    .filter((f) => /^\d+\.md$/.test(f))
    .map((f) => {
      const text = readFileSync(join(dir, f), 'utf8');
      const title = /^title:\s*(.+)$/m.exec(text)?.[1]?.trim() ?? /^#+\s+(.+)$/m.exec(text)?.[1]?.trim() ?? `Slide ${f}`;
      const added = /^added:\s*true\s*$/m.test(text);
      return { n: Number.parseInt(f, 10), title, added };
    })
    .sort((a, b) => a.n - b.n);
}

export function lecturePlugin(): Plugin {
  return {
    name: 'rotations-lecture',
    resolveId(id) {
      return id === INDEX_ID ? '\0' + INDEX_ID : undefined;
    },
    load(id) {
      if (id !== '\0' + INDEX_ID) return undefined;
      this.addWatchFile(SLIDES_DIR);
      return `export default ${JSON.stringify(readSlideIndex())};`;
    },
  };
}
