import {
  eulerToQuatInto as eulerToQuatIntoImport,
  quatToEuler as quatToEulerImport,
  type EulerResult,
  type EulerSequence,
} from './euler.ts';
import { describe, fmt } from './format.ts';
import { Mat3 as Mat3Import, ORTHONORMAL_TOLERANCE as ORTHONORMAL_TOLERANCE_IMPORT } from './mat3.ts';
import { length3 as length3Import, rangeFactor as rangeFactorImport, Vec3 as Vec3Import, type Vec3Like } from './vec3.ts';

// Module-local aliases of the imports used in hot paths. Vitest's module runner (Vite SSR) and
// CommonJS interop reach an imported binding through a getter on an exports object on every use,
// which costs more than the arithmetic here; a local const is read once. Native ES modules and
// bundles (the site build) are unaffected either way.
type Vec3 = Vec3Import;
const Vec3 = Vec3Import;
type Mat3 = Mat3Import;
const Mat3 = Mat3Import;
const length3 = length3Import;
const rangeFactor = rangeFactorImport;
const eulerToQuatInto = eulerToQuatIntoImport;
const quatToEuler = quatToEulerImport;
const ORTHONORMAL_TOLERANCE = ORTHONORMAL_TOLERANCE_IMPORT;

/**
 * Two vectors as unit directions, each rescaled first (so tiny, subnormal and huge inputs keep their
 * direction exactly); a `RangeError` with `message` when either is zero or not finite.
 */
function unitPair(a: Vec3Like, b: Vec3Like, message: string): [number, number, number, number, number, number] {
  const fa = rangeFactor(a.x, a.y, a.z), fb = rangeFactor(b.x, b.y, b.z);
  const la = length3(a.x * fa, a.y * fa, a.z * fa);
  const lb = length3(b.x * fb, b.y * fb, b.z * fb);
  if (!(la > 0 && la < Infinity && lb > 0 && lb < Infinity)) throw new RangeError(message);
  return [(a.x * fa) / la, (a.y * fa) / la, (a.z * fa) / la, (b.x * fb) / lb, (b.y * fb) / lb, (b.z * fb) / lb];
}

/**
 * Quaternions q = x i + y j + z k + w (slide 47 writes a i + b j + c k + d):
 * imaginary part first, real part last, Hamilton product with i j = k
 * (DESIGN.md). A unit quaternion is a 3D rotation (slides 53, 55); q and −q
 * are the same rotation (slides 56–57).
 *
 * Value style: every method returns a new object and never changes `this`,
 * as the formulas on the slides read. The static `*Into(out, ...)` twins write
 * into `out` (which may alias an input) for hot loops and return `out`.
 *
 * @module
 */

/** Anything with numeric `x, y, z, w` (imaginary part first, real part last). */
export interface QuaternionLike {
  readonly x: number;
  readonly y: number;
  readonly z: number;
  readonly w: number;
}

/** An axis–angle pair: unit `axis`, `angle` in radians (slides 55, 63). */
export interface AxisAngle {
  /** Unit rotation axis. */
  axis: Vec3;
  /** Rotation angle in radians, in [0, π] from `toAxisAngle`. */
  angle: number;
}

const TINY_SQ = 1e-290;
const HUGE_SQ = 1e290;
/** Below this, the series of sin(θ/2)/θ and friends replace the closed forms (their error is below 1e-20). */
const SERIES_THRESHOLD = 1e-4;
/**
 * |axis|² within this of 1 counts as a unit axis: 2⁻⁵⁰ ≈ 8.9e-16 (4 rounding steps of a double
 * near 1; a normalized vector is within 3), so skipping the normalization leaves |q| off 1 by at
 * most 4.4e-16.
 */
const UNIT_LEN2_SLACK = 2 ** -50;
const QUARTER_PI = Math.PI / 4;
const HALF_PI = Math.PI / 2;

/** |q| for (x, y, z, w), with `Math.hypot` only when the squares could under- or overflow. */
function length4(x: number, y: number, z: number, w: number): number {
  const s = x * x + y * y + z * z + w * w;
  if (s > TINY_SQ && s < HUGE_SQ) return Math.sqrt(s);
  return Math.hypot(x, y, z, w);
}

function assertFiniteNumber(v: number, what: string, where: string): void {
  if (typeof v !== 'number' || v - v !== 0) {
    throw new (typeof v === 'number' ? RangeError : TypeError)(`${where}: ${what} must be a finite number, got ${describe(v)}`);
  }
}

/** A quaternion x i + y j + z k + w; unit quaternions are rotations (slide 53). */
export class Quaternion implements QuaternionLike {
  /** Coefficient of i. */
  declare x: number;
  /** Coefficient of j. */
  declare y: number;
  /** Coefficient of k. */
  declare z: number;
  /** Real part. */
  declare w: number;

  /** x i + y j + z k + w; defaults to the identity rotation 1 (slide 59). */
  constructor(x = 0, y = 0, z = 0, w = 1) {
    this.x = x;
    this.y = y;
    this.z = z;
    this.w = w;
  }

  // ---------------------------------------------------------------- constructors

  /** The identity rotation 1 (−1 is the same rotation, slides 57, 59). */
  static identity(): Quaternion {
    return new Quaternion(0, 0, 0, 1);
  }

