/**
 * The quaternion values of the answer language (q = x i + y j + z k + w, Hamilton product, DESIGN.md),
 * as plain immutable records. Every operation is computed by src/math, the one place where the
 * lecture's rotation math lives; this module only adapts it to the evaluator, which reports an
 * impossible operation (inverse of 0, …) as `undefined` rather than an exception.
 */
import { Quaternion } from '../math/index.ts';

/** A quaternion value x i + y j + z k + w. Real numbers have x = y = z = 0. */
export interface Q {
  readonly x: number;
  readonly y: number;
  readonly z: number;
  readonly w: number;
}

export const q = (x: number, y: number, z: number, w: number): Q => ({ x, y, z, w });
export const real = (w: number): Q => ({ x: 0, y: 0, z: 0, w });
export const ZERO = real(0);
export const ONE = real(1);

const from = (a: Q): Quaternion => (a instanceof Quaternion ? a : new Quaternion(a.x, a.y, a.z, a.w));

/** Runs a src/math operation that throws a RangeError for impossible input; `undefined` then. */
function attempt(op: () => Q): Q | undefined {
  try {
    return op();
  } catch (error) {
    if (error instanceof RangeError) return undefined;
    throw error;
  }
}

export const isReal = (a: Q): boolean => a.x === 0 && a.y === 0 && a.z === 0;
export const add = (a: Q, b: Q): Q => from(a).add(b);
export const sub = (a: Q, b: Q): Q => from(a).sub(b);
export const neg = (a: Q): Q => from(a).neg();
export const scale = (a: Q, s: number): Q => from(a).scale(s);
export const conj = (a: Q): Q => from(a).conjugate();
export const dot = (a: Q, b: Q): number => from(a).dot(b);
export const norm = (a: Q): number => from(a).norm();

/** Hamilton product a·b (i j = k, j i = −k): rotates by b first, then by a (slide 54). */
export const mul = (a: Q, b: Q): Q => from(a).mul(b);

/** q⁻¹ = q̄ / |q|² (slide 48); undefined for 0. */
export const inv = (a: Q): Q | undefined => attempt(() => from(a).inverse());

/** q / |q|; undefined for 0. */
export const normalize = (a: Q): Q | undefined => attempt(() => from(a).normalize());

/** exp(q) = e^w (cos|v| + v̂ sin|v|); a non-finite result is left for the evaluator to report. */
export const exp = (a: Q): Q => attempt(() => from(a).exp()) ?? q(NaN, NaN, NaN, Infinity);

/**
 * log(q) = ln|q| + v̂ atan2(|v|, w); undefined for 0 and for negative reals, whose axis is not
 * unique (src/math picks i there, but a student's expression should not get a silent choice).
 */
export function log(a: Q): Q | undefined {
  if (isReal(a) && a.w < 0) return undefined;
  return attempt(() => from(a).log());
}

/** The rotation by `angleRad` about a unit axis: (sin(α/2) â, cos(α/2)) (slide 55). */
export const fromAxisAngle = (axis: { x: number; y: number; z: number }, angleRad: number): Q =>
  Quaternion.fromAxisAngle(axis, angleRad);

/** Angle (radians, in [0, π]) and unit axis of the rotation of a non-zero quaternion (identity: +Y, 0). */
export function toAxisAngle(a: Q): { axis: { x: number; y: number; z: number }; angle: number } {
  let result: { axis: { x: number; y: number; z: number }; angle: number } | undefined;
  try {
    result = from(a).toAxisAngle();
  } catch {
    result = undefined; // zero or non-finite: treated as no rotation
  }
  if (!result || result.angle === 0) return { axis: { x: 0, y: 1, z: 0 }, angle: 0 };
  return result;
}

/** The angle between the rotations of two non-zero quaternions, in radians (q and −q are the same). */
export function rotationAngleBetween(a: Q, b: Q): number {
  if (norm(a) === 0 || norm(b) === 0) return Math.PI;
  return from(a).angleTo(b);
}

/** True if all components are finite numbers. */
export const isFinite = (a: Q): boolean => Number.isFinite(a.x) && Number.isFinite(a.y) && Number.isFinite(a.z) && Number.isFinite(a.w);
