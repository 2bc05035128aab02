import fc from 'fast-check';
import * as THREE from 'three';
import { describe, expect, test } from 'vitest';
import { Mat3, Quaternion, Vec3 } from '../../../src/math';
import '../matchers';
import { angle, nonZeroVec, quat, real, RUNS, unitQuat, unitVec, vec } from './arbitraries';

const X = new Vec3(1, 0, 0);
const Y = new Vec3(0, 1, 0);
const Z = new Vec3(0, 0, 1);
const i = new Quaternion(1, 0, 0, 0);
const j = new Quaternion(0, 1, 0, 0);
const k = new Quaternion(0, 0, 1, 0);
const one = new Quaternion(0, 0, 0, 1);
const SQRT1_2 = Math.SQRT1_2;
const opts = { numRuns: RUNS };

/** Literal q·p·q̄ with p = (v, 0), by two Hamilton products (slide 53). */
const sandwich = (q: Quaternion, v: Vec3): Vec3 => q.mul(Quaternion.pure(v)).mul(q.conjugate()).vector();

describe('known values from the slides', () => {
  test('i j = k and j i = −k: the product is not commutative (slides 48, 51)', () => {
    expect(i.mul(j)).toEqualQuaternion(k, 0);
    expect(j.mul(i)).toEqualQuaternion(k.neg(), 0);
    expect(j.mul(k)).toEqualQuaternion(i, 0);
    expect(k.mul(i)).toEqualQuaternion(j, 0);
  });

  test('i² = j² = k² = −1 and i j k = −1', () => {
    for (const u of [i, j, k]) expect(u.mul(u)).toEqualQuaternion(one.neg(), 0);
    expect(i.mul(j).mul(k)).toEqualQuaternion(one.neg(), 0);
  });

  test('the turnabout (180° about the up vector) is ±j (slide 59)', () => {
    const turnabout = Quaternion.fromAxisAngle(Y, Math.PI);
    expect(turnabout).toEqualRotation(j, 1e-16);
    expect(turnabout).toEqualRotation(j.neg(), 1e-16);
    expect(turnabout.toString()).toBe('j');
    expect(j.neg().toString()).toBe('-j');
  });

  test('the turnabout maps (x, y, z) to (−x, y, −z), by plain quaternion algebra j·p·j̄ (slide 59)', () => {
    const p = new Vec3(1, 2, 3);
    expect(sandwich(j, p)).toEqualVec3(new Vec3(-1, 2, -3), 0);
    expect(j.rotate(p)).toEqualVec3(new Vec3(-1, 2, -3), 0);
  });

  test('the identity rotation is 1, and −1 is the same rotation (slides 57, 59)', () => {
    const p = new Vec3(1, 2, 3);
    expect(Quaternion.identity()).toEqualQuaternion(one, 0);
    expect(Quaternion.identity().toString()).toBe('1');
    expect(one.neg().toString()).toBe('-1');
    expect(one.rotate(p)).toEqualVec3(p, 0);
    expect(one.neg().rotate(p)).toEqualVec3(p, 0);
    expect(one.neg()).toEqualRotation(one, 0);
  });

  test('a turn of 90° to the left is (√2/2)(j + 1) (slide 59)', () => {
    const left = Quaternion.fromAxisAngle(Y, Math.PI / 2);
    expect(left).toEqualQuaternion(new Quaternion(0, SQRT1_2, 0, SQRT1_2), 2.3e-16);
    expect(left.toString()).toBe('0.7071 j + 0.7071');
    // Y up, −Z forward (three.js camera): turning left brings forward to −X.
    expect(left.rotate(new Vec3(0, 0, -1))).toEqualVec3(new Vec3(-1, 0, 0), 1e-15);
  });

  test('45° to the left by interpolating the identity and the 90° left turn (slide 59)', () => {
    const left90 = Quaternion.fromAxisAngle(Y, Math.PI / 2);
    const left45 = Quaternion.fromAxisAngle(Y, Math.PI / 4);
    expect(Quaternion.identity().add(left90).normalize()).toEqualQuaternion(left45, 1e-16); // NLERP at ½ is enough
    expect(left90.pow(0.5)).toEqualQuaternion(left45, 1e-15);
  });

  test('axis −a with angle −α is the same quaternion; α + 360° gives −q (slide 56)', () => {
    const a = new Vec3(1, 2, 3);
    const q = Quaternion.fromAxisAngle(a, 0.7);
    expect(Quaternion.fromAxisAngle(a.neg(), -0.7)).toEqualQuaternion(q, 1e-16);
    expect(Quaternion.fromAxisAngle(a, 0.7 + 2 * Math.PI)).toEqualQuaternion(q.neg(), 1e-15);
  });

  test('flipping the real part or the imaginary part inverts the rotation; flipping both does nothing (slide 57)', () => {
    const q = Quaternion.fromAxisAngle(new Vec3(1, 2, 3), 0.7);
    const p = new Vec3(-1, 0.5, 2);
    const back = q.inverse().rotate(p);
    expect(new Quaternion(q.x, q.y, q.z, -q.w).rotate(p)).toEqualVec3(back, 1e-15);
    expect(q.conjugate().rotate(p)).toEqualVec3(back, 1e-15);
    expect(q.neg().rotate(p)).toEqualVec3(q.rotate(p), 1e-15);
  });

  test('the axis–angle formula (sin(α/2) â, cos(α/2)) (slide 55)', () => {
    const q = Quaternion.fromAxisAngle(new Vec3(0, 0, 2), Math.PI / 3);
    expect(q).toEqualQuaternion(new Quaternion(0, 0, 0.5, Math.sqrt(3) / 2), 2.3e-16);
  });
});

