// No NaN from any finite input that the API accepts; invalid input gets a RangeError/TypeError instead.
// Inputs range over magnitudes 1e-300…1e150 (beyond that, products of two components overflow to
// ±Infinity, as in any double-precision library), including zeros and subnormals.
import fc from 'fast-check';
import { expect, test } from 'vitest';
import {
  Complex,
  EULER_SEQUENCES,
  lerp,
  Mat3,
  nlerp,
  Quaternion,
  slerp,
  slerpAngle,
  Vec3,
} from '../../../src/math';
import { RUNS } from './arbitraries';

const mag = fc.oneof(
  fc.constant(0),
  fc.tuple(fc.double({ min: -1, max: 1, noNaN: true }), fc.integer({ min: -300, max: 150 })).map(([m, e]) => m * 10 ** e),
  fc.double({ min: -2, max: 2, noNaN: true }),
);
const v3 = fc.tuple(mag, mag, mag).map(([x, y, z]) => new Vec3(x, y, z));
const q4 = fc.tuple(mag, mag, mag, mag).map(([x, y, z, w]) => new Quaternion(x, y, z, w));
const small = fc.double({ min: -20, max: 20, noNaN: true });

const finite = (v: unknown): boolean => {
  if (typeof v === 'number') return Number.isFinite(v);
  if (typeof v === 'boolean') return true;
  if (Array.isArray(v)) return v.every(finite);
  if (v && typeof v === 'object') return Object.values(v).every(finite);
  return true;
};

/** Calls f; it must return something without NaN/Infinity, or throw a RangeError or TypeError. */
function noNaN(label: string, f: () => unknown): void {
  let r: unknown;
  try {
    r = f();
  } catch (e) {
    if (e instanceof RangeError || e instanceof TypeError) {
      expect((e as Error).message.length).toBeGreaterThan(10);
      return;
    }
    throw e;
  }
  if (!finite(r)) throw new Error(`${label} returned a non-finite result: ${JSON.stringify(r)}`);
}

test('quaternion conversions and rotations never return NaN for finite input', () => {
  fc.assert(fc.property(q4, v3, fc.constantFrom(...EULER_SEQUENCES), (q, v, seq) => {
    noNaN('normalize', () => q.normalize());
    noNaN('inverse', () => q.inverse());
    noNaN('toAxisAngle', () => q.toAxisAngle());
    noNaN('toRotationVector', () => q.toRotationVector());
    noNaN('toEuler', () => q.toEuler(seq));
    noNaN('toMatrix3', () => q.toMatrix3());
    noNaN('axisX', () => q.axisX());
    noNaN('axisY', () => q.axisY());
    noNaN('axisZ', () => q.axisZ());
    noNaN('log', () => q.log());
    noNaN('angleTo', () => q.angleTo(Quaternion.identity()));
    noNaN('rotate (normalized)', () => q.normalize().rotate(v));
    noNaN('fromAxisAngle', () => Quaternion.fromAxisAngle(v, q.w));
    noNaN('fromRotationVector', () => Quaternion.fromRotationVector(v));
    noNaN('fromUnitVectors', () => Quaternion.fromUnitVectors(v, q.vector()));
    noNaN('lookRotation', () => Quaternion.lookRotation(v, q.vector()));
    noNaN('Vec3.normalize', () => v.normalize());
    noNaN('Vec3.angleTo', () => v.angleTo(q.vector()));
    noNaN('Vec3.length', () => v.length());
  }), { numRuns: RUNS });
});

test('Euler, exp, pow and interpolation never return NaN for finite input', () => {
  fc.assert(fc.property(fc.tuple(mag, mag, mag), fc.constantFrom(...EULER_SEQUENCES), small, fc.tuple(small, small, small, small), (angles, seq, t, [x, y, z, w]) => {
    noNaN('fromEuler', () => Quaternion.fromEuler(angles, seq));
    const p = new Quaternion(x, y, z, w);
    noNaN('exp', () => p.exp());
    noNaN('pow', () => p.pow(t));
    const a = Quaternion.fromEuler([x, y, z], 'XYZ'), b = Quaternion.fromEuler([w, x, y], 'zxz');
    noNaN('slerp', () => slerp(a, b, t));
    noNaN('slerp long way', () => slerp(a, b, t, { shortestPath: false }));
    noNaN('slerp opposite', () => slerp(a, a.neg(), t, { shortestPath: false }));
    noNaN('nlerp', () => nlerp(a, b, t));
    noNaN('lerp', () => lerp(a, b, t));
    noNaN('slerpAngle', () => slerpAngle(a, b));
  }), { numRuns: RUNS });
});

test('matrices and complex numbers never return NaN for finite input', () => {
  fc.assert(fc.property(fc.array(mag, { minLength: 9, maxLength: 9 }), mag, mag, (a, re, im) => {
    const m = Mat3.fromArray(a);
    noNaN('orthonormalize', () => m.orthonormalize());
    noNaN('fromMatrix3', () => Quaternion.fromMatrix3(m));
    noNaN('fromMatrix3 of a rotation', () => Quaternion.fromMatrix3(Quaternion.fromEuler([re % 7, im % 7, 1], 'XYZ').toMatrix3()));
    const c = new Complex(re, im);
    noNaN('Complex.inverse', () => c.inverse());
    noNaN('Complex.abs', () => c.abs());
    noNaN('Complex.arg', () => c.arg());
  }), { numRuns: RUNS });
});

test('non-finite input is rejected with an error, not passed on as NaN', () => {
  expect(() => new Quaternion(NaN, 0, 0, 1).toEuler('XYZ')).toThrow(RangeError);
  expect(() => new Quaternion(Infinity, 0, 0, 1).toMatrix3()).toThrow(RangeError);
  expect(() => new Quaternion(0, 0, 0, 0).axisX()).toThrow(/not a rotation/);
  expect(() => Quaternion.fromEuler([NaN, 0, 0], 'ZXZ')).toThrow(RangeError);
  expect(() => Quaternion.fromAxisAngle(new Vec3(1, 0, 0), NaN)).toThrow(RangeError);
  expect(() => slerp(Quaternion.identity(), Quaternion.identity(), Infinity)).toThrow(RangeError);
});
