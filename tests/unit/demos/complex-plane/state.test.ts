import { describe, expect, test } from 'vitest';
import fc from 'fast-check';
import { Complex } from '../../../../src/math';
import {
  clampZ,
  defaultComplexState,
  multiplier,
  parseComplexState,
  productFacts,
  stepsForFullTurn,
  walk,
  wrapDeg,
} from '../../../../src/demos/complex-plane/state';
import { formatComplex } from '../../../../src/notation/print';

const part = fc.double({ min: -2, max: 2, noNaN: true });
const z = fc.tuple(part, part).filter(([a, b]) => Math.hypot(a, b) > 1e-3).map(([a, b]) => new Complex(a, b));
const angle = fc.integer({ min: -180, max: 180 });
const magnitude = fc.double({ min: 0.5, max: 1.5, noNaN: true });

describe('slide 43: the product adds angles and multiplies magnitudes', () => {
  test('angles add (mod 360°) and magnitudes multiply, for every z and c', () => {
    fc.assert(
      fc.property(z, angle, magnitude, (zz, angleDeg, mag) => {
        const f = productFacts({ z: zz, angleDeg, magnitude: mag, conjugate: false });
        expect(wrapDeg(f.argProductDeg - f.argSumDeg)).toBeCloseTo(0, 9);
        expect(f.product.abs()).toBeCloseTo(f.magnitudeProduct, 12);
      }),
    );
  });
  test('1 + 0.5i times c at 45°, |c| = 1: the angle goes from 26.57° to 71.57°, the length stays', () => {
    const f = productFacts(defaultComplexState());
    expect(f.argZDeg).toBeCloseTo(26.565, 3);
    expect(f.argSumDeg).toBeCloseTo(71.565, 3);
    expect(f.argProductDeg).toBeCloseTo(71.565, 3);
    expect(f.product.abs()).toBeCloseTo(Math.hypot(1, 0.5), 14);
    expect(f.pureRotation).toBe(true);
  });
  test('the angle sum wraps: 170° + 20° = −170°', () => {
    const f = productFacts({ z: Complex.fromPolar(1, (170 * Math.PI) / 180), angleDeg: 20, magnitude: 1, conjugate: false });
    expect(f.argSumDeg).toBeCloseTo(-170, 9);
    expect(f.argProductDeg).toBeCloseTo(-170, 9);
  });
  test('|c| = 1 is a pure rotation; any other magnitude is not', () => {
    expect(productFacts({ ...defaultComplexState(), magnitude: 1 }).pureRotation).toBe(true);
    expect(productFacts({ ...defaultComplexState(), magnitude: 1.05 }).pureRotation).toBe(false);
  });
  test('multiplying by i turns by 90°: (1 + 0.5i)·i = −0.5 + i', () => {
    const f = productFacts({ z: new Complex(1, 0.5), angleDeg: 90, magnitude: 1, conjugate: false });
    expect(f.product.re).toBeCloseTo(-0.5, 15);
    expect(f.product.im).toBeCloseTo(1, 15);
  });
  test('the conjugate mirrors across the real axis: same real part, same magnitude, negated angle', () => {
    fc.assert(
      fc.property(z, (zz) => {
        const c = zz.conjugate();
        expect(c.re).toBe(zz.re);
        expect(c.im).toBe(-zz.im);
        expect(c.abs()).toBeCloseTo(zz.abs(), 15);
      }),
    );
  });
});

describe('the repeat walk', () => {
  test('with |c| = 1 every point of the walk stays on the circle of z, each turned by arg c more', () => {
    const c = multiplier({ angleDeg: 30, magnitude: 1 });
    const points = walk(new Complex(1, 0.5), c, stepsForFullTurn(c));
    expect(points).toHaveLength(13);
    for (const p of points) expect(p.abs()).toBeCloseTo(Math.hypot(1, 0.5), 12);
    expect(points[12]!.re).toBeCloseTo(1, 12); // 12 × 30° = a full turn: back at z
    expect(points[12]!.im).toBeCloseTo(0.5, 12);
  });
  test('steps for a full turn: 360/|θ| rounded up, at most 36', () => {
    expect(stepsForFullTurn(multiplier({ angleDeg: 45, magnitude: 1 }))).toBe(8);
    expect(stepsForFullTurn(multiplier({ angleDeg: -100, magnitude: 1 }))).toBe(4);
    expect(stepsForFullTurn(multiplier({ angleDeg: 1, magnitude: 1 }))).toBe(36);
    expect(stepsForFullTurn(multiplier({ angleDeg: 0, magnitude: 1 }))).toBe(1);
  });
  test('with |c| > 1 the walk spirals outwards by |c| per step', () => {
    const points = walk(new Complex(1, 0), multiplier({ angleDeg: 20, magnitude: 1.2 }), 3);
    expect(points[3]!.abs()).toBeCloseTo(1.2 ** 3, 12);
  });
});

describe('state and text', () => {
  test('reads z, angle, mag and conj from a link', () => {
    const { state, problems } = parseComplexState({ z: '0.5,-1', angle: '200', mag: '1.25', conj: '1' });
    expect(problems).toEqual([]);
    expect(state.z).toEqual(new Complex(0.5, -1));
    expect(state.angleDeg).toBe(-160);
    expect(state.magnitude).toBe(1.25);
    expect(state.conjugate).toBe(true);
  });
  test('ignores what it cannot read and clamps what is out of range, saying so', () => {
    const { state, problems } = parseComplexState({ z: '1', angle: 'abc', mag: '9' });
    expect(state.z).toEqual(defaultComplexState().z);
    expect(state.magnitude).toBe(1.5);
    expect(problems).toHaveLength(3);
    expect(clampZ(new Complex(5, -5))).toEqual(new Complex(2, -2));
  });
  test('complex numbers print as a + bi with a true minus sign', () => {
    expect(formatComplex(new Complex(0.7071, -0.7071), { digits: 3, fixed: true })).toBe('0.707 − 0.707i');
    expect(formatComplex(new Complex(-1, 0), { digits: 3, fixed: true })).toBe('−1.000 + 0.000i');
  });
});