describe('algebra', () => {
  test('|p q| = |p| |q|', () => {
    fc.assert(fc.property(quat, quat, (p, q) => {
      expect(Math.abs(p.mul(q).norm() - p.norm() * q.norm())).toBeLessThanOrEqual(1e-14 * p.norm() * q.norm());
    }), opts);
  });

  test('q q̄ = |q|² (a real number)', () => {
    fc.assert(fc.property(quat, (q) => {
      const n2 = q.normSquared();
      expect(q.mul(q.conjugate())).toEqualQuaternion(new Quaternion(0, 0, 0, n2), 1e-15 * n2);
      expect(q.conjugate().mul(q)).toEqualQuaternion(new Quaternion(0, 0, 0, n2), 1e-15 * n2);
    }), opts);
  });

  test('q q⁻¹ = 1 and the inverse of a unit quaternion is its conjugate (slide 48)', () => {
    fc.assert(fc.property(quat, (q) => {
      expect(q.mul(q.inverse())).toEqualQuaternion(one, 1e-15);
    }), opts);
    fc.assert(fc.property(unitQuat, (q) => {
      expect(q.inverse()).toEqualQuaternion(q.conjugate(), 1e-15);
    }), opts);
  });

  test('the product is associative (slide 54) and the conjugate of a product reverses it', () => {
    fc.assert(fc.property(unitQuat, unitQuat, unitQuat, (a, b, c) => {
      expect(a.mul(b).mul(c)).toEqualQuaternion(a.mul(b.mul(c)), 1e-15);
      expect(a.mul(b).conjugate()).toEqualQuaternion(b.conjugate().mul(a.conjugate()), 1e-15);
    }), opts);
  });

  test('the product follows slide 52: (w⃗, h)(v⃗, d) = (w⃗ d + v⃗ h + w⃗ × v⃗, h d − w⃗ · v⃗)', () => {
    fc.assert(fc.property(quat, quat, (a, b) => {
      const wv = a.vector(), vv = b.vector();
      const vecPart = wv.scale(b.w).add(vv.scale(a.w)).add(wv.cross(vv));
      const real = a.w * b.w - wv.dot(vv);
      const s = a.norm() * b.norm();
      expect(a.mul(b)).toEqualQuaternion(new Quaternion(vecPart.x, vecPart.y, vecPart.z, real), 1e-14 * s);
    }), opts);
  });

  test('add, sub, scale, neg and dot act as on 4D vectors (slide 47)', () => {
    const a = new Quaternion(1, 2, 3, 4), b = new Quaternion(-1, 0.5, 2, 1);
    expect(a.add(b)).toEqualQuaternion(new Quaternion(0, 2.5, 5, 5), 0);
    expect(a.sub(b)).toEqualQuaternion(new Quaternion(2, 1.5, 1, 3), 0);
    expect(a.scale(2)).toEqualQuaternion(new Quaternion(2, 4, 6, 8), 0);
    expect(a.neg()).toEqualQuaternion(new Quaternion(-1, -2, -3, -4), 0);
    expect(a.dot(b)).toBe(-1 + 1 + 6 + 4);
    expect(a.norm()).toBeCloseTo(Math.sqrt(30), 15);
    expect(a.normSquared()).toBe(30);
  });

  test('normalize gives unit length within 1e-15 at every scale, including tiny and huge', () => {
    fc.assert(fc.property(quat, fc.integer({ min: -300, max: 300 }), (q, e) => {
      const n = q.scale(10 ** e).normalize();
      expect(n).toBeUnitQuaternion(1e-15);
      expect(n).toEqualQuaternion(q.normalize(), 1e-15);
    }), opts);
  });

  test('exp and log are inverse, with log’s imaginary part of length in [0, π]', () => {
    fc.assert(fc.property(quat, (q) => {
      const l = q.log();
      expect(l.vector().length()).toBeLessThanOrEqual(Math.PI * (1 + 1e-15));
      expect(l.exp()).toEqualQuaternion(q, 1e-14 * q.norm());
    }), opts);
    fc.assert(fc.property(vec(3), real(-3, 3), (v, w) => {
      const p = new Quaternion(v.x, v.y, v.z, w);
      if (v.length() < Math.PI) expect(p.exp().log()).toEqualQuaternion(p, 1e-13);
    }), opts);
  });

  test('exp of a pure quaternion (θ/2)â is the rotation by θ about â (slide 55), also for tiny θ', () => {
    for (const theta of [1, 1e-3, 1e-5, 1e-9, 1e-20, 0]) {
      const q = Quaternion.pure(new Vec3(0.6, 0, 0.8).scale(theta / 2)).exp();
      expect(q).toEqualQuaternion(Quaternion.fromAxisAngle(new Vec3(0.6, 0, 0.8), theta), 2.3e-16);
      // Relative accuracy of the imaginary part even for tiny θ (the series branch).
      const l = q.log();
      expect(Math.abs(l.vector().length() - theta / 2)).toBeLessThanOrEqual(3e-16 * theta);
    }
  });

  test('log of a negative real quaternion picks the i axis; log(1) = 0', () => {
    expect(new Quaternion(0, 0, 0, -2).log()).toEqualQuaternion(new Quaternion(Math.PI, 0, 0, Math.log(2)), 1e-15);
    expect(one.log()).toEqualQuaternion(new Quaternion(0, 0, 0, 0), 0);
  });

  test('q^t turns by t times the angle about the same axis, for any real t', () => {
    fc.assert(fc.property(unitVec, real(0, Math.PI), real(-3, 3), (a, theta, t) => {
      const q = Quaternion.fromAxisAngle(a, theta);
      expect(q.pow(t)).toEqualRotation(Quaternion.fromAxisAngle(a, t * theta), 1e-13);
    }), opts);
  });

  test('invalid input is an error that says what is wrong, never NaN', () => {
    expect(() => new Quaternion(0, 0, 0, 0).inverse()).toThrow(/zero quaternion has no inverse/);
    expect(() => new Quaternion(0, 0, 0, 0).normalize()).toThrow(RangeError);
    expect(() => new Quaternion(NaN, 0, 0, 1).normalize()).toThrow(/non-finite/);
    expect(() => new Quaternion(0, 0, 0, 0).log()).toThrow(RangeError);
    expect(() => new Quaternion(0, 0, 0, 800).exp()).toThrow(/overflow/);
    expect(() => one.pow(NaN)).toThrow(RangeError);
    expect(() => Quaternion.fromArray([1, 2, 3])).toThrow(TypeError);
    expect(new Quaternion(0, 0, 0, 1e-200).inverse()).toEqualQuaternion(new Quaternion(0, 0, 0, 1e200), 1e186);
  });
});

