import fc from 'fast-check';
import { describe, expect, test } from 'vitest';
import { lerp, nlerp, Quaternion, slerp, slerpAngle, slerpInto, Vec3 } from '../../../src/math';
import '../matchers';
import { real, RUNS, unitQuat, unitVec } from './arbitraries';

const Y = new Vec3(0, 1, 0);
const opts = { numRuns: RUNS };
const tArb = real(0, 1);

describe('slerp (slide 58)', () => {
  test('hits its endpoints: a at t = 0, b (or −b on the shortest path) at t = 1', () => {
    fc.assert(fc.property(unitQuat, unitQuat, (a, b) => {
      expect(slerp(a, b, 0)).toEqualQuaternion(a, 1e-15);
      expect(slerp(a, b, 1)).toEqualRotation(b, 1e-15);
      expect(slerp(a, b, 1, { shortestPath: false })).toEqualQuaternion(b, 1e-15);
    }), opts);
  });

  test('keeps unit length, also when extrapolating', () => {
    fc.assert(fc.property(unitQuat, unitQuat, real(-2, 3), (a, b, t) => {
      expect(slerp(a, b, t)).toBeUnitQuaternion(1e-15);
      expect(slerp(a, b, t, { shortestPath: false })).toBeUnitQuaternion(1e-15);
    }), opts);
  });

  test('turns at constant angular speed: the angle from a at t is t times the whole angle', () => {
    fc.assert(fc.property(unitQuat, unitQuat, tArb, tArb, (a, b, t1, t2) => {
      const total = a.angleTo(b);
      expect(a.angleTo(slerp(a, b, t1))).toBeCloseTo(t1 * total, 13);
      expect(slerp(a, b, t1).angleTo(slerp(a, b, t2))).toBeCloseTo(Math.abs(t1 - t2) * total, 13);
    }), opts);
  });

  test('takes the shortest path by default (flip b when a·b < 0) and the long way without it', () => {
    fc.assert(fc.property(unitQuat, unitQuat, tArb, (a, b, t) => {
      // At a·b = 0 both ways are equally short (a 180° turn) and either is right: no single answer to check.
      fc.pre(Math.abs(a.dot(b)) > 1e-12);
      const near = a.dot(b) >= 0 ? b : b.neg();
      const far = near.neg();
      expect(slerp(a, far, t)).toEqualQuaternion(slerp(a, near, t), 1e-15);
      expect(slerpAngle(a, far)).toBeLessThanOrEqual(Math.PI + 1e-15);
      expect(slerpAngle(a, far, { shortestPath: false })).toBeCloseTo(2 * Math.PI - slerpAngle(a, far), 13);
    }), opts);
    const a = Quaternion.identity();
    const b = Quaternion.fromAxisAngle(Y, Math.PI / 2).neg(); // same rotation as +90°, opposite sign
    expect(slerp(a, b, 0.5)).toEqualRotation(Quaternion.fromAxisAngle(Y, Math.PI / 4), 1e-15);
    // The long way round: 270° the other way (about −Y), half of it is 135° about −Y.
    expect(slerp(a, b, 0.5, { shortestPath: false })).toEqualRotation(Quaternion.fromAxisAngle(Y, Math.PI / 4 - Math.PI), 1e-15);
  });

  test('is exact for nearly equal inputs (no switch to lerp)', () => {
    fc.assert(fc.property(unitQuat, unitVec, fc.double({ min: 1e-14, max: 1e-2, noNaN: true }), tArb, (a, axis, theta, t) => {
      const b = Quaternion.fromAxisAngle(axis, theta).mul(a);
      const s = slerp(a, b, t);
      expect(s).toBeUnitQuaternion(1e-15);
      expect(s).toEqualRotation(Quaternion.fromAxisAngle(axis, t * theta).mul(a), 1e-15);
    }), opts);
    const a = Quaternion.identity();
    expect(slerp(a, a, 0.3)).toEqualQuaternion(a, 0);
  });

  test('extrapolates along the same great circle', () => {
    fc.assert(fc.property(unitVec, real(-1, 1), real(-3, 3), (axis, theta, t) => {
      const a = Quaternion.identity();
      const b = Quaternion.fromAxisAngle(axis, theta);
      expect(slerp(a, b, t)).toEqualRotation(Quaternion.fromAxisAngle(axis, t * theta), 1e-14);
    }), opts);
  });

  test('b = −a without the shortest path turns a full 360° without NaN', () => {
    fc.assert(fc.property(unitQuat, tArb, (a, t) => {
      const s = slerp(a, a.neg(), t, { shortestPath: false });
      expect(s).toBeUnitQuaternion(1e-15);
      expect(a.angleTo(s)).toBeCloseTo(Math.min(2 * Math.PI * t, 2 * Math.PI * (1 - t)), 12);
    }), opts);
    expect(slerp(Quaternion.identity(), Quaternion.identity().neg(), 1, { shortestPath: false })).toEqualQuaternion(Quaternion.identity().neg(), 1e-15);
  });

  test('slerpInto agrees with slerp and may alias its inputs', () => {
    fc.assert(fc.property(unitQuat, unitQuat, real(-1, 2), fc.boolean(), (a, b, t, sp) => {
      const v = slerp(a, b, t, { shortestPath: sp });
      expect(slerpInto(new Quaternion(), a, b, t, sp)).toEqualQuaternion(v, 0);
      expect(slerpInto(a.clone(), a, b, t, sp)).toEqualQuaternion(v, 0);
    }), { numRuns: 1000 });
    const a = Quaternion.identity(), b = Quaternion.fromAxisAngle(Y, 1);
    const expected = slerp(a, b, 0.25);
    expect(slerpInto(a, a, b, 0.25)).toEqualQuaternion(expected, 0);
  });

  test('rejects a non-finite t', () => {
    const a = Quaternion.identity();
    expect(() => slerp(a, a, NaN)).toThrow(/t must be a finite number/);
    expect(() => nlerp(a, a, Infinity)).toThrow(RangeError);
    expect(() => lerp(a, a, NaN)).toThrow(RangeError);
  });
});

