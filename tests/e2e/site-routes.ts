/** The site's routes as the source files define them (slides and exercises), for tests that walk them all. */
import { readdirSync } from 'node:fs';
import { basename, dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import type { DemoMeta } from '../../src/demos/meta-types';

const ROOT = join(dirname(fileURLToPath(import.meta.url)), '../..');

/** Slide numbers, from src/lecture/slides/<n>.md, in order. */
export function slideNumbers(): number[] {
  return readdirSync(join(ROOT, 'src/lecture/slides'))
    .filter((f) => /^\d+\.md$/.test(f))
    .map((f) => Number(f.slice(0, -3)))
    .sort((a, b) => a - b);
}

/** Exercise ids (a file exercises/<topic>/<id>.md is the route #/exercise/<id>), sorted. */
export function exerciseIds(): string[] {
  return readdirSync(join(ROOT, 'exercises'), { recursive: true, encoding: 'utf8' })
    .filter((f) => f.endsWith('.md') && basename(f) !== 'README.md')
    .map((f) => basename(f, '.md'))
    .sort();
}

/** A demo's metadata, from its src/demos/<name>/meta.ts (the demo's own file, not a copy). */
export async function demoMetaOf(name: string): Promise<DemoMeta> {
  return ((await import(`../../src/demos/${name}/meta.ts`)) as { meta: DemoMeta }).meta;
}