describe('rotating vectors (slide 53)', () => {
  test('rotate preserves length', () => {
    fc.assert(fc.property(unitQuat, vec(100), (q, v) => {
      expect(Math.abs(q.rotate(v).length() - v.length())).toBeLessThanOrEqual(1e-14 * Math.max(1, v.length()));
    }), opts);
  });

  test('rotate equals q·p·q̄ and toMatrix3().mulVec3', () => {
    fc.assert(fc.property(unitQuat, vec(10), (q, v) => {
      const r = q.rotate(v);
      const tol = 1e-14 * Math.max(1, v.length());
      expect(r).toEqualVec3(sandwich(q, v), tol);
      expect(r).toEqualVec3(q.toMatrix3().mulVec3(v), tol);
    }), opts);
  });

  test('a.mul(b).rotate(v) = a.rotate(b.rotate(v)): rotate by b first, then a (slide 54)', () => {
    fc.assert(fc.property(unitQuat, unitQuat, vec(10), (a, b, v) => {
      expect(a.mul(b).rotate(v)).toEqualVec3(a.rotate(b.rotate(v)), 1e-14 * Math.max(1, v.length()));
    }), opts);
  });

  test('q and −q rotate alike (slides 56–57)', () => {
    fc.assert(fc.property(unitQuat, vec(10), (q, v) => {
      expect(q.neg().rotate(v)).toEqualVec3(q.rotate(v), 1e-14 * Math.max(1, v.length()));
    }), opts);
  });

  test('unrotate undoes rotate (q̄·p·q, slide 53)', () => {
    fc.assert(fc.property(unitQuat, vec(10), (q, v) => {
      expect(q.unrotate(q.rotate(v))).toEqualVec3(v, 1e-14 * Math.max(1, v.length()));
    }), opts);
  });

  test('a positive angle about +Y turns counter-clockwise seen from above (right-handed, Y up)', () => {
    expect(Quaternion.fromAxisAngle(Y, Math.PI / 2).rotate(X)).toEqualVec3(new Vec3(0, 0, -1), 1e-15);
    expect(Quaternion.fromAxisAngle(Z, Math.PI / 2).rotate(X)).toEqualVec3(Y, 1e-15);
    expect(Quaternion.fromAxisAngle(X, Math.PI / 2).rotate(Y)).toEqualVec3(Z, 1e-15);
  });

  test('axisX/Y/Z are the columns of the matrix, the rotated axes (slide 66)', () => {
    fc.assert(fc.property(quat, (q) => {
      const m = q.toMatrix3();
      expect(q.axisX()).toEqualVec3(m.column(0), 1e-15);
      expect(q.axisY()).toEqualVec3(m.column(1), 1e-15);
      expect(q.axisZ()).toEqualVec3(m.column(2), 1e-15);
      const u = q.normalize();
      expect(q.axisX()).toEqualVec3(u.rotate(X), 1e-15);
      expect(q.axisY()).toEqualVec3(u.rotate(Y), 1e-15);
      expect(q.axisZ()).toEqualVec3(u.rotate(Z), 1e-15);
    }), opts);
  });
});

