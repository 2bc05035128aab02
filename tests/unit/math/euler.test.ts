import fc from 'fast-check';
import * as THREE from 'three';
import { describe, expect, test } from 'vitest';
import { EULER_SEQUENCES, GIMBAL_LOCK_TOLERANCE_RAD, gimbalLockMiddleAngle, isEulerSequence, isIntrinsic, isProperEuler, Quaternion, Vec3, type EulerSequence } from '../../../src/math';
import '../matchers';
import { angle, real, RUNS, unitQuat } from './arbitraries';

const AXES: Record<string, Vec3> = { x: new Vec3(1, 0, 0), y: new Vec3(0, 1, 0), z: new Vec3(0, 0, 1) };
const elementary = (letter: string, a: number): Quaternion => Quaternion.fromAxisAngle(AXES[letter.toLowerCase()], a);

/** The definition: intrinsic 'ABC' = R_A(a)·R_B(b)·R_C(c); extrinsic 'abc' = R_c(c)·R_b(b)·R_a(a) (SciPy). */
function byDefinition(angles: [number, number, number], seq: EulerSequence): Quaternion {
  const [qa, qb, qc] = [0, 1, 2].map((n) => elementary(seq[n], angles[n]));
  return isIntrinsic(seq) ? qa.mul(qb).mul(qc) : qc.mul(qb).mul(qa);
}

const seqArb = fc.constantFrom(...EULER_SEQUENCES);
const anglesArb = fc.tuple(angle, angle, angle);
const opts = { numRuns: RUNS };

describe('the 24 sequences', () => {
  test('are all listed once: 12 intrinsic and 12 extrinsic, 12 proper and 12 Tait–Bryan', () => {
    expect(new Set(EULER_SEQUENCES).size).toBe(24);
    expect(EULER_SEQUENCES.filter(isIntrinsic)).toHaveLength(12);
    expect(EULER_SEQUENCES.filter(isProperEuler)).toHaveLength(12);
    expect(EULER_SEQUENCES.every((s) => isEulerSequence(s))).toBe(true);
    expect(isProperEuler('ZXZ')).toBe(true);
    expect(isProperEuler('XYZ')).toBe(false);
    expect(isIntrinsic('xyz')).toBe(false);
    expect(gimbalLockMiddleAngle('ZYX')).toBe(Math.PI / 2);
    expect(gimbalLockMiddleAngle('zxz')).toBe(0);
  });

  test.each(['XYY', 'xYz', 'ABC', 'XY', '', 'XYZX'])('%j is not a sequence and is rejected with a message', (s) => {
    expect(isEulerSequence(s)).toBe(false);
    expect(() => Quaternion.fromEuler([0, 0, 0], s as EulerSequence)).toThrow(/Unknown Euler sequence/);
    expect(() => Quaternion.identity().toEuler(s as EulerSequence)).toThrow(RangeError);
  });

  test('bad angles are rejected', () => {
    expect(() => Quaternion.fromEuler([0, NaN, 0], 'XYZ')).toThrow(/finite/);
    expect(() => Quaternion.fromEuler([0, 0, Infinity], 'XYZ')).toThrow(RangeError);
    expect(() => Quaternion.fromEuler([0, 0] as unknown as [number, number, number], 'XYZ')).toThrow(TypeError);
    expect(() => new Quaternion(0, 0, 0, 0).toEuler('XYZ')).toThrow(/non-zero/);
  });
});

describe('fromEuler', () => {
  test('is the product of the three axis rotations, intrinsic A·B·C and extrinsic c·b·a (SciPy)', () => {
    fc.assert(fc.property(seqArb, anglesArb, (seq, a) => {
      const q = Quaternion.fromEuler(a, seq);
      expect(q).toBeUnitQuaternion(1e-15);
      expect(q).toEqualRotation(byDefinition(a, seq), 1e-15);
    }), opts);
  });

  test('intrinsic Tait–Bryan orders match three.js Euler orders of the same name', () => {
    const orders = ['XYZ', 'XZY', 'YXZ', 'YZX', 'ZXY', 'ZYX'] as const;
    fc.assert(fc.property(fc.constantFrom(...orders), anglesArb, (order, [a, b, c]) => {
      // three.js keeps the angles by axis (Euler.x is always about X); here they follow the sequence's letters.
      const byAxis: Record<string, number> = { [order[0]]: a, [order[1]]: b, [order[2]]: c };
      const t = new THREE.Quaternion().setFromEuler(new THREE.Euler(byAxis.X, byAxis.Y, byAxis.Z, order));
      expect(Quaternion.fromEuler([a, b, c], order)).toEqualRotation(t, 1e-15);
    }), opts);
  });

  test('an extrinsic sequence is the reversed intrinsic one with reversed angles', () => {
    fc.assert(fc.property(seqArb, anglesArb, (seq, [a, b, c]) => {
      const reversed = [...seq].reverse().join('');
      const other = (isIntrinsic(seq) ? reversed.toLowerCase() : reversed.toUpperCase()) as EulerSequence;
      expect(Quaternion.fromEuler([a, b, c], seq)).toEqualRotation(Quaternion.fromEuler([c, b, a], other), 1e-15);
    }), opts);
  });

  test('known values: a yaw of 90° to the left, and the turnabout as ZXZ', () => {
    expect(Quaternion.fromEuler([0, Math.PI / 2, 0], 'XYZ')).toEqualRotation(new Quaternion(0, Math.SQRT1_2, 0, Math.SQRT1_2), 2.3e-16);
    expect(Quaternion.fromEuler([Math.PI / 2, 0, 0], 'yxz')).toEqualRotation(new Quaternion(0, Math.SQRT1_2, 0, Math.SQRT1_2), 2.3e-16);
    // Rz(90°)·Rx(180°)·Rz(−90°) is the half turn about Rz(90°)·x = y: the turnabout.
    expect(Quaternion.fromEuler([Math.PI / 2, Math.PI, -Math.PI / 2], 'ZXZ')).toEqualRotation(new Quaternion(0, 1, 0, 0), 1e-15);
  });
});

