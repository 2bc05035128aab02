import fc from 'fast-check';
import { describe, expect, test } from 'vitest';
import { MIN_TEXT_PX, fitFactor } from '../../../src/lecture/fit-math';

describe('fitFactor', () => {
  test('a formula that fits keeps its size', () => {
    expect(fitFactor(300, 320, 14)).toBe(1);
    expect(fitFactor(320, 320, 14)).toBe(1);
  });

  test('a too-wide formula shrinks exactly to the box when its smallest text stays readable', () => {
    // 400 px into 320 px is 0.8; its 20 px smallest text becomes 16 px, above the floor.
    expect(fitFactor(400, 320, 20)).toBeCloseTo(0.8, 10);
  });

  test('it stops shrinking where the smallest text would fall under the floor', () => {
    // Fitting 600 px into 300 px would halve 14 px scripts to 7 px; it stops at 12/14.
    expect(fitFactor(600, 300, 14)).toBeCloseTo(MIN_TEXT_PX / 14, 10);
  });

  test('for any widths and sizes: never enlarges, never puts text under the floor unless it already was', () => {
    fc.assert(
      fc.property(fc.double({ min: 1, max: 5000, noNaN: true }), fc.double({ min: 1, max: 2000, noNaN: true }), fc.double({ min: 4, max: 60, noNaN: true }), (content, box, smallest) => {
        const f = fitFactor(content, box, smallest);
        expect(f).toBeLessThanOrEqual(1);
        expect(f).toBeGreaterThan(0);
        if (smallest >= MIN_TEXT_PX) expect(smallest * f).toBeGreaterThanOrEqual(MIN_TEXT_PX - 1e-9);
        // It fits whenever fitting keeps the text readable.
        if ((box / content) * smallest >= MIN_TEXT_PX) expect(content * f).toBeLessThanOrEqual(box + 1e-9);
      }),
    );
  });
});