describe('axis–angle and rotation vectors (slides 55, 63, 68)', () => {
  test('fromAxisAngle is unit within 1e-15 and normalizes its axis', () => {
    fc.assert(fc.property(nonZeroVec(100), angle, (a, t) => {
      const q = Quaternion.fromAxisAngle(a, t);
      expect(q).toBeUnitQuaternion(1e-15);
      expect(q).toEqualQuaternion(Quaternion.fromAxisAngle(a.normalize(), t), 1e-15);
    }), opts);
  });

  test('fromAxisAngle on a unit axis matches three.js; an axis a hair off unit length is still normalized', () => {
    const three = new THREE.Quaternion();
    fc.assert(fc.property(unitVec, angle, fc.double({ min: 1e-12, max: 1e-6, noNaN: true }), (a, t, stretch) => {
      const q = Quaternion.fromAxisAngle(a, t);
      three.setFromAxisAngle(new THREE.Vector3(a.x, a.y, a.z), t);
      expect(q).toEqualQuaternion(three, 1e-15);
      expect(q).toBeUnitQuaternion(1e-15);
      // |a|² = 1 ± ~2·stretch: too far from 1 to skip the normalization.
      for (const f of [1 + stretch, 1 - stretch]) {
        expect(Quaternion.fromAxisAngle(a.scale(f), t)).toBeUnitQuaternion(1e-15);
        expect(Quaternion.fromAxisAngle(a.scale(f), t)).toEqualQuaternion(q, 1e-15);
      }
    }), opts);
  });

  test('toAxisAngle round-trips, with the angle in [0, π]', () => {
    fc.assert(fc.property(unitQuat, (q) => {
      const { axis, angle: a } = q.toAxisAngle();
      expect(a).toBeGreaterThanOrEqual(0);
      expect(a).toBeLessThanOrEqual(Math.PI);
      expect(axis.length()).toBeCloseTo(1, 15);
      expect(Quaternion.fromAxisAngle(axis, a)).toEqualRotation(q, 1e-15);
    }), opts);
  });

  test('toAxisAngle is exact for tiny angles and near 180°, where acos fails', () => {
    for (const theta of [1e-3, 1e-8, 1e-12, 1e-200, Math.PI - 1e-9, Math.PI - 1e-15]) {
      const { axis, angle: a } = Quaternion.fromAxisAngle(new Vec3(1, 1, 1), theta).toAxisAngle();
      expect(Math.abs(a - theta)).toBeLessThanOrEqual(4e-16 * theta);
      expect(axis).toEqualVec3(new Vec3(1, 1, 1).normalize(), 1e-15);
    }
    expect(one.toAxisAngle()).toEqual({ axis: new Vec3(1, 0, 0), angle: 0 });
    // Any non-zero scale: the same rotation.
    expect(Quaternion.fromAxisAngle(Y, 1).scale(-7).toAxisAngle().angle).toBeCloseTo(1, 15);
  });

  test('fromRotationVector / toRotationVector round-trip, also near 0', () => {
    fc.assert(fc.property(unitQuat, (q) => {
      const r = q.toRotationVector();
      expect(r.length()).toBeLessThanOrEqual(Math.PI + 1e-15);
      const back = Quaternion.fromRotationVector(r);
      expect(back).toBeUnitQuaternion(1e-15);
      expect(back).toEqualRotation(q, 1e-15);
    }), opts);
    fc.assert(fc.property(unitVec, fc.double({ min: 1e-300, max: 3, noNaN: true }), (a, theta) => {
      const r = Quaternion.fromRotationVector(a.scale(theta)).toRotationVector();
      expect(Math.abs(r.length() - theta)).toBeLessThanOrEqual(1e-15 * theta);
    }), opts);
    expect(Quaternion.fromRotationVector(new Vec3(0, 0, 0))).toEqualQuaternion(one, 0);
    expect(one.toRotationVector()).toEqualVec3(new Vec3(0, 0, 0), 0);
  });

  test('fromAxisAngle on a unit axis: sin and cos of the half angle within 2 ulps of Math.sin and Math.cos, on every branch', () => {
    // |angle| ≤ π/2 computes sin and takes cos = √(1 − sin²); π/2 < |angle| ≤ π computes cos and takes
    // sin = ±√(1 − cos²); larger angles call both. The boundaries and both signs of each are here.
    const ulp = (v: number): number => 2 ** (Math.floor(Math.log2(Math.abs(v) || 1)) - 52);
    const check = (t: number): void => {
      const q = Quaternion.fromAxisAngle(X, t);
      const s = Math.sin(t / 2), c = Math.cos(t / 2);
      expect(Math.abs(q.x - s)).toBeLessThanOrEqual(2 * ulp(s));
      expect(Math.abs(q.w - c)).toBeLessThanOrEqual(2 * ulp(c));
      expect(Math.sign(q.x)).toBe(Math.sign(s));
      expect(q.y === 0 && q.z === 0).toBe(true);
      expect(q).toBeUnitQuaternion(2.3e-16);
    };
    const edges = [0, 1e-300, 1e-8, Math.PI / 2, Math.PI, 2 * Math.PI, 3 * Math.PI, 1e6];
    for (const t of edges) for (const f of [1 - 2 ** -52, 1, 1 + 2 ** -52]) { check(t * f); check(-t * f); }
    fc.assert(fc.property(real(-4 * Math.PI, 4 * Math.PI), (t) => check(t)), opts);
    expect(Object.is(Quaternion.fromAxisAngle(X, -0).x, -0)).toBe(true);
    // The slide-55 example exactly: 90° about Y.
    expect(Quaternion.fromAxisAngle(Y, Math.PI / 2).toArray()).toEqual([0, Math.sin(Math.PI / 4), 0, Math.cos(Math.PI / 4)]);
  });

  test('fromAxisAngleInto returns out on every path and leaves it alone when it throws', () => {
    const out = new Quaternion(1, 2, 3, 4);
    for (const axis of [Y, new Vec3(0, 3, 0), new Vec3(0, 1e-200, 0), new Vec3(0, 1e200, 0)]) {
      expect(Quaternion.fromAxisAngleInto(out, axis, 1)).toBe(out);
      expect(out).toEqualQuaternion(Quaternion.fromAxisAngle(Y, 1), 1e-16);
    }
    const before = new Quaternion(1, 2, 3, 4);
    for (const [axis, t] of [[Y, NaN], [Y, Infinity], [new Vec3(0, 3, 0), -Infinity], [new Vec3(NaN, 1, 0), 1], [new Vec3(0, Infinity, 0), 1], [new Vec3(0, 0, 0), 1]] as const) {
      const o = Quaternion.from(before);
      expect(() => Quaternion.fromAxisAngleInto(o, axis, t)).toThrow(RangeError);
      expect(o).toEqualQuaternion(before, 0);
    }
  });

  test('zero or non-finite axes and angles are rejected', () => {
    expect(() => Quaternion.fromAxisAngle(new Vec3(0, 0, 0), 1)).toThrow(/axis must be a finite non-zero vector/);
    expect(() => Quaternion.fromAxisAngle(Y, Infinity)).toThrow(RangeError);
    expect(() => Quaternion.fromAxisAngle(Y, NaN)).toThrow(/angle must be a finite number/);
    expect(() => Quaternion.fromRotationVector(new Vec3(Infinity, 0, 0))).toThrow(RangeError);
    expect(() => new Quaternion(0, 0, 0, 0).toAxisAngle()).toThrow(RangeError);
  });
});