  /** From `[x, y, z, w]` (imaginary part first, as the fields); `TypeError` unless 4 numbers. */
  static fromArray(a: ArrayLike<number>): Quaternion {
    if (a == null || a.length !== 4) {
      throw new TypeError(`Quaternion.fromArray: expected [x, y, z, w] (4 numbers, real part last), got ${describe(a)}`);
    }
    return new Quaternion(a[0], a[1], a[2], a[3]);
  }

  /** A `Quaternion` copy of any `{ x, y, z, w }`. */
  static from(q: QuaternionLike): Quaternion {
    return new Quaternion(q.x, q.y, q.z, q.w);
  }

  /** The pure quaternion (v, 0) that stands for the point or vector v (slide 53). */
  static pure(v: Vec3Like): Quaternion {
    return new Quaternion(v.x, v.y, v.z, 0);
  }

  /**
   * The rotation by `angleRad` about `axis` (any non-zero length; it is
   * normalized): q = (sin(α/2) â, cos(α/2)) (slide 55). A positive angle turns
   * counter-clockwise seen from the tip of the axis (right-hand rule).
   * `RangeError` for a zero or non-finite axis or a non-finite angle.
   */
  static fromAxisAngle(axis: Vec3Like, angleRad: number): Quaternion {
    return Quaternion.fromAxisAngleInto(new Quaternion(), axis, angleRad);
  }

  /**
   * The rotation given by a rotation vector ("the dir is the axis, the
   * magnitude the angle", slide 68), in radians: (sin(θ/2)/θ · v, cos(θ/2))
   * with θ = |v|, using a series near θ = 0. The zero vector is the identity.
   */
  static fromRotationVector(v: Vec3Like): Quaternion {
    const x = v.x, y = v.y, z = v.z;
    const theta = length3(x, y, z);
    if (!(theta < Infinity)) {
      throw new RangeError(`Quaternion.fromRotationVector: the vector must be finite, got (${x}, ${y}, ${z})`);
    }
    const h = 0.5 * theta;
    let k: number;
    if (theta < SERIES_THRESHOLD) {
      const t2 = theta * theta;
      k = 0.5 - t2 / 48 + (t2 * t2) / 3840; // sin(θ/2)/θ
    } else {
      k = Math.sin(h) / theta;
    }
    return new Quaternion(x * k, y * k, z * k, Math.cos(h));
  }

  /**
   * The rotation with Euler angles `angles` (radians, in the order of the
   * sequence's letters) in the SciPy-style sequence `seq` (DESIGN.md):
   * upper case intrinsic ('XYZ' = Rx(a)·Ry(b)·Rz(c), as three.js), lower case
   * extrinsic ('xyz' = Rz(c)·Ry(b)·Rx(a)). The product of three axis–angle
   * quaternions (slides 54–55), in closed form.
   * `RangeError` for an unknown sequence or a non-finite angle.
   */
  static fromEuler(angles: ArrayLike<number>, seq: EulerSequence): Quaternion {
    return Quaternion.fromEulerInto(new Quaternion(), angles, seq);
  }

  /**
   * The rotation of a rotation matrix (its columns are the rotated X, Y, Z
   * axes, slide 66), by the largest-of-four branch (Shepperd 1978; Markley
   * 2008), exact also near 180°. The result is unit with w ≥ 0.
   * `RangeError` if the determinant is ≤ 0 (a reflection or singular matrix)
   * or the matrix is not orthonormal within `tolerance` (largest |MᵀM − I|).
   */
  static fromMatrix3(m: Mat3, tolerance = ORTHONORMAL_TOLERANCE): Quaternion {
    const m00 = m.xx, m10 = m.xy, m20 = m.xz, m01 = m.yx, m11 = m.yy, m21 = m.yz, m02 = m.zx, m12 = m.zy, m22 = m.zz;
    const all = m00 + m10 + m20 + m01 + m11 + m21 + m02 + m12 + m22;
    if (all - all !== 0) {
      throw new RangeError('Quaternion.fromMatrix3: the matrix has a non-finite element');
    }
    const det = m.determinant();
    if (!(det > 0)) {
      throw new RangeError(
        `Quaternion.fromMatrix3: determinant ${det} ≤ 0, so this is ${det === 0 ? 'a singular matrix' : 'a reflection'}, not a rotation`,
      );
    }
    const err = m.orthonormalityError();
    if (err > tolerance) {
      throw new RangeError(
        `Quaternion.fromMatrix3: the matrix is not orthonormal (largest |MᵀM − I| entry is ${err}, tolerance ${tolerance}); ` +
          'it has scale or skew (slide 62): use Mat3.orthonormalize() first if that is intended',
      );
    }
    const trace = m00 + m11 + m22;
    let x: number, y: number, z: number, w: number;
    // Pick the largest of 4w², 4x², 4y², 4z² so that the one square root and the division are well conditioned.
    if (trace >= m00 && trace >= m11 && trace >= m22) {
      const r = Math.sqrt(1 + trace); // = 2|w|
      const f = 0.5 / r;
      w = 0.5 * r;
      x = (m21 - m12) * f;
      y = (m02 - m20) * f;
      z = (m10 - m01) * f;
    } else if (m00 >= m11 && m00 >= m22) {
      const r = Math.sqrt(1 + m00 - m11 - m22); // = 2|x|
      const f = 0.5 / r;
      x = 0.5 * r;
      w = (m21 - m12) * f;
      y = (m01 + m10) * f;
      z = (m02 + m20) * f;
    } else if (m11 >= m22) {
      const r = Math.sqrt(1 - m00 + m11 - m22); // = 2|y|
      const f = 0.5 / r;
      y = 0.5 * r;
      w = (m02 - m20) * f;
      x = (m01 + m10) * f;
      z = (m12 + m21) * f;
    } else {
      const r = Math.sqrt(1 - m00 - m11 + m22); // = 2|z|
      const f = 0.5 / r;
      z = 0.5 * r;
      w = (m10 - m01) * f;
      x = (m02 + m20) * f;
      y = (m12 + m21) * f;
    }
    const n = (w < 0 ? -1 : 1) / length4(x, y, z, w);
    return new Quaternion(x * n, y * n, z * n, w * n);
  }

