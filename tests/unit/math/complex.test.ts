import fc from 'fast-check';
import { describe, expect, test } from 'vitest';
import { Complex } from '../../../src/math';
import { real, RUNS } from './arbitraries';

const opts = { numRuns: RUNS };
const cplx = fc.tuple(real(-10, 10), real(-10, 10)).map(([a, b]) => new Complex(a, b));
const close = (a: Complex, b: Complex, eps: number): boolean => Math.abs(a.re - b.re) <= eps && Math.abs(a.im - b.im) <= eps;

describe('Complex (slides 41–43)', () => {
  test('i² = −1 (slide 41)', () => {
    expect(Complex.i().mul(Complex.i()).equals(new Complex(-1, 0), 0)).toBe(true);
  });

  test('sum, product and inverse follow slide 42', () => {
    const a = new Complex(1, 2), b = new Complex(3, -1);
    expect(a.add(b).equals(new Complex(4, 1), 0)).toBe(true);
    expect(a.sub(b).equals(new Complex(-2, 3), 0)).toBe(true);
    expect(a.mul(b).equals(new Complex(1 * 3 - 2 * -1, 1 * -1 + 2 * 3), 0)).toBe(true);
    expect(a.inverse().equals(new Complex(1 / 5, -2 / 5), 1e-16)).toBe(true);
    expect(a.conjugate().equals(new Complex(1, -2), 0)).toBe(true);
    expect(a.scale(2).equals(new Complex(2, 4), 0)).toBe(true);
    expect(new Complex(3, 4).abs()).toBe(5);
    expect(new Complex(3, 4).absSquared()).toBe(25);
  });

  test('a product adds the angles and multiplies the magnitudes (slide 43)', () => {
    fc.assert(fc.property(real(0.1, 3), real(-1.5, 1.5), real(0.1, 3), real(-1.5, 1.5), (r1, t1, r2, t2) => {
      const p = Complex.fromPolar(r1, t1).mul(Complex.fromPolar(r2, t2));
      expect(p.abs()).toBeCloseTo(r1 * r2, 13);
      expect(p.arg()).toBeCloseTo(t1 + t2, 13);
    }), opts);
  });

  test('multiplying by a unit complex number is a pure 2D rotation (slide 43)', () => {
    fc.assert(fc.property(cplx, real(-Math.PI, Math.PI), (v, t) => {
      const r = Complex.fromPolar(1, t).mul(v);
      expect(r.abs()).toBeCloseTo(v.abs(), 13);
      // As a matrix [[cos −sin], [sin cos]] applied to (re, im).
      expect(close(r, new Complex(Math.cos(t) * v.re - Math.sin(t) * v.im, Math.sin(t) * v.re + Math.cos(t) * v.im), 1e-13)).toBe(true);
    }), opts);
  });

  test('z · z⁻¹ = 1; the conjugate mirrors across the real axis', () => {
    fc.assert(fc.property(cplx, (z) => {
      if (z.abs() < 1e-6) return;
      expect(close(z.mul(z.inverse()), new Complex(1, 0), 1e-14)).toBe(true);
      const c = z.conjugate();
      expect(c.re).toBe(z.re);
      expect(c.im).toBe(-z.im);
      if (Math.abs(z.arg()) < Math.PI) expect(c.arg()).toBeCloseTo(-z.arg(), 14);
    }), opts);
    expect(() => new Complex(0, 0).inverse()).toThrow(/0 has no inverse/);
    expect(close(new Complex(1e-200, 1e-200).inverse(), new Complex(0.5e200, -0.5e200), 1e186)).toBe(true);
  });

  test('toString writes the slides’ a + b i', () => {
    expect(new Complex(0.70710678, 0.70710678).toString()).toBe('0.7071 + 0.7071 i');
    expect(new Complex(1, -2).toString()).toBe('1 - 2 i');
    expect(new Complex(0, -1).toString()).toBe('-i');
    expect(new Complex(0, 1).toString()).toBe('i');
    expect(new Complex(-3, 0).toString()).toBe('-3');
    expect(new Complex(0, 0).toString()).toBe('0');
    expect(new Complex(2, 1).toString()).toBe('2 + i');
    expect(new Complex(1, 2).toArray()).toEqual([1, 2]);
  });
});