describe('matrices (slides 62, 66)', () => {
  test('toMatrix3 is a rotation matrix and fromMatrix3 round-trips', () => {
    fc.assert(fc.property(unitQuat, (q) => {
      const m = q.toMatrix3();
      expect(m.orthonormalityError()).toBeLessThanOrEqual(2e-15);
      expect(m.determinant()).toBeCloseTo(1, 14);
      const back = Quaternion.fromMatrix3(m);
      expect(back).toBeUnitQuaternion(1e-15);
      expect(back.w).toBeGreaterThanOrEqual(0);
      expect(back).toEqualRotation(q, 1e-15);
    }), opts);
  });

  test('toMatrix3 of a non-unit quaternion is still its rotation', () => {
    fc.assert(fc.property(quat, (q) => {
      expect(q.toMatrix3()).toSatisfy((m: Mat3) => m.equals(q.normalize().toMatrix3(), 1e-15));
    }), opts);
  });

  test('fromMatrix3 is exact near 180°, where the trace formula breaks down', () => {
    for (const d of [0, 1e-9, 1e-12, 1e-15]) {
      fc.assert(fc.property(unitVec, (a) => {
        const q = Quaternion.fromAxisAngle(a, Math.PI - d);
        expect(Quaternion.fromMatrix3(q.toMatrix3())).toEqualRotation(q, 1e-15);
      }), { numRuns: 500 });
    }
  });

  test('fromMatrix3 rejects reflections, singular and non-orthonormal matrices with a message', () => {
    expect(() => Quaternion.fromMatrix3(Mat3.fromRows([[-1, 0, 0], [0, 1, 0], [0, 0, 1]]))).toThrow(/determinant -1 ≤ 0.*reflection/);
    expect(() => Quaternion.fromMatrix3(Mat3.fromRows([[0, 0, 0], [0, 1, 0], [0, 0, 1]]))).toThrow(/singular/);
    expect(() => Quaternion.fromMatrix3(Mat3.fromRows([[2, 0, 0], [0, 1, 0], [0, 0, 1]]))).toThrow(/not orthonormal/);
    expect(() => Quaternion.fromMatrix3(Mat3.fromRows([[NaN, 0, 0], [0, 1, 0], [0, 0, 1]]))).toThrow(/non-finite/);
    // Slightly off (as after many float products) is accepted and normalized.
    const q = Quaternion.fromMatrix3(Mat3.fromRows([[1 + 1e-9, 0, 0], [0, 1, 0], [0, 0, 1]]));
    expect(q).toBeUnitQuaternion();
  });
});

