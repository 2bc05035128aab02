import { fmt } from './format.ts';

/**
 * Complex numbers a + b i, the "flashback" of slides 41–43: the algebra
 * follows from i² = −1, and multiplying by a unit complex number is a pure 2D
 * rotation (slide 43), the idea that quaternions extend to 3D.
 *
 * Value style: every method returns a new `Complex`.
 *
 * @module
 */

/** A complex number re + im·i (slide 41: real part, imaginary part). */
export class Complex {
  /** Real part (the x coordinate of the point, slide 43). */
  declare readonly re: number;
  /** Imaginary part (the y coordinate of the point, slide 43). */
  declare readonly im: number;

  /** re + im·i; both default to 0. */
  constructor(re = 0, im = 0) {
    this.re = re;
    this.im = im;
  }

  /** The imaginary unit i, with i² = −1 (slide 41). */
  static i(): Complex {
    return new Complex(0, 1);
  }

  /** The unit complex number of angle `angleRad` scaled to magnitude r: r·(cos θ + i sin θ) (slide 43). */
  static fromPolar(r: number, angleRad: number): Complex {
    return new Complex(r * Math.cos(angleRad), r * Math.sin(angleRad));
  }

  /** Sum (a + bi) + (c + di) = (a + c) + (b + d)i: vector sum (slides 42–43). */
  add(c: Complex): Complex {
    return new Complex(this.re + c.re, this.im + c.im);
  }

  /** Difference (a + bi) − (c + di). */
  sub(c: Complex): Complex {
    return new Complex(this.re - c.re, this.im - c.im);
  }

  /** This number times the real s. */
  scale(s: number): Complex {
    return new Complex(this.re * s, this.im * s);
  }

  /**
   * Product (a + bi)(c + di) = (ac − bd) + (ad + bc)i (slide 42): adds the
   * angles and multiplies the magnitudes (slide 43).
   */
  mul(c: Complex): Complex {
    return new Complex(this.re * c.re - this.im * c.im, this.re * c.im + this.im * c.re);
  }

  /** Conjugate a − bi: the mirror image across the real axis (slides 42–43). */
  conjugate(): Complex {
    return new Complex(this.re, -this.im);
  }

  /**
   * Inverse (a + bi)⁻¹ = (a − bi)/(a² + b²) (slide 42). `RangeError` for 0,
   * which has no inverse.
   */
  inverse(): Complex {
    const n = this.re * this.re + this.im * this.im;
    if (n === 0 || !Number.isFinite(n)) {
      // Scale first so that tiny or huge (but finite, non-zero) numbers still invert.
      const m = Math.max(Math.abs(this.re), Math.abs(this.im));
      if (m === 0) throw new RangeError('Complex.inverse: 0 has no inverse');
      if (!Number.isFinite(m)) throw new RangeError(`Complex.inverse: not finite (${this.re}, ${this.im})`);
      const a = this.re / m;
      const b = this.im / m;
      const n2 = a * a + b * b;
      const r = new Complex(a / n2 / m, -b / n2 / m);
      if (!(Math.abs(r.re) + Math.abs(r.im) < Infinity)) {
        throw new RangeError(`Complex.inverse: the inverse of a number this small (${this.re}, ${this.im}) is too large for a number`);
      }
      return r;
    }
    return new Complex(this.re / n, -this.im / n);
  }

  /** Magnitude |a + bi| = √(a² + b²) (slide 42, "magnitude"). */
  abs(): number {
    return Math.hypot(this.re, this.im);
  }

  /** Squared magnitude a² + b² (the denominator of the inverse, slide 42). */
  absSquared(): number {
    return this.re * this.re + this.im * this.im;
  }

  /** Angle with the real axis in radians, in (−π, π] (slide 43); 0 for 0. */
  arg(): number {
    return Math.atan2(this.im, this.re);
  }

  /** True when both parts differ from c's by at most eps. */
  equals(c: Complex, eps = 1e-12): boolean {
    return Math.abs(this.re - c.re) <= eps && Math.abs(this.im - c.im) <= eps;
  }

  /** Algebraic notation as on slide 41, e.g. `0.7071 + 0.7071 i`, `-i`, `1`, `0`; up to `digits` decimals. */
  toString(digits = 4): string {
    const re = fmt(this.re, digits);
    const im = fmt(this.im, digits);
    const imTerm = im === '1' ? 'i' : im === '-1' ? '-i' : `${im} i`;
    if (im === '0') return re;
    if (re === '0') return imTerm;
    return im.startsWith('-') ? `${re} - ${imTerm.slice(1)}` : `${re} + ${imTerm}`;
  }

  /** `[re, im]`. */
  toArray(): [number, number] {
    return [this.re, this.im];
  }
}
