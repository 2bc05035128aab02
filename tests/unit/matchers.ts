// Custom Vitest matchers with a tolerance, in the manner of gl-matrix's test suite.
// Registered for every unit test by tests/unit/setup.ts; importing this file again is harmless.
import { expect } from 'vitest';

interface QuatLike { x: number; y: number; z: number; w: number }
interface VecLike { x: number; y: number; z: number }

/** Default tolerance: a few hundred ulps of 1, far below anything a student could see. */
export const DEFAULT_EPS = 1e-12;

function isQuat(v: unknown): v is QuatLike {
  return typeof v === 'object' && v !== null && ['x', 'y', 'z', 'w'].every((k) => typeof (v as Record<string, unknown>)[k] === 'number');
}
function isVec(v: unknown): v is VecLike {
  return typeof v === 'object' && v !== null && ['x', 'y', 'z'].every((k) => typeof (v as Record<string, unknown>)[k] === 'number');
}
const q4 = (q: QuatLike): string => `(x ${q.x}, y ${q.y}, z ${q.z}, w ${q.w})`;
const v3 = (v: VecLike): string => `(${v.x}, ${v.y}, ${v.z})`;

/** Largest component difference between a and s·b. */
function maxDiff(a: QuatLike, b: QuatLike, s: number): number {
  return Math.max(Math.abs(a.x - s * b.x), Math.abs(a.y - s * b.y), Math.abs(a.z - s * b.z), Math.abs(a.w - s * b.w));
}

/** How far apart two quaternions are as rotations: the smaller of max|a − b| and max|a + b| (q and −q agree, slide 57). */
export function rotationDistance(a: QuatLike, b: QuatLike): number {
  return Math.min(maxDiff(a, b, 1), maxDiff(a, b, -1));
}

/** The result of a "within eps" matcher: pass when the largest difference d is at most eps, printed with `show`. */
function within<T>(d: number, eps: number, received: T, expected: T, show: (v: T) => string) {
  const pass = d <= eps;
  return {
    pass,
    message: () => `expected ${show(received)} ${pass ? 'not ' : ''}to equal ${show(expected)} within ${eps}; largest difference ${d}`,
    actual: received,
    expected,
  };
}

expect.extend({
  /** The received quaternion is the expected rotation within eps per component, as q or as −q. */
  toEqualRotation(received: unknown, expected: QuatLike, eps: number = DEFAULT_EPS) {
    if (!isQuat(received) || !isQuat(expected)) {
      return { pass: false, message: () => `toEqualRotation: expected two {x, y, z, w} objects, got ${String(received)} and ${String(expected)}` };
    }
    const d = rotationDistance(received, expected);
    const pass = d <= eps;
    return {
      pass,
      message: () =>
        `expected ${q4(received)} ${pass ? 'not ' : ''}to be the rotation ${q4(expected)} (or its negative) within ${eps}; ` +
        `largest component difference ${d}`,
      actual: received,
      expected,
    };
  },
  /** The received quaternion equals the expected one within eps per component (sign matters). */
  toEqualQuaternion(received: unknown, expected: QuatLike, eps: number = DEFAULT_EPS) {
    if (!isQuat(received) || !isQuat(expected)) {
      return { pass: false, message: () => 'toEqualQuaternion: expected two {x, y, z, w} objects' };
    }
    const d = maxDiff(received, expected, 1);
    return within(d, eps, received, expected, q4);
  },
  /** The received vector equals the expected one within eps per component. */
  toEqualVec3(received: unknown, expected: VecLike, eps: number = DEFAULT_EPS) {
    if (!isVec(received) || !isVec(expected)) {
      return { pass: false, message: () => 'toEqualVec3: expected two {x, y, z} objects' };
    }
    const d = Math.max(Math.abs(received.x - expected.x), Math.abs(received.y - expected.y), Math.abs(received.z - expected.z));
    return within(d, eps, received, expected, v3);
  },
  /** The received quaternion has norm 1 within eps. */
  toBeUnitQuaternion(received: unknown, eps: number = 1e-15) {
    if (!isQuat(received)) return { pass: false, message: () => 'toBeUnitQuaternion: expected an {x, y, z, w} object' };
    const n = Math.sqrt(received.x ** 2 + received.y ** 2 + received.z ** 2 + received.w ** 2);
    const pass = Math.abs(n - 1) <= eps;
    return { pass, message: () => `expected ${q4(received)} ${pass ? 'not ' : ''}to be unit within ${eps}; norm − 1 = ${n - 1}` };
  },
});

interface RotationMatchers<R = unknown> {
  /** Same rotation within eps per component, accepting q or −q (slides 56–57). */
  toEqualRotation(expected: QuatLike, eps?: number): R;
  /** Same quaternion within eps per component (the sign matters). */
  toEqualQuaternion(expected: QuatLike, eps?: number): R;
  /** Same vector within eps per component. */
  toEqualVec3(expected: VecLike, eps?: number): R;
  /** Norm 1 within eps (default 1e-15). */
  toBeUnitQuaternion(eps?: number): R;
}

declare module 'vitest' {
  // eslint-disable-next-line @typescript-eslint/no-explicit-any
  interface Matchers<T = any> extends RotationMatchers<T> {}
}