describe('fromUnitVectors (Unreal FindBetween, slide 73)', () => {
  test('turns a onto b, for any directions', () => {
    fc.assert(fc.property(unitVec, unitVec, (a, b) => {
      const q = Quaternion.fromUnitVectors(a, b);
      expect(q).toBeUnitQuaternion(1e-15);
      expect(q.rotate(a)).toEqualVec3(b, 2e-15);
    }), opts);
  });

  test('turns a onto b for nearly opposite vectors, where three.js loses 1e-4', () => {
    const nearlyOpposite = fc.tuple(unitVec, vec(1), fc.integer({ min: 3, max: 17 })).map(([a, n, e]) => {
      const b = a.neg().add(n.scale(10 ** -e));
      return [a, b.length() > 0 ? b.normalize() : a.neg()] as const;
    });
    fc.assert(fc.property(nearlyOpposite, ([a, b]) => {
      const q = Quaternion.fromUnitVectors(a, b);
      expect(q).toBeUnitQuaternion(1e-15);
      expect(q.rotate(a)).toEqualVec3(b, 2e-15);
    }), opts);
    // The peer, for the record: three.js's setFromUnitVectors on one such pair.
    const a = new Vec3(1, 0, 0), b = new Vec3(-1, 1e-7, 0).normalize();
    const t = new THREE.Quaternion().setFromUnitVectors(new THREE.Vector3(a.x, a.y, a.z), new THREE.Vector3(b.x, b.y, b.z));
    const tb = new THREE.Vector3(a.x, a.y, a.z).applyQuaternion(t);
    expect(Math.hypot(tb.x - b.x, tb.y - b.y, tb.z - b.z)).toBeGreaterThan(1e-8);
    expect(Quaternion.fromUnitVectors(a, b).rotate(a)).toEqualVec3(b, 1e-16);
  });

  test('equal vectors give the identity; opposite horizontal vectors give the turnabout about +Y', () => {
    fc.assert(fc.property(nonZeroVec(10), (a) => {
      expect(Quaternion.fromUnitVectors(a, a.scale(3))).toEqualRotation(one, 1e-15);
      const q = Quaternion.fromUnitVectors(a, a.neg());
      expect(q.rotate(a.normalize())).toEqualVec3(a.normalize().neg(), 1e-15);
      expect(q.toAxisAngle().angle).toBeCloseTo(Math.PI, 15);
    }), opts);
    expect(Quaternion.fromUnitVectors(new Vec3(0, 0, 1), new Vec3(0, 0, -1))).toEqualRotation(j, 1e-16);
    expect(Quaternion.fromUnitVectors(new Vec3(1, 0, 0), new Vec3(-1, 0, 0))).toEqualRotation(j, 1e-16);
  });

  test('is the minimal rotation: its angle is the angle between the vectors', () => {
    fc.assert(fc.property(unitVec, unitVec, (a, b) => {
      expect(Quaternion.fromUnitVectors(a, b).toAxisAngle().angle).toBeCloseTo(a.angleTo(b), 14);
    }), opts);
  });

  test('rejects zero vectors', () => {
    expect(() => Quaternion.fromUnitVectors(new Vec3(0, 0, 0), Y)).toThrow(RangeError);
  });
});