  /**
   * The minimal rotation that turns the direction `from` onto the direction
   * `to` (Unreal's `FQuat::FindBetween`, slide 73); the inputs need not be
   * unit. The angle is `atan2(|a×b|, a·b)` and the axis is a×b made exactly
   * perpendicular to `from`, so `rotate(from)` lands on `to` to rounding even
   * for nearly opposite vectors. For exactly opposite vectors (any
   * perpendicular axis is minimal) the axis is the basis axis of from's
   * smallest component made perpendicular to from, +Y on ties: the
   * turnabout about the up vector for horizontal vectors (slide 59). `RangeError` for a zero or non-finite vector.
   */
  static fromUnitVectors(from: Vec3Like, to: Vec3Like): Quaternion {
    const [ax, ay, az, bx, by, bz] = unitPair(from, to, 'Quaternion.fromUnitVectors: both vectors must be finite and non-zero');
    let cx = ay * bz - az * by;
    let cy = az * bx - ax * bz;
    let cz = ax * by - ay * bx;
    const sinTheta = length3(cx, cy, cz);
    const cosTheta = ax * bx + ay * by + az * bz;
    const theta = Math.atan2(sinTheta, cosTheta);
    // Make the axis exactly perpendicular to `from` (rounding leaves a component ~1e-16 along it,
    // which would matter once divided by a tiny |a×b|).
    // Twice: for nearly parallel or opposite vectors a×b is rounding noise and may lie mostly along
    // `from`; one pass then leaves a relatively large error ("twice is enough", Kahan–Parlett).
    for (let pass = 0; pass < 2; pass++) {
      const along = cx * ax + cy * ay + cz * az;
      cx -= along * ax; cy -= along * ay; cz -= along * az;
    }
    let lc = length3(cx, cy, cz);
    if (!(lc > 1e-300)) {
      // Parallel or opposite: any axis perpendicular to `from` gives a minimal rotation.
      // Take the basis axis e along from's smallest component (Y first on ties, so that
      // horizontal vectors turn about the up vector) and remove its part along from.
      const fx = Math.abs(ax), fy = Math.abs(ay), fz = Math.abs(az);
      const e = fy <= fx && fy <= fz ? 1 : fx <= fz ? 0 : 2;
      const ea = e === 0 ? ax : e === 1 ? ay : az;
      cx = (e === 0 ? 1 : 0) - ea * ax;
      cy = (e === 1 ? 1 : 0) - ea * ay;
      cz = (e === 2 ? 1 : 0) - ea * az;
      lc = length3(cx, cy, cz); // ≥ √(2/3)
    }
    const s = Math.sin(0.5 * theta) / lc;
    return new Quaternion(cx * s, cy * s, cz * s, Math.cos(0.5 * theta));
  }

  /**
   * The rotation whose local +Z axis points along `forward` and whose local
   * +Y axis is as close to `up` as possible (Unity's `Quaternion.LookRotation`,
   * slide 72, in this project's right-handed Y-up frame; three.js's
   * `Object3D.lookAt` does the same for non-camera objects; a camera looks
   * along its −Z, so pass the negated view direction for one). The columns of
   * its matrix are X = up × forward, Y, Z = forward (slide 66). When `up` is
   * parallel to `forward`, the result is the minimal rotation from +Z to
   * `forward`. `RangeError` for a zero or non-finite vector.
   */
  static lookRotation(forward: Vec3Like, up: Vec3Like = { x: 0, y: 1, z: 0 }): Quaternion {
    const [zx, zy, zz, ux, uy, uz] = unitPair(forward, up, 'Quaternion.lookRotation: forward and up must be finite and non-zero');
    let xx = uy * zz - uz * zy, xy = uz * zx - ux * zz, xz = ux * zy - uy * zx; // up × forward
    const lx = length3(xx, xy, xz);
    if (!(lx > 1e-12)) {
      return Quaternion.fromUnitVectors({ x: 0, y: 0, z: 1 }, forward);
    }
    xx /= lx; xy /= lx; xz /= lx;
    const yx = zy * xz - zz * xy, yy = zz * xx - zx * xz, yz = zx * xy - zy * xx; // forward × X
    return Quaternion.fromMatrix3(new Mat3(xx, xy, xz, yx, yy, yz, zx, zy, zz));
  }

