import { describe, fmt } from './format.ts';

/**
 * 3D vectors for the rotations lecture.
 *
 * Conventions (DESIGN.md): right-handed coordinates, +Y is up. A point or a
 * direction is the imaginary part of a pure quaternion (slide 53).
 *
 * Value style: every method returns a new `Vec3` and never changes `this`.
 * The static `*Into(out, ...)` twins write into `out` for hot loops
 * (the gl-matrix pattern) and return `out`.
 *
 * @module
 */

/** Anything with numeric `x, y, z`: every API that only reads a vector accepts this. */
export interface Vec3Like {
  readonly x: number;
  readonly y: number;
  readonly z: number;
}

/** Below this squared length, `x*x + y*y + z*z` may have underflowed; above it, it may overflow. */
const TINY_SQ = 1e-290;
const HUGE_SQ = 1e290;

/**
 * An exact power of two f such that the squares of (f·x, f·y, f·z, f·w)
 * neither underflow nor overflow: 1 when they already do not (the fast path),
 * also 1 for zero or non-finite input (callers report those). Scaling by f
 * keeps every bit, so directions computed after it are accurate even for
 * subnormal or huge components.
 */
export function rangeFactor(x: number, y: number, z: number, w = 0): number {
  const s = x * x + y * y + z * z + w * w;
  if (s > TINY_SQ && s < HUGE_SQ) return 1;
  const m = Math.max(Math.abs(x), Math.abs(y), Math.abs(z), Math.abs(w));
  if (m === 0 || !(m < Infinity)) return 1;
  return m < 1 ? 2 ** 600 : 2 ** -600;
}

/**
 * Euclidean length of (x, y, z): `Math.sqrt` on the fast path, `Math.hypot`
 * only when the squares could underflow or overflow, so tiny and huge vectors
 * keep full precision.
 */
export function length3(x: number, y: number, z: number): number {
  const s = x * x + y * y + z * z;
  if (s > TINY_SQ && s < HUGE_SQ) return Math.sqrt(s);
  return Math.hypot(x, y, z);
}

/** A 3D vector (x, y, z); units are whatever the caller's coordinates are. */
export class Vec3 implements Vec3Like {
  /** x component (right). */
  declare x: number;
  /** y component (up, DESIGN.md). */
  declare y: number;
  /** z component (towards the viewer in the default three.js camera). */
  declare z: number;

  /** A vector from its components; all default to 0. */
  constructor(x = 0, y = 0, z = 0) {
    this.x = x;
    this.y = y;
    this.z = z;
  }

  /** The zero vector (0, 0, 0). */
  static zero(): Vec3 {
    return new Vec3(0, 0, 0);
  }

  /** A `Vec3` copy of any `{ x, y, z }`. */
  static from(v: Vec3Like): Vec3 {
    return new Vec3(v.x, v.y, v.z);
  }

  /** A vector from `[x, y, z]`; `TypeError` unless it has three finite-or-not numbers. */
  static fromArray(a: ArrayLike<number>): Vec3 {
    if (a == null || a.length !== 3) {
      throw new TypeError(`Vec3.fromArray: expected [x, y, z] (3 numbers), got ${describe(a)}`);
    }
    return new Vec3(a[0], a[1], a[2]);
  }

  /** `[x, y, z]`. */
  toArray(): [number, number, number] {
    return [this.x, this.y, this.z];
  }

  /** Vector sum this + v. */
  add(v: Vec3Like): Vec3 {
    return new Vec3(this.x + v.x, this.y + v.y, this.z + v.z);
  }

  /** Vector difference this − v. */
  sub(v: Vec3Like): Vec3 {
    return new Vec3(this.x - v.x, this.y - v.y, this.z - v.z);
  }

  /** This vector times the scalar s. */
  scale(s: number): Vec3 {
    return new Vec3(this.x * s, this.y * s, this.z * s);
  }

  /** The opposite vector −this. */
  neg(): Vec3 {
    return new Vec3(-this.x, -this.y, -this.z);
  }

  /** Dot product this · v (the scalar part of the quaternion product is −v·w, slide 52). */
  dot(v: Vec3Like): number {
    return this.x * v.x + this.y * v.y + this.z * v.z;
  }

  /** Cross product this × v, right-handed (the vector part of the quaternion product, slide 52). */
  cross(v: Vec3Like): Vec3 {
    return new Vec3(
      this.y * v.z - this.z * v.y,
      this.z * v.x - this.x * v.z,
      this.x * v.y - this.y * v.x,
    );
  }

