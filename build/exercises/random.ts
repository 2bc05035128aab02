/**
 * Deterministic randomness for exercise variants: the same exercise id and seed always give the same
 * parameters, on every machine and in every build, so a student and an instructor who open
 * `#/exercise/left-turn?seed=7` see the same numbers.
 */

// The PRNG and the seed hash live in src/math (shared with the graders and the benchmark).
export { hashString, mulberry32 } from '../../src/math/index.ts';

/** A Fisher–Yates shuffle of 0..n-1 driven by `random`. */
export function shuffledIndices(n: number, random: () => number): number[] {
  const out = Array.from({ length: n }, (_, i) => i);
  for (let i = n - 1; i > 0; i--) {
    const j = Math.floor(random() * (i + 1));
    [out[i], out[j]] = [out[j], out[i]];
  }
  return out;
}