  /**
   * A uniformly distributed random rotation (Shoemake's method), with
   * `random` returning numbers in [0, 1) (default `Math.random`).
   */
  static random(random: () => number = Math.random): Quaternion {
    const u1 = random(), u2 = random(), u3 = random();
    const a = Math.sqrt(1 - u1), b = Math.sqrt(u1);
    const t2 = 2 * Math.PI * u2, t3 = 2 * Math.PI * u3;
    return new Quaternion(a * Math.sin(t2), a * Math.cos(t2), b * Math.sin(t3), b * Math.cos(t3)).normalize();
  }

  // ---------------------------------------------------------------- algebra (slides 47–52)

  /** `[x, y, z, w]` (real part last; label the numbers wherever they are shown, DESIGN.md). */
  toArray(): [number, number, number, number] {
    return [this.x, this.y, this.z, this.w];
  }

  /** The imaginary (vector) part (x, y, z) (slide 52: q = (v, d)). */
  vector(): Vec3 {
    return new Vec3(this.x, this.y, this.z);
  }

  /** A copy. */
  clone(): Quaternion {
    return new Quaternion(this.x, this.y, this.z, this.w);
  }

  /** Sum, component by component, "same as 4D vectors" (slide 47). */
  add(q: QuaternionLike): Quaternion {
    return new Quaternion(this.x + q.x, this.y + q.y, this.z + q.z, this.w + q.w);
  }

  /** Difference, component by component (slide 47). */
  sub(q: QuaternionLike): Quaternion {
    return new Quaternion(this.x - q.x, this.y - q.y, this.z - q.z, this.w - q.w);
  }

  /** This quaternion times the real s (slide 47). */
  scale(s: number): Quaternion {
    return new Quaternion(this.x * s, this.y * s, this.z * s, this.w * s);
  }

  /** −q: "flip everything", the same rotation (slide 57). */
  neg(): Quaternion {
    return new Quaternion(-this.x, -this.y, -this.z, -this.w);
  }

  /** 4D dot product; for unit quaternions, the closeness used to pick the shortest path (slide 58). */
  dot(q: QuaternionLike): number {
    return this.x * q.x + this.y * q.y + this.z * q.z + this.w * q.w;
  }

  /**
   * Hamilton product this·q: rotates by q first, then by this (slides 50–54):
   * (w⃗, h)·(v⃗, d) = (w⃗d + v⃗h + w⃗ × v⃗, hd − w⃗·v⃗) (slide 52). Not commutative (slide 48).
   */
  mul(q: QuaternionLike): Quaternion {
    const ax = this.x, ay = this.y, az = this.z, aw = this.w;
    const bx = q.x, by = q.y, bz = q.z, bw = q.w;
    return new Quaternion(
      aw * bx + ax * bw + ay * bz - az * by,
      aw * by - ax * bz + ay * bw + az * bx,
      aw * bz + ax * by - ay * bx + az * bw,
      aw * bw - ax * bx - ay * by - az * bz,
    );
  }

  /** Conjugate q̄ = −x i − y j − z k + w, "flip imaginary parts" (slide 48): the inverse rotation (slide 53). */
  conjugate(): Quaternion {
    return new Quaternion(-this.x, -this.y, -this.z, this.w);
  }

  /** Inverse q⁻¹ = q̄ / |q|² (slide 48); the conjugate for a unit quaternion. `RangeError` for 0 (or |q| < ~1e-308, whose inverse overflows). */
  inverse(): Quaternion {
    const n2 = this.x * this.x + this.y * this.y + this.z * this.z + this.w * this.w;
    if (n2 > TINY_SQ && n2 < HUGE_SQ) {
      return new Quaternion(-this.x / n2, -this.y / n2, -this.z / n2, this.w / n2);
    }
    const n = length4(this.x, this.y, this.z, this.w);
    if (n === 0) throw new RangeError('Quaternion.inverse: the zero quaternion has no inverse');
    if (!(n < Infinity)) throw new RangeError(`Quaternion.inverse: not finite: ${this.toString()}`);
    // Divide by n twice so that tiny or huge quaternions do not under- or overflow needlessly.
    const r = new Quaternion(-this.x / n / n, -this.y / n / n, -this.z / n / n, this.w / n / n);
    if (!(Math.abs(r.x) + Math.abs(r.y) + Math.abs(r.z) + Math.abs(r.w) < Infinity)) {
      throw new RangeError(`Quaternion.inverse: the inverse of a quaternion this small (|q| = ${n}) is too large for a number`);
    }
    return r;
  }

  /** Magnitude |q| = √(x² + y² + z² + w²) (slide 47). */
  norm(): number {
    return length4(this.x, this.y, this.z, this.w);
  }

  /** Squared magnitude |q|² = x² + y² + z² + w² (slide 47). */
  normSquared(): number {
    return this.x * this.x + this.y * this.y + this.z * this.z + this.w * this.w;
  }

  /** q / |q|: "easy to ensure they are still rotations (just normalize)" (slide 60). `RangeError` for 0. */
  normalize(): Quaternion {
    const x = this.x, y = this.y, z = this.z, w = this.w;
    const n2 = x * x + y * y + z * z + w * w;
    if (n2 > TINY_SQ && n2 < HUGE_SQ) {
      const n = Math.sqrt(n2);
      return new Quaternion(x / n, y / n, z / n, w / n);
    }
    return Quaternion.normalizeInto(new Quaternion(), this);
  }