describe('toEuler (Bernardes–Viollet)', () => {
  test('round-trips every rotation in all 24 sequences', () => {
    fc.assert(fc.property(seqArb, unitQuat, (seq, q) => {
      const { angles } = q.toEuler(seq);
      expect(Quaternion.fromEuler(angles, seq)).toEqualRotation(q, 1e-15);
    }), opts);
  });

  test('returns angles in SciPy’s ranges: first and third in (−π, π], middle in [−π/2, π/2] or [0, π]', () => {
    fc.assert(fc.property(seqArb, unitQuat, (seq, q) => {
      const [a, b, c] = q.toEuler(seq).angles;
      for (const v of [a, c]) {
        expect(v).toBeGreaterThan(-Math.PI);
        expect(v).toBeLessThanOrEqual(Math.PI);
      }
      if (isProperEuler(seq)) {
        expect(b).toBeGreaterThanOrEqual(0);
        expect(b).toBeLessThanOrEqual(Math.PI);
      } else {
        expect(b).toBeGreaterThanOrEqual(-Math.PI / 2);
        expect(b).toBeLessThanOrEqual(Math.PI / 2);
      }
    }), opts);
  });

  test('gives back the angles themselves when they are in range and away from gimbal lock', () => {
    fc.assert(fc.property(seqArb, real(-3.1, 3.1), real(0.01, 1.5), real(-3.1, 3.1), fc.boolean(), (seq, a, m, c, negMid) => {
      const b = isProperEuler(seq) ? (negMid ? Math.PI - m : m) : negMid ? -m : m;
      const e = Quaternion.fromEuler([a, b, c], seq).toEuler(seq);
      expect(e.gimbalLock).toBe(false);
      expect(e.angles[0]).toBeCloseTo(a, 12);
      expect(e.angles[1]).toBeCloseTo(b, 12);
      expect(e.angles[2]).toBeCloseTo(c, 12);
    }), opts);
  });

  test('at gimbal lock: gimbalLock is true, the third angle is 0 and the angles reproduce the rotation exactly', () => {
    fc.assert(fc.property(seqArb, real(-3, 3), real(-3, 3), fc.boolean(), (seq, a, c, other) => {
      const lock = isProperEuler(seq) ? (other ? Math.PI : 0) : other ? -Math.PI / 2 : Math.PI / 2;
      const q = Quaternion.fromEuler([a, lock, c], seq);
      const e = q.toEuler(seq);
      expect(e.gimbalLock).toBe(true);
      expect(e.angles[2]).toBe(0);
      expect(e.angles[1]).toBeCloseTo(lock, 7);
      expect(Quaternion.fromEuler(e.angles, seq)).toEqualRotation(q, 1e-15);
    }), opts);
  });

  test('the gimbal-locked first angle carries the sum or difference of first and third (XYZ at pitch ±90°)', () => {
    expect(Quaternion.fromEuler([0.3, Math.PI / 2, 0.2], 'XYZ').toEuler('XYZ').angles[0]).toBeCloseTo(0.5, 14);
    expect(Quaternion.fromEuler([0.3, -Math.PI / 2, 0.2], 'XYZ').toEuler('XYZ').angles[0]).toBeCloseTo(0.1, 14);
    expect(Quaternion.fromEuler([0.3, 0, 0.2], 'ZXZ').toEuler('ZXZ').angles[0]).toBeCloseTo(0.5, 14);
  });

  test('near gimbal lock (within the tolerance) reports it and still reproduces the rotation exactly', () => {
    fc.assert(fc.property(seqArb, real(-3, 3), real(-3, 3), fc.double({ min: -0.9 * GIMBAL_LOCK_TOLERANCE_RAD, max: 0.9 * GIMBAL_LOCK_TOLERANCE_RAD, noNaN: true }), (seq, a, c, d) => {
      const lock = isProperEuler(seq) ? Math.abs(d) : Math.PI / 2 - Math.abs(d);
      const q = Quaternion.fromEuler([a, lock, c], seq);
      const e = q.toEuler(seq);
      expect(e.gimbalLock).toBe(true);
      expect(Quaternion.fromEuler(e.angles, seq)).toEqualRotation(q, 1e-15);
    }), opts);
  });

  test('just outside the tolerance is not gimbal lock', () => {
    for (const seq of EULER_SEQUENCES) {
      const mid = isProperEuler(seq) ? 3 * GIMBAL_LOCK_TOLERANCE_RAD : Math.PI / 2 - 3 * GIMBAL_LOCK_TOLERANCE_RAD;
      expect(Quaternion.fromEuler([0.1, mid, 0.2], seq).toEuler(seq).gimbalLock).toBe(false);
    }
  });

  test('accepts any non-zero scale of q, including tiny and huge', () => {
    fc.assert(fc.property(seqArb, unitQuat, fc.integer({ min: -320, max: 300 }), (seq, q, e) => {
      const s = q.scale(10 ** e); // may be subnormal: compare with its own direction
      if (s.x === 0 && s.y === 0 && s.z === 0 && s.w === 0) return;
      expect(Quaternion.fromEuler(s.toEuler(seq).angles, seq)).toEqualRotation(s.normalize(), 1e-15);
    }), { numRuns: 1000 });
  });
});