  /** Euclidean length |this| (no overflow or underflow for extreme components). */
  length(): number {
    return length3(this.x, this.y, this.z);
  }

  /** Squared length |this|². */
  lengthSquared(): number {
    return this.x * this.x + this.y * this.y + this.z * this.z;
  }

  /** Distance |this − v|. */
  distanceTo(v: Vec3Like): number {
    return length3(this.x - v.x, this.y - v.y, this.z - v.z);
  }

  /**
   * Angle between this and v in radians, in [0, π], computed as
   * `atan2(|a×b|, a·b)`, accurate also for nearly parallel vectors (where
   * `acos` loses half the digits). `RangeError` if either vector is zero.
   */
  angleTo(v: Vec3Like): number {
    if (lengthOrZero(this) === 0 || lengthOrZero(v) === 0) {
      throw new RangeError('Vec3.angleTo: the angle to or from a zero vector is undefined');
    }
    const cx = this.y * v.z - this.z * v.y;
    const cy = this.z * v.x - this.x * v.z;
    const cz = this.x * v.y - this.y * v.x;
    return Math.atan2(length3(cx, cy, cz), this.dot(v));
  }

  /** The unit vector with the direction of this; `RangeError` for the zero vector or a non-finite one. */
  normalize(): Vec3 {
    return Vec3.normalizeInto(new Vec3(), this);
  }

  /** Linear interpolation (1 − t)·this + t·v; t outside [0, 1] extrapolates. */
  lerp(v: Vec3Like, t: number): Vec3 {
    const s = 1 - t;
    return new Vec3(s * this.x + t * v.x, s * this.y + t * v.y, s * this.z + t * v.z);
  }

  /** True when every component differs from v's by at most eps (absolute). */
  equals(v: Vec3Like, eps = 1e-12): boolean {
    return (
      Math.abs(this.x - v.x) <= eps && Math.abs(this.y - v.y) <= eps && Math.abs(this.z - v.z) <= eps
    );
  }

  /** A copy of this vector. */
  clone(): Vec3 {
    return new Vec3(this.x, this.y, this.z);
  }

  /** `(x, y, z)` with up to `digits` decimals (default 4), trailing zeros dropped. */
  toString(digits = 4): string {
    return `(${fmt(this.x, digits)}, ${fmt(this.y, digits)}, ${fmt(this.z, digits)})`;
  }

  // ---- allocation-free twins (write into `out`, return `out`; `out` may alias an input) ----

  /** out = a + b. */
  static addInto<T extends Vec3>(out: T, a: Vec3Like, b: Vec3Like): T {
    out.x = a.x + b.x;
    out.y = a.y + b.y;
    out.z = a.z + b.z;
    return out;
  }

  /** out = a − b. */
  static subInto<T extends Vec3>(out: T, a: Vec3Like, b: Vec3Like): T {
    out.x = a.x - b.x;
    out.y = a.y - b.y;
    out.z = a.z - b.z;
    return out;
  }

  /** out = s·a. */
  static scaleInto<T extends Vec3>(out: T, a: Vec3Like, s: number): T {
    out.x = a.x * s;
    out.y = a.y * s;
    out.z = a.z * s;
    return out;
  }

  /** out = a × b (safe when out aliases a or b). */
  static crossInto<T extends Vec3>(out: T, a: Vec3Like, b: Vec3Like): T {
    const x = a.y * b.z - a.z * b.y;
    const y = a.z * b.x - a.x * b.z;
    const z = a.x * b.y - a.y * b.x;
    out.x = x;
    out.y = y;
    out.z = z;
    return out;
  }

  /** out = a / |a|; `RangeError` for a zero or non-finite vector. */
  static normalizeInto<T extends Vec3>(out: T, a: Vec3Like): T {
    let x = a.x, y = a.y, z = a.z;
    const f = rangeFactor(x, y, z);
    if (f !== 1) { x *= f; y *= f; z *= f; }
    const len = Math.sqrt(x * x + y * y + z * z);
    if (!(len > 0 && len < Infinity)) {
      throw new RangeError(`Vec3.normalize: cannot normalize ${len === 0 ? 'the zero vector' : `non-finite vector (${a.x}, ${a.y}, ${a.z})`}`);
    }
    out.x = x / len;
    out.y = y / len;
    out.z = z / len;
    return out;
  }
}

function lengthOrZero(v: Vec3Like): number {
  return length3(v.x, v.y, v.z);
}