  /** True when |q| is 1 within eps. */
  isUnit(eps = 1e-12): boolean {
    return Math.abs(this.norm() - 1) <= eps;
  }

  /**
   * Quaternion exponential e^q = e^w (cos|v|, sin|v| · v/|v|): for a pure
   * quaternion (θ/2)·â it is the rotation by θ about â (slide 55). Series near
   * |v| = 0. `RangeError` if the result overflows.
   */
  exp(): Quaternion {
    const x = this.x, y = this.y, z = this.z;
    const theta = length3(x, y, z);
    const ew = Math.exp(this.w);
    let k: number; // sin(θ)/θ
    if (theta < SERIES_THRESHOLD) {
      const t2 = theta * theta;
      k = 1 - t2 / 6 + (t2 * t2) / 120;
    } else {
      k = Math.sin(theta) / theta;
    }
    const r = new Quaternion(ew * k * x, ew * k * y, ew * k * z, ew * Math.cos(theta));
    if (!(ew < Infinity) || !(theta < Infinity)) {
      throw new RangeError(`Quaternion.exp: the result overflows or the input is not finite (${this.toString()})`);
    }
    return r;
  }

  /**
   * Quaternion logarithm ln q = (v/|v| · atan2(|v|, w), ln|q|), the inverse of
   * `exp` with imaginary part of length in [0, π]: for a unit q it is
   * (θ/2)·â (slide 55). Series near |v| = 0; for a negative real q the axis
   * is taken as i. `RangeError` for 0.
   */
  log(): Quaternion {
    let x = this.x, y = this.y, z = this.z, w = this.w;
    const n = length4(x, y, z, w);
    if (!(n > 0 && n < Infinity)) {
      throw new RangeError(`Quaternion.log: ${n === 0 ? 'the logarithm of 0 is undefined' : 'not finite'}`);
    }
    const lnNorm = Math.log(n);
    // The imaginary part depends only on the direction of q: rescale tiny or huge q exactly first.
    const f = rangeFactor(x, y, z, w);
    if (f !== 1) { x *= f; y *= f; z *= f; w *= f; }
    const s = length3(x, y, z);
    if (s === 0) {
      return w > 0 ? new Quaternion(0, 0, 0, lnNorm) : new Quaternion(Math.PI, 0, 0, lnNorm);
    }
    if (w > 0 && s < SERIES_THRESHOLD * w) {
      const r = s / w, r2 = r * r;
      const k = (1 - r2 / 3 + (r2 * r2) / 5) / w; // atan2(s, w)/s = atan(r)/r / w
      return new Quaternion(x * k, y * k, z * k, lnNorm);
    }
    const angle = Math.atan2(s, w);
    const fv = rangeFactor(x, y, z);
    const vx = x * fv, vy = y * fv, vz = z * fv;
    const sv = Math.sqrt(vx * vx + vy * vy + vz * vz);
    return new Quaternion((vx / sv) * angle, (vy / sv) * angle, (vz / sv) * angle, lnNorm);
  }

  /**
   * Power q^t = exp(t · ln q): for a unit q, the rotation about the same axis
   * by t times the angle (t = ½ is the half-way rotation, slide 59). `t` may be
   * any finite real. `RangeError` for q = 0 or a non-finite t.
   */
  pow(t: number): Quaternion {
    assertFiniteNumber(t, 't', 'Quaternion.pow');
    return this.log().scale(t).exp();
  }

  // ---------------------------------------------------------------- rotations (slides 53–57)

  /**
   * The vector v rotated by this unit quaternion: q·v·q̄ (slide 53), computed
   * as v + w t + q⃗ × t with t = 2 q⃗ × v (15 products). Assumes |q| = 1, as
   * every constructor here returns; for other q use `normalize()` first.
   */
  rotate(v: Vec3Like): Vec3 {
    const qx = this.x, qy = this.y, qz = this.z, qw = this.w;
    const vx = v.x, vy = v.y, vz = v.z;
    const tx = 2 * (qy * vz - qz * vy);
    const ty = 2 * (qz * vx - qx * vz);
    const tz = 2 * (qx * vy - qy * vx);
    return new Vec3(
      vx + qw * tx + qy * tz - qz * ty,
      vy + qw * ty + qz * tx - qx * tz,
      vz + qw * tz + qx * ty - qy * tx,
    );
  }

  /** The vector v rotated the other way: q̄·v·q (slide 53; Unreal's `UnrotateVector`, slide 73). Assumes |q| = 1. */
  unrotate(v: Vec3Like): Vec3 {
    return this.conjugate().rotate(v);
  }

  /**
   * Axis and angle of the rotation (slides 55, 63): `angle` = 2·atan2(|v|, |w|)
   * in [0, π] (never `acos`, which loses digits near 0 and π), `axis` unit,
   * flipped so that the angle is at most π. Any non-zero scale of q is
   * accepted. The identity gives axis +X and angle 0. `RangeError` for 0.
   */
  toAxisAngle(): AxisAngle {
    let x = this.x, y = this.y, z = this.z, w = this.w;
    const f = rangeFactor(x, y, z, w);
    if (f !== 1) { x *= f; y *= f; z *= f; w *= f; }
    const s = length3(x, y, z);
    if (!(s + Math.abs(w) > 0 && s + Math.abs(w) < Infinity)) {
      throw new RangeError(`Quaternion.toAxisAngle: not a rotation (zero or non-finite quaternion ${this.toString()})`);
    }
    if (s === 0) return { axis: new Vec3(1, 0, 0), angle: 0 };
    const angle = 2 * Math.atan2(s, Math.abs(w));
    // The axis from the vector part alone, rescaled exactly when it is tiny (e.g. subnormal next to w ≈ 1).
    const fv = (w < 0 ? -1 : 1) * rangeFactor(x, y, z);
    const vx = x * fv, vy = y * fv, vz = z * fv;
    const sv = Math.sqrt(vx * vx + vy * vy + vz * vz);
    return { axis: new Vec3(vx / sv, vy / sv, vz / sv), angle };
  }

