import fc from 'fast-check';
import { describe, expect, test } from 'vitest';
import { ExprError, LIMITS, read } from '../../../src/notation';

/** Every input must give a value with finite components, or an ExprError with a 1-based position inside (or just past) the input. */
function checkOne(text: string): number {
  const t0 = performance.now();
  let result;
  try {
    result = read(text, ['x', 'y', 'z'], { x: 0.7, y: -1.3, z: 2.1 });
  } catch (error) {
    throw new Error(`uncaught ${String(error)} for ${JSON.stringify(text)}`);
  }
  const ms = performance.now() - t0;
  if (result.ok) {
    const { x, y, z, w } = result.value;
    expect([x, y, z, w].every(Number.isFinite), JSON.stringify(text)).toBe(true);
  } else {
    expect(result.error).toBeInstanceOf(ExprError);
    expect(result.error.message.length).toBeGreaterThan(0);
    expect(result.error.message).not.toMatch(/TypeError|RangeError|ReferenceError|\[object|at Object\.|\bNaN\b(?! \))/);
    expect(result.error.position, JSON.stringify(text)).toBeGreaterThanOrEqual(1);
    expect(result.error.position, JSON.stringify(text)).toBeLessThanOrEqual(Math.max(text.length, LIMITS.maxLength) + 1);
  }
  return ms;
}

/** Milliseconds `fn` takes, the best of up to three runs (so a GC pause on a shared machine is not a failure). */
function bestTime(fn: () => void): number {
  let best = Infinity;
  for (let i = 0; i < 3 && best > 5; i++) {
    const t0 = performance.now();
    fn();
    best = Math.min(best, performance.now() - t0);
  }
  return best;
}

// Characters of the language (and its look-alikes) weighted so that random strings are often almost valid.
const PIECES = ['0', '1', '2', '7', '.', 'e', 'e-', '9', '+', '-', '*', '/', '^', '(', ')', '[', ']', ',', ' ', 'i', 'j', 'k', 'x', 'y', 'z', 'pi', 'sqrt(', 'sin(', 'cos(', 'atan2(', 'exp(', 'log(', 'conj(', 'inv(', 'normalize(', 'norm(', '°', 'deg', 'w:', 'x=', '−', '·', '√', '²', '1e308', '1e-320', '999', ':', '=', '$', '\\'];

describe('fuzzing the answer language', () => {
  test('10 000 random strings: no uncaught exception, always a value or a positioned error, fast', () => {
    let slowest = 0;
    let count = 0;
    fc.assert(
      fc.property(
        fc.oneof(
          fc.string({ maxLength: 60 }),
          fc.string({ unit: 'grapheme', maxLength: 40 }),
          fc.array(fc.constantFrom(...PIECES), { maxLength: 40 }).map((a) => a.join('')),
        ),
        (text) => {
          let ms = checkOne(text);
          // The machine is shared: a slow run is timed again, so only a slow input (not a GC pause) fails.
          for (let retry = 0; retry < 3 && ms > 20; retry++) ms = Math.min(ms, checkOne(text));
          slowest = Math.max(slowest, ms);
          count++;
        },
      ),
      { numRuns: 10_000, seed: 20261213 },
    );
    expect(count).toBe(10_000);
    expect(slowest).toBeLessThan(20);
  });

  test('near-valid expressions built from the grammar evaluate or fail with a position', () => {
    const { expr } = fc.letrec<{ expr: string }>((tie) => ({
      expr: fc.oneof(
        { depthSize: 'small', withCrossShrink: true },
        fc.constantFrom('1', '2.5', 'i', 'j', 'k', 'x', 'pi', '0', '45°'),
        fc.tuple(tie('expr'), fc.constantFrom('+', '-', '*', '/', '^', ' '), tie('expr')).map(([a, o, b]) => `${a}${o}${b}`),
        tie('expr').map((a) => `(${a})`),
        tie('expr').map((a) => `-${a}`),
        fc.tuple(fc.constantFrom('sqrt', 'sin', 'exp', 'log', 'conj', 'inv', 'normalize', 'acos'), tie('expr')).map(([f, a]) => `${f}(${a})`),
        fc.tuple(tie('expr'), tie('expr'), tie('expr')).map(([a, b, c]) => `(${a}, ${b}, ${c})`),
      ),
    }));
    fc.assert(fc.property(expr, (text) => void checkOne(text)), { numRuns: 3000, seed: 7 });
  });

  test('a 10 000-character input is refused at once with the length limit', () => {
    const r = read('1+'.repeat(5000));
    expect(bestTime(() => read('1+'.repeat(5000)))).toBeLessThan(20);
    expect(r.ok).toBe(false);
    if (!r.ok) expect(r.error.message).toBe('the answer is too long: 10000 characters (at most 500)');
  });

  test('deep nesting is refused with the depth limit, fast, for every nesting construct', () => {
    for (const text of ['('.repeat(200) + '1' + ')'.repeat(200), 'sin('.repeat(60) + '1' + ')'.repeat(60), '-'.repeat(400) + '1', '2^'.repeat(200) + '2']) {
      const r = read(text);
      expect(bestTime(() => read(text))).toBeLessThan(20);
      expect(r.ok).toBe(false);
      if (!r.ok) expect(r.error.message).toMatch(/^the answer is nested too deeply at character \d+ \(at most 40 levels\)$/);
    }
  });

  test('huge exponents give a clear message fast', () => {
    for (const [text, message] of [
      ['2^1e9', 'the exponent 1.000e+9 at character 3 is too large (at most 1000)'],
      ['j^100000', 'the exponent 100000 at character 3 is too large (at most 1000)'],
      ['9^999', 'the value at character 2 is too large (overflow)'],
      ['1e999999', 'the number 1e999999 at character 1 is too large'],
      ['(4j)^1000', 'the value at character 5 is too large (overflow)'],
    ]) {
      const r = read(text);
      expect(bestTime(() => read(text))).toBeLessThan(20);
      expect(r.ok, text).toBe(false);
      if (!r.ok) expect(r.error.message).toBe(message);
    }
  });
});
