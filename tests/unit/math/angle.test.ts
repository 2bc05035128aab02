import fc from 'fast-check';
import { expect, test } from 'vitest';
import { degToRad, radToDeg, wrapAngle } from '../../../src/math';
import { real, RUNS } from './arbitraries';

test('degrees and radians convert both ways', () => {
  expect(degToRad(180)).toBe(Math.PI);
  expect(radToDeg(Math.PI / 2)).toBe(90);
  fc.assert(fc.property(real(-1e4, 1e4), (d) => {
    expect(radToDeg(degToRad(d))).toBeCloseTo(d, 10);
  }), { numRuns: RUNS });
});

test('wrapAngle lands in (−π, π] and keeps the angle modulo 2π', () => {
  fc.assert(fc.property(real(-100, 100), (a) => {
    const w = wrapAngle(a);
    expect(w).toBeGreaterThan(-Math.PI);
    expect(w).toBeLessThanOrEqual(Math.PI);
    expect(Math.cos(w)).toBeCloseTo(Math.cos(a), 12);
    expect(Math.sin(w)).toBeCloseTo(Math.sin(a), 12);
  }), { numRuns: RUNS });
  expect(wrapAngle(-Math.PI)).toBe(Math.PI);
  expect(wrapAngle(Math.PI)).toBe(Math.PI);
});