  /**
   * The rotation vector: axis times angle in radians, angle in [0, π]
   * (slide 68, "the dir is the axis, the magnitude the angle"). Series near
   * the identity; any non-zero scale of q accepted. `RangeError` for 0.
   */
  toRotationVector(): Vec3 {
    let x = this.x, y = this.y, z = this.z, w = this.w;
    const f = rangeFactor(x, y, z, w);
    if (f !== 1) { x *= f; y *= f; z *= f; w *= f; }
    const s = length3(x, y, z);
    const aw = Math.abs(w);
    if (!(s + aw > 0 && s + aw < Infinity)) {
      throw new RangeError(`Quaternion.toRotationVector: not a rotation (zero or non-finite quaternion ${this.toString()})`);
    }
    let k: number; // angle / s, signed so that the angle is at most π
    if (s < SERIES_THRESHOLD * aw) {
      const r = s / aw, r2 = r * r;
      k = (2 * (1 - r2 / 3 + (r2 * r2) / 5)) / aw; // 2·atan(r)/r / |w|
    } else {
      // Here s ≥ 1e-4·|w| and s² + w² is in the normal range, so 1/s cannot overflow.
      k = (2 * Math.atan2(s, aw)) / s;
    }
    if (w < 0) k = -k;
    return new Vec3(x * k, y * k, z * k);
  }

  /**
   * The Euler angles of this rotation in the SciPy-style sequence `seq`
   * (upper case intrinsic, lower case extrinsic; slides 62, 69), computed
   * from the quaternion directly (Bernardes–Viollet). First and third angle in
   * (−π, π], middle in [−π/2, π/2] (Tait–Bryan, e.g. 'XYZ') or [0, π] (proper,
   * e.g. 'ZXZ'). At gimbal lock `gimbalLock` is true and the angles still
   * reproduce the rotation; exactly at the singularity the third angle is 0.
   */
  toEuler(seq: EulerSequence): EulerResult {
    return quatToEuler(this, seq);
  }

  /**
   * The rotation matrix; its columns are the rotated X, Y, Z axes (slide 66).
   * Uses s = 2/|q|², so a non-unit q still gives its rotation. `RangeError` for 0.
   */
  toMatrix3(): Mat3 {
    return Quaternion.toMatrix3Into(new Mat3(), this);
  }

  /** The rotated X axis, the matrix's first column (slide 66; Unreal `GetAxisX`, slide 73). `RangeError` for q = 0. */
  axisX(): Vec3 {
    return rotatedAxis(this, 0, 'axisX');
  }

  /** The rotated Y (up) axis, the matrix's second column (slide 66; Unreal `GetAxisY`, slide 73). */
  axisY(): Vec3 {
    return rotatedAxis(this, 1, 'axisY');
  }

  /** The rotated Z axis, the matrix's third column (slide 66; Unreal `GetAxisZ`, slide 73). */
  axisZ(): Vec3 {
    return rotatedAxis(this, 2, 'axisZ');
  }

  /**
   * The angle in radians, in [0, π], of the rotation that takes this one to
   * q: 2·atan2(|v|, |w|) of q̄₁·q₂, accurate for nearly equal rotations (no
   * `acos`) and the same for q and −q (slide 57).
   */
  angleTo(q: QuaternionLike): number {
    let ax = this.x, ay = this.y, az = this.z, aw = this.w;
    let bx = q.x, by = q.y, bz = q.z, bw = q.w;
    const fa = rangeFactor(ax, ay, az, aw), fb = rangeFactor(bx, by, bz, bw);
    if (fa !== 1) { ax *= fa; ay *= fa; az *= fa; aw *= fa; }
    if (fb !== 1) { bx *= fb; by *= fb; bz *= fb; bw *= fb; }
    // conj(a)·b
    const x = aw * bx - ax * bw - ay * bz + az * by;
    const y = aw * by + ax * bz - ay * bw - az * bx;
    const z = aw * bz - ax * by + ay * bx - az * bw;
    const w = aw * bw + ax * bx + ay * by + az * bz;
    return 2 * Math.atan2(length3(x, y, z), Math.abs(w));
  }

  /** True when q is the same rotation within eps per component, accepting −q too (slides 56–57). */
  equalsRotation(q: QuaternionLike, eps = 1e-12): boolean {
    return this.equals(q, eps) || (
      Math.abs(this.x + q.x) <= eps && Math.abs(this.y + q.y) <= eps &&
      Math.abs(this.z + q.z) <= eps && Math.abs(this.w + q.w) <= eps
    );
  }

