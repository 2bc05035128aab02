import fc from 'fast-check';
import { describe, expect, test } from 'vitest';
import { antipodalInverse, inverseStereographic, lerp, Quaternion, slerp, stereographic, Vec3 } from '../../../src/math';
import '../matchers';
import { real, RUNS, unitQuat, unitVec } from './arbitraries';

const opts = { numRuns: RUNS };
/** Unit quaternions kept a little away from the pole −1 (there the projection is at infinity). */
const awayFromPole = unitQuat.filter((q) => q.w > -1 + 1e-6);

describe('stereographic projection of S³ from −1', () => {
  test('1 projects to the origin; −1 is the pole and throws', () => {
    expect(stereographic(Quaternion.identity())).toEqualVec3(Vec3.zero(), 0);
    expect(() => stereographic(new Quaternion(0, 0, 0, -1))).toThrow(/pole/);
    expect(() => stereographic(new Quaternion(Number.NaN, 0, 0, 1))).toThrow(RangeError);
  });

  test('pure unit quaternions (the half turns) stay on the unit sphere', () => {
    fc.assert(fc.property(unitVec, (u) => {
      const p = stereographic(Quaternion.pure(u));
      expect(p).toEqualVec3(u, 1e-15);
    }), opts);
  });

  test('the turn by α about â lands on tan(α/4)·â: the axis is the direction, the angle the distance', () => {
    fc.assert(fc.property(unitVec, real(-1.9 * Math.PI, 1.9 * Math.PI), (axis, alpha) => {
      const p = stereographic(Quaternion.fromAxisAngle(axis, alpha));
      expect(p).toEqualVec3(axis.scale(Math.tan(alpha / 4)), 1e-12 * (1 + Math.tan(alpha / 4) ** 2));
    }), opts);
  });

  test('w > 0 lands inside the unit ball, w < 0 outside', () => {
    fc.assert(fc.property(awayFromPole, (q) => {
      const r = stereographic(q).length();
      if (q.w > 1e-9) expect(r).toBeLessThan(1);
      if (q.w < -1e-9) expect(r).toBeGreaterThan(1);
    }), opts);
  });

  test('q and −q land on antipodal-inverse points: p(−q) = −p(q)/|p(q)|²', () => {
    fc.assert(fc.property(awayFromPole.filter((q) => q.w < 1 - 1e-6), (q) => {
      const p = stereographic(q);
      const pMinus = stereographic(q.neg());
      expect(antipodalInverse(p)).toEqualVec3(pMinus, 1e-9 * Math.max(1, pMinus.length()));
      // Opposite directions, inverse distances.
      expect(p.length() * pMinus.length()).toBeCloseTo(1, 9);
      if (p.length() > 1e-6) expect(p.normalize().dot(pMinus.normalize())).toBeCloseTo(-1, 9);
    }), opts);
  });

  test('−q of a q near 1 lands at the right huge distance (no cancellation near the pole)', () => {
    const q = Quaternion.fromAxisAngle(new Vec3(0, 1, 0), 1e-6);
    const far = stereographic(q.neg());
    expect(far.length()).toBeCloseTo(1 / Math.tan(1e-6 / 4), -3);
    expect(far.length() / (4 / 1e-6)).toBeCloseTo(1, 9);
  });

  test('inverseStereographic undoes it, also for far points', () => {
    fc.assert(fc.property(awayFromPole, (q) => {
      expect(inverseStereographic(stereographic(q))).toEqualQuaternion(q, 1e-9);
    }), opts);
    expect(inverseStereographic(Vec3.zero())).toEqualQuaternion(Quaternion.identity(), 0);
    const far = inverseStereographic(new Vec3(1e200, 0, 0));
    expect(far.w).toBeCloseTo(-1, 12);
    expect(far.isUnit()).toBe(true);
    expect(() => inverseStereographic(new Vec3(Infinity, 0, 0))).toThrow(RangeError);
  });

  test('great circles through 1 and −1 are straight lines through the origin', () => {
    fc.assert(fc.property(unitVec, real(0.1, 6), real(0.1, 6), (axis, a, b) => {
      const pa = stereographic(Quaternion.fromAxisAngle(axis, a));
      const pb = stereographic(Quaternion.fromAxisAngle(axis, b));
      expect(pa.cross(pb).length()).toBeLessThan(1e-9 * (1 + pa.length() * pb.length()));
    }), opts);
  });

  test('a chord of R⁴ projects to a straight segment; the SLERP arc between the same ends does not', () => {
    const a = Quaternion.fromAxisAngle(new Vec3(1, 0, 0), (150 * Math.PI) / 180);
    const b = Quaternion.fromAxisAngle(new Vec3(0, 0, 1), (150 * Math.PI) / 180);
    const pa = stereographic(a), pb = stereographic(b);
    const direction = pb.sub(pa).normalize();
    for (const t of [0.1, 0.25, 0.5, 0.8]) {
      const chord = stereographic(lerp(a, b, t));
      // On the segment: no part across the line from pa to pb.
      const across = chord.sub(pa).sub(direction.scale(chord.sub(pa).dot(direction)));
      expect(across.length()).toBeLessThan(1e-12);
      const arc = stereographic(slerp(a, b, t));
      expect(arc.sub(chord).length()).toBeGreaterThan(0.05);
    }
    expect(stereographic(lerp(a, b, 0))).toEqualVec3(pa, 1e-15);
    expect(stereographic(lerp(a, b, 1))).toEqualVec3(pb, 1e-15);
  });

  test('antipodalInverse refuses the origin', () => {
    expect(() => antipodalInverse(Vec3.zero())).toThrow(RangeError);
    expect(antipodalInverse(new Vec3(2, 0, 0))).toEqualVec3(new Vec3(-0.5, 0, 0), 0);
  });
});
