/**
 * Reads the seed lecture (text extracted from the original deck) into slides: each slide's text ends
 * with a line holding only its number. Shared by the lecture tests.
 */
import { existsSync, readFileSync } from 'node:fs';
import { resolve } from 'node:path';

/** The repository root (tests/unit/lecture → ../../..). */
export const REPO_ROOT = resolve(__dirname, '../../..');

/** Where the seed lives: the shared folder next to the repository (as in CI: ../shared). */
export const SEED_PATH = resolve(REPO_ROOT, '../shared/seed/lecture-rotations-slides-40-74.md');

/** One slide of the seed: its number, its first heading (undefined for a picture-only slide) and text. */
export interface SeedSlide {
  readonly n: number;
  readonly title: string | undefined;
  readonly text: string;
}

/** Splits the seed text into slides at the lines that hold only a slide number. */
export function parseSeed(text: string): SeedSlide[] {
  const slides: SeedSlide[] = [];
  let chunk: string[] = [];
  for (const line of text.split('\n')) {
    const number = /^\s*(\d{2,3})\s*$/.exec(line);
    if (number) {
      const body = chunk.join('\n');
      const title = /^#{1,6}\s+(.+?)\s*$/m.exec(body)?.[1];
      slides.push({ n: Number(number[1]), title, text: body });
      chunk = [];
    } else chunk.push(line);
  }
  return slides;
}

/** The seed's slides, or undefined when the shared folder is not there. */
export function readSeed(): SeedSlide[] | undefined {
  return existsSync(SEED_PATH) ? parseSeed(readFileSync(SEED_PATH, 'utf8')) : undefined;
}

/** The slide numbers the seed has (fixed by the deck; used when the seed file itself is absent). */
export const SEED_NUMBERS = [40, 41, 42, 43, 47, 48, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 62, 63, 66, 67, 68, 69, 70, 71, 72, 73, 74];