describe('lookRotation (Unity LookRotation, slide 72)', () => {
  test('local +Z goes to forward and local +Y stays towards up', () => {
    fc.assert(fc.property(nonZeroVec(10), nonZeroVec(10), (f, up) => {
      const q = Quaternion.lookRotation(f, up);
      expect(q).toBeUnitQuaternion(1e-15);
      expect(q.rotate(Z)).toEqualVec3(f.normalize(), 1e-14);
      if (f.normalize().cross(up.normalize()).length() > 1e-6) {
        const y = q.rotate(Y);
        expect(y.dot(up)).toBeGreaterThan(0);
        expect(Math.abs(y.dot(f.normalize().cross(up.normalize()).normalize()))).toBeLessThan(1e-12);
      }
    }), opts);
  });

  test('looking along +Z with up +Y is the identity; along −X it is a quarter turn right', () => {
    expect(Quaternion.lookRotation(Z)).toEqualRotation(one, 1e-16);
    expect(Quaternion.lookRotation(new Vec3(-1, 0, 0), Y)).toEqualRotation(Quaternion.fromAxisAngle(Y, -Math.PI / 2), 1e-15);
    expect(Quaternion.lookRotation(Y, Y).rotate(Z)).toEqualVec3(Y, 1e-15);
  });
});

describe('comparing rotations', () => {
  test('angleTo is in [0, π], the same for q and −q, and equals the angle of the difference', () => {
    fc.assert(fc.property(unitQuat, unitQuat, (a, b) => {
      const d = a.angleTo(b);
      expect(d).toBeGreaterThanOrEqual(0);
      expect(d).toBeLessThanOrEqual(Math.PI);
      expect(a.angleTo(b.neg())).toBeCloseTo(d, 14);
      expect(b.angleTo(a)).toBeCloseTo(d, 14);
      expect(a.conjugate().mul(b).toAxisAngle().angle).toBeCloseTo(d, 14);
    }), opts);
  });

  test('angleTo is exact for nearly equal rotations', () => {
    fc.assert(fc.property(unitQuat, unitVec, fc.double({ min: 1e-12, max: 1e-3, noNaN: true }), (q, a, t) => {
      const r = Quaternion.fromAxisAngle(a, t).mul(q);
      expect(Math.abs(q.angleTo(r) - t)).toBeLessThanOrEqual(1e-15 + 1e-9 * t);
    }), opts);
  });

  test('equalsRotation accepts q and −q; equals does not', () => {
    fc.assert(fc.property(unitQuat, (q) => {
      expect(q.equalsRotation(q.neg())).toBe(true);
      expect(q.equals(q.neg())).toBe(q.equals(new Quaternion(0, 0, 0, 0), 0) );
      expect(q.equalsRotation(Quaternion.fromAxisAngle(Y, 1e-3).mul(q))).toBe(false);
    }), opts);
  });
});