  /** True when every component differs from q's by at most eps (q and −q are NOT equal here). */
  equals(q: QuaternionLike, eps = 1e-12): boolean {
    return (
      Math.abs(this.x - q.x) <= eps && Math.abs(this.y - q.y) <= eps &&
      Math.abs(this.z - q.z) <= eps && Math.abs(this.w - q.w) <= eps
    );
  }

  // ---------------------------------------------------------------- notation

  /**
   * The slides' algebraic notation, imaginary parts first, real part last
   * (slide 47), with up to `digits` decimals: `0.7071 j + 0.7071`, `-j`, `1`,
   * `0`, `0.5 i - 0.5 j + 0.5`. Terms that round to 0 are left out.
   */
  toString(digits = 4): string {
    return notation(this, digits, ' ');
  }

  /** The same notation as `toString` for KaTeX, e.g. `0.7071\,j + 0.7071`, `-j`. */
  toLatex(digits = 4): string {
    return notation(this, digits, '\\,');
  }

  // ---------------------------------------------------------------- allocation-free twins

  /** out = a·b (rotate by b, then by a; slide 54). `out` may alias a or b. */
  static mulInto<T extends Quaternion>(out: T, a: QuaternionLike, b: QuaternionLike): T {
    const ax = a.x, ay = a.y, az = a.z, aw = a.w;
    const bx = b.x, by = b.y, bz = b.z, bw = b.w;
    out.x = aw * bx + ax * bw + ay * bz - az * by;
    out.y = aw * by - ax * bz + ay * bw + az * bx;
    out.z = aw * bz + ax * by - ay * bx + az * bw;
    out.w = aw * bw - ax * bx - ay * by - az * bz;
    return out;
  }

  /** out = q̄ (slide 48). */
  static conjugateInto<T extends Quaternion>(out: T, q: QuaternionLike): T {
    out.x = -q.x;
    out.y = -q.y;
    out.z = -q.z;
    out.w = q.w;
    return out;
  }

  /** out = q / |q|; `RangeError` for 0 or a non-finite q. */
  static normalizeInto<T extends Quaternion>(out: T, q: QuaternionLike): T {
    let x = q.x, y = q.y, z = q.z, w = q.w;
    const f = rangeFactor(x, y, z, w);
    if (f !== 1) { x *= f; y *= f; z *= f; w *= f; }
    const n = Math.sqrt(x * x + y * y + z * z + w * w);
    if (!(n > 0 && n < Infinity)) {
      throw new RangeError(`Quaternion.normalize: cannot normalize ${n === 0 ? 'the zero quaternion' : `a non-finite quaternion (${q.x}, ${q.y}, ${q.z}, ${q.w})`}`);
    }
    out.x = x / n;
    out.y = y / n;
    out.z = z / n;
    out.w = w / n;
    return out;
  }

  /** out = q·v·q̄ for a unit q (slide 53). `out` may alias v. */
  static rotateInto<T extends Vec3>(out: T, q: QuaternionLike, v: Vec3Like): T {
    const qx = q.x, qy = q.y, qz = q.z, qw = q.w;
    const vx = v.x, vy = v.y, vz = v.z;
    const tx = 2 * (qy * vz - qz * vy);
    const ty = 2 * (qz * vx - qx * vz);
    const tz = 2 * (qx * vy - qy * vx);
    out.x = vx + qw * tx + qy * tz - qz * ty;
    out.y = vy + qw * ty + qz * tx - qx * tz;
    out.z = vz + qw * tz + qx * ty - qy * tx;
    return out;
  }

  /** out = the rotation by `angleRad` about `axis` (slide 55); see `fromAxisAngle`. */
  static fromAxisAngleInto<T extends Quaternion>(out: T, axis: Vec3Like, angleRad: number): T {
    const ax = axis.x, ay = axis.y, az = axis.z;
    const h = 0.5 * angleRad, ah = Math.abs(h);
    // sin and cos of the half angle with one call to Math.sin or Math.cos where |h| ≤ π/2 (|angle| ≤ π,
    // every angle the lecture and the demos use): the other one is √(1 − v²) of the one computed, which
    // is ≥ √½ there, so it keeps the precision of a direct call (within an ulp or two), and its sign is
    // that of cos (≥ 0) or of h (for sin). Other angles, and NaN, call both.
    let s: number, c: number;
    if (ah <= QUARTER_PI) {
      s = Math.sin(h);
      c = Math.sqrt(1 - s * s);
    } else if (ah <= HALF_PI) {
      c = Math.cos(h);
      s = Math.sqrt(1 - c * c);
      if (h < 0) s = -s;
    } else {
      s = Math.sin(h); // NaN for a non-finite angle
      c = Math.cos(h);
    }
    // One test for the common case, a unit axis (|axis|² within a few rounding steps of 1) and a
    // finite angle: s - s is 0, or NaN for a NaN s, and a NaN |axis|² fails too. It skips the square
    // root and the division of a general axis.
    if (Math.abs(ax * ax + ay * ay + az * az - 1 + (s - s)) < UNIT_LEN2_SLACK) {
      out.x = ax * s;
      out.y = ay * s;
      out.z = az * s;
      out.w = c;
      return out;
    }
    // Every other axis and angle. The helper writes into `out` and this returns `out` itself (not
    // the helper's result), so an optimizing compiler knows which object comes back.
    fromAxisAngleGeneral(out, axis, angleRad);
    return out;
  }