describe('nlerp and lerp (slide 58)', () => {
  test('nlerp and slerp agree at t = ½ and differ elsewhere', () => {
    fc.assert(fc.property(unitQuat, unitQuat, real(0.05, 0.45), (a, b, t) => {
      expect(nlerp(a, b, 0.5)).toEqualQuaternion(slerp(a, b, 0.5), 1e-15);
      if (a.angleTo(b) > 0.5) {
        // NLERP is slower near the ends: behind slerp before ½.
        expect(a.angleTo(nlerp(a, b, t))).toBeLessThan(a.angleTo(slerp(a, b, t)) - 1e-6);
        expect(nlerp(a, b, t).equalsRotation(slerp(a, b, t), 1e-6)).toBe(false);
      }
    }), opts);
  });

  test('nlerp is unit and on the same path as slerp, with its endpoints', () => {
    fc.assert(fc.property(unitQuat, unitQuat, tArb, (a, b, t) => {
      const n = nlerp(a, b, t);
      expect(n).toBeUnitQuaternion(1e-15);
      expect(nlerp(a, b, 0)).toEqualQuaternion(a, 1e-15);
      expect(nlerp(a, b, 1)).toEqualRotation(b, 1e-15);
      // n lies on the arc: its angle to a plus its angle to b is the whole angle.
      expect(a.angleTo(n) + n.angleTo(b)).toBeCloseTo(a.angleTo(b), 12);
    }), opts);
  });

  test('nlerp through 0 is an error, not NaN', () => {
    const a = Quaternion.identity();
    expect(() => nlerp(a, a.neg(), 0.5, { shortestPath: false })).toThrow(/opposite/);
    expect(nlerp(a, a.neg(), 0.5)).toEqualRotation(a, 0);
  });

  test('lerp loses normality in between (slide 58) and hits its endpoints exactly', () => {
    const a = Quaternion.identity();
    const turnabout = Quaternion.fromAxisAngle(Y, Math.PI);
    expect(lerp(a, turnabout, 0.5).norm()).toBeCloseTo(Math.SQRT1_2, 15);
    fc.assert(fc.property(unitQuat, unitQuat, tArb, (p, q, t) => {
      expect(lerp(p, q, 0)).toEqualQuaternion(p, 0);
      expect(lerp(p, q, 1)).toEqualQuaternion(q, 0);
      expect(lerp(p, q, t).norm()).toBeLessThanOrEqual(1 + 1e-15);
    }), opts);
  });

  test('slide 59: 45° left from the identity and 90° left, by NLERP or SLERP', () => {
    const left90 = Quaternion.fromAxisAngle(Y, Math.PI / 2);
    const left45 = Quaternion.fromAxisAngle(Y, Math.PI / 4);
    expect(nlerp(Quaternion.identity(), left90, 0.5)).toEqualQuaternion(left45, 2.3e-16);
    expect(slerp(Quaternion.identity(), left90, 0.5)).toEqualQuaternion(left45, 2.3e-16);
    expect(Quaternion.fromAxisAngle(Y, 0.6)).toEqualRotation(slerp(Quaternion.identity(), left90, 0.6 / (Math.PI / 2)), 1e-15);
  });
});

describe('slerpAngle', () => {
  test('is the rotation angle swept from a to b', () => {
    fc.assert(fc.property(unitQuat, unitQuat, (a, b) => {
      expect(slerpAngle(a, b)).toBeCloseTo(a.angleTo(b), 13);
    }), opts);
    expect(slerpAngle(Quaternion.identity(), Quaternion.fromAxisAngle(Y, 1))).toBeCloseTo(1, 15);
  });
});