describe('notation (slide 47: a i + b j + c k + d)', () => {
  test.each([
    [new Quaternion(0, SQRT1_2, 0, SQRT1_2), '0.7071 j + 0.7071', '0.7071\\,j + 0.7071'],
    [new Quaternion(0, -1, 0, 0), '-j', '-j'],
    [new Quaternion(0, 0, 0, 1), '1', '1'],
    [new Quaternion(0, 0, 0, 0), '0', '0'],
    [new Quaternion(0.5, -0.5, 0, 0.5), '0.5 i - 0.5 j + 0.5', '0.5\\,i - 0.5\\,j + 0.5'],
    [new Quaternion(-1, 2, -3, -4), '-i + 2 j - 3 k - 4', '-i + 2\\,j - 3\\,k - 4'],
    [new Quaternion(1e-9, -0, 0.00005, 6.123233995736766e-17), '0.0001 k', '0.0001\\,k'],
    [Quaternion.fromAxisAngle(new Vec3(0, 1, 0), Math.PI), 'j', 'j'],
  ])('%s is written %s', (q, s, tex) => {
    expect(q.toString()).toBe(s);
    expect(q.toLatex()).toBe(tex);
  });

  test('digits can be chosen', () => {
    expect(new Quaternion(0, Math.SQRT1_2, 0, Math.SQRT1_2).toString(2)).toBe('0.71 j + 0.71');
  });
});

describe('arrays and copies', () => {
  test('fromArray / toArray use [x, y, z, w], real part last', () => {
    expect(Quaternion.fromArray([1, 2, 3, 4])).toEqualQuaternion(new Quaternion(1, 2, 3, 4), 0);
    expect(new Quaternion(1, 2, 3, 4).toArray()).toEqual([1, 2, 3, 4]);
    expect(Quaternion.from({ x: 1, y: 2, z: 3, w: 4 }).clone()).toEqualQuaternion(new Quaternion(1, 2, 3, 4), 0);
    expect(new Quaternion()).toEqualQuaternion(one, 0);
  });

  test('random gives unit quaternions', () => {
    for (let n = 0; n < 1000; n++) expect(Quaternion.random()).toBeUnitQuaternion(1e-15);
  });

  test('value-style methods never change their operands', () => {
    const a = new Quaternion(1, 2, 3, 4), b = new Quaternion(5, 6, 7, 8);
    a.mul(b); a.add(b); a.normalize(); a.conjugate(); a.inverse(); a.rotate(new Vec3(1, 2, 3)); a.toMatrix3();
    expect(a.toArray()).toEqual([1, 2, 3, 4]);
    expect(b.toArray()).toEqual([5, 6, 7, 8]);
  });
});

describe('allocation-free twins agree with the value-style API', () => {
  test('mulInto, conjugateInto, normalizeInto, rotateInto, fromAxisAngleInto, toMatrix3Into, fromEulerInto', () => {
    fc.assert(fc.property(quat, quat, vec(10), nonZeroVec(5), angle, (a, b, v, ax, t) => {
      expect(Quaternion.mulInto(new Quaternion(), a, b)).toEqualQuaternion(a.mul(b), 0);
      expect(Quaternion.conjugateInto(new Quaternion(), a)).toEqualQuaternion(a.conjugate(), 0);
      expect(Quaternion.normalizeInto(new Quaternion(), a)).toEqualQuaternion(a.normalize(), 0);
      const u = a.normalize();
      expect(Quaternion.rotateInto(new Vec3(), u, v)).toEqualVec3(u.rotate(v), 0);
      expect(Quaternion.fromAxisAngleInto(new Quaternion(), ax, t)).toEqualQuaternion(Quaternion.fromAxisAngle(ax, t), 0);
      expect(Quaternion.toMatrix3Into(new Mat3(), a).equals(a.toMatrix3(), 0)).toBe(true);
      expect(Quaternion.fromEulerInto(new Quaternion(), [t, 0.3, -t], 'ZXZ')).toEqualQuaternion(Quaternion.fromEuler([t, 0.3, -t], 'ZXZ'), 0);
    }), { numRuns: 1000 });
  });

  test('out may alias an input', () => {
    const a = new Quaternion(1, 2, 3, 4), b = new Quaternion(5, 6, 7, 8);
    const expected = a.mul(b);
    expect(Quaternion.mulInto(a, a, b)).toEqualQuaternion(expected, 0);
    const q = Quaternion.fromAxisAngle(Y, 1), v = new Vec3(1, 2, 3);
    const r = q.rotate(v);
    expect(Quaternion.rotateInto(v, q, v)).toEqualVec3(r, 0);
  });
});
