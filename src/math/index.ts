/**
 * The rotation math of the lecture (slides 40–74): vectors, complex numbers,
 * quaternions, 3×3 matrices, Euler angles and interpolation. No DOM, no
 * three.js, no dependencies. Conventions: DESIGN.md (right-handed, Y up,
 * q = x i + y j + z k + w, Hamilton product, SciPy-style Euler names).
 *
 * @module
 */

export { DEG_PER_RAD, RAD_PER_DEG, degToRad, radToDeg, wrapAngle } from './angle.ts';
export { Complex } from './complex.ts';
export {
  EULER_SEQUENCES,
  GIMBAL_LOCK_TOLERANCE_RAD,
  gimbalLockMiddleAngle,
  isEulerSequence,
  isIntrinsic,
  isProperEuler,
  type EulerAngles,
  type EulerResult,
  type EulerSequence,
  type ExtrinsicEulerSequence,
  type IntrinsicEulerSequence,
} from './euler.ts';
export { lerp, nlerp, slerp, slerpAngle, slerpInto, type InterpolationOptions } from './interpolate.ts';
export { Mat3, ORTHONORMAL_TOLERANCE } from './mat3.ts';
export { Quaternion, type AxisAngle, type QuaternionLike } from './quaternion.ts';
export { antipodalInverse, inverseStereographic, stereographic } from './stereographic.ts';
export { length3, Vec3, type Vec3Like } from './vec3.ts';
export { hashString, mulberry32 } from './random.ts';
