/**
 * Deterministic randomness: the same seed gives the same sequence on every machine and in every
 * build. Used for reproducible random rotations (`Quaternion.random(mulberry32(seed))`), exercise
 * variants and the sample points of symbolic answers, and the benchmark's inputs.
 */

/** Mulberry32: a small, fast, well-mixed 32-bit PRNG; returns a function giving floats in [0, 1). */
export function mulberry32(seed: number): () => number {
  let a = seed >>> 0;
  return () => {
    a = (a + 0x6d2b79f5) >>> 0;
    let t = a;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

/** FNV-1a 32-bit hash of a string, to derive a seed from a name (stable across platforms; not cryptographic). */
export function hashString(text: string): number {
  let h = 0x811c9dc5;
  for (let i = 0; i < text.length; i++) {
    h ^= text.charCodeAt(i);
    h = Math.imul(h, 0x01000193);
  }
  return h >>> 0;
}