  /** out = the rotation of the Euler angles in `seq`; see `fromEuler`. */
  static fromEulerInto<T extends Quaternion>(out: T, angles: ArrayLike<number>, seq: EulerSequence): T {
    return eulerToQuatInto(out, angles, seq);
  }

  /** out = the rotation matrix of q (columns = rotated axes, slide 66); `RangeError` for q = 0. */
  static toMatrix3Into(out: Mat3, q: QuaternionLike): Mat3 {
    let x = q.x, y = q.y, z = q.z, w = q.w;
    let n2 = x * x + y * y + z * z + w * w;
    if (!(n2 > TINY_SQ && n2 < HUGE_SQ)) {
      const f = rangeFactor(x, y, z, w);
      x *= f; y *= f; z *= f; w *= f;
      n2 = x * x + y * y + z * z + w * w;
      if (!(n2 > 0 && n2 < Infinity)) {
        throw new RangeError('Quaternion.toMatrix3: not a rotation (zero or non-finite quaternion)');
      }
    }
    const s = 2 / n2;
    const xs = x * s, ys = y * s, zs = z * s;
    const xx = x * xs, yy = y * ys, zz = z * zs;
    const xy = x * ys, xz = x * zs, yz = y * zs;
    const wx = w * xs, wy = w * ys, wz = w * zs;
    out.xx = 1 - (yy + zz);
    out.xy = xy + wz;
    out.xz = xz - wy;
    out.yx = xy - wz;
    out.yy = 1 - (xx + zz);
    out.yz = yz + wx;
    out.zx = xz + wy;
    out.zy = yz - wx;
    out.zz = 1 - (xx + yy);
    return out;
  }
}

/** `fromAxisAngleInto` off its unit-axis path: a non-unit axis, or a tiny, huge, zero or non-finite axis, or a non-finite angle. */
function fromAxisAngleGeneral(out: Quaternion, axis: Vec3Like, angleRad: number): void {
  const ax = axis.x, ay = axis.y, az = axis.z;
  const len2 = ax * ax + ay * ay + az * az;
  const h = 0.5 * angleRad;
  const s = Math.sin(h);
  if (len2 > TINY_SQ && len2 < HUGE_SQ && s - s === 0) {
    const f = s / Math.sqrt(len2); // the axis need not be unit
    out.x = ax * f;
    out.y = ay * f;
    out.z = az * f;
    out.w = Math.cos(h);
    return;
  }
  fromAxisAngleSlow(out, axis, angleRad);
}

/** `fromAxisAngleInto` for a tiny, huge, zero or non-finite axis or a non-finite angle: rescaled first, or a `RangeError`. */
function fromAxisAngleSlow(out: Quaternion, axis: Vec3Like, angleRad: number): void {
  assertFiniteNumber(angleRad, 'the angle', 'Quaternion.fromAxisAngle');
  const f = rangeFactor(axis.x, axis.y, axis.z);
  const ax = axis.x * f, ay = axis.y * f, az = axis.z * f;
  const len2 = ax * ax + ay * ay + az * az;
  if (!(len2 > 0 && len2 < Infinity)) {
    throw new RangeError(`Quaternion.fromAxisAngle: the axis must be a finite non-zero vector, got (${axis.x}, ${axis.y}, ${axis.z})`);
  }
  const h = 0.5 * angleRad;
  const s = Math.sin(h) / Math.sqrt(len2);
  out.x = ax * s;
  out.y = ay * s;
  out.z = az * s;
  out.w = Math.cos(h);
}

/** Column `column` of q's matrix, q rescaled first (no overflow, no underflow); `RangeError` naming `method` for q = 0. */
function rotatedAxis(q: Quaternion, column: 0 | 1 | 2, method: string): Vec3 {
  let x = q.x, y = q.y, z = q.z, w = q.w;
  const f = rangeFactor(x, y, z, w);
  if (f !== 1) { x *= f; y *= f; z *= f; w *= f; }
  const s = 2 / (x * x + y * y + z * z + w * w);
  if (!(s > 0 && s < Infinity)) notARotation(q, method);
  if (column === 0) return new Vec3(1 - s * (y * y + z * z), s * (x * y + z * w), s * (x * z - y * w));
  if (column === 1) return new Vec3(s * (x * y - z * w), 1 - s * (x * x + z * z), s * (y * z + x * w));
  return new Vec3(s * (x * z + y * w), s * (y * z - x * w), 1 - s * (x * x + y * y));
}

function notARotation(q: QuaternionLike, where: string): never {
  throw new RangeError(`Quaternion.${where}: not a rotation (zero or non-finite quaternion ${notation(q, 4, ' ')})`);
}

function notation(q: QuaternionLike, digits: number, space: string): string {
  let out = '';
  const term = (v: number, unit: string): void => {
    const s = fmt(v, digits);
    if (s === '0') return;
    const neg = s.startsWith('-');
    const mag = neg ? s.slice(1) : s;
    const body = unit === '' ? mag : mag === '1' ? unit : `${mag}${space}${unit}`;
    if (out === '') out = neg ? `-${body}` : body;
    else out += neg ? ` - ${body}` : ` + ${body}`;
  };
  term(q.x, 'i');
  term(q.y, 'j');
  term(q.z, 'k');
  term(q.w, '');
  return out === '' ? '0' : out;
}
