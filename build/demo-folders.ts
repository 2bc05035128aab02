/**
 * The demo names for Node tooling (the slide compiler, the exercise checks, the end-to-end tests):
 * the folders of src/demos that hold a meta.ts, the same rule as `import.meta.glob` in
 * src/demos/names.ts uses in the browser.
 */
import { existsSync, readdirSync, readFileSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';

const ROOT = join(dirname(fileURLToPath(import.meta.url)), '..');
const DEMOS_DIR = join(ROOT, 'src', 'demos');
const SLIDES_DIR = join(ROOT, 'src', 'lecture', 'slides');

/** The names of the demos (folder names, sorted). */
export function demoFolderNames(): string[] {
  return readdirSync(DEMOS_DIR, { withFileTypes: true })
    .filter((entry) => entry.isDirectory() && existsSync(join(DEMOS_DIR, entry.name, 'meta.ts')))
    .map((entry) => entry.name)
    .sort((a, b) => a.localeCompare(b));
}

/** The slides (numbers, ascending) whose Markdown places `<rotation-demo name="<name>">`. */
export function slidesWithDemo(name: string): number[] {
  return readdirSync(SLIDES_DIR)
    .filter((file) => /^\d+\.md$/.test(file))
    .filter((file) => readFileSync(join(SLIDES_DIR, file), 'utf8').includes(`<rotation-demo name="${name}"`))
    .map((file) => Number(file.replace('.md', '')))
    .sort((a, b) => a - b);
}
