import fc from 'fast-check';
import { describe, expect, test } from 'vitest';
import { length3, Vec3 } from '../../../src/math';
import '../matchers';
import { nonZeroVec, real, RUNS, vec } from './arbitraries';

const opts = { numRuns: RUNS };

describe('Vec3', () => {
  test('add, sub, scale, neg, dot, cross on known values', () => {
    const a = new Vec3(1, 2, 3), b = new Vec3(-2, 0.5, 4);
    expect(a.add(b)).toEqualVec3(new Vec3(-1, 2.5, 7), 0);
    expect(a.sub(b)).toEqualVec3(new Vec3(3, 1.5, -1), 0);
    expect(a.scale(2)).toEqualVec3(new Vec3(2, 4, 6), 0);
    expect(a.neg()).toEqualVec3(new Vec3(-1, -2, -3), 0);
    expect(a.dot(b)).toBe(-2 + 1 + 12);
    expect(new Vec3(1, 0, 0).cross(new Vec3(0, 1, 0))).toEqualVec3(new Vec3(0, 0, 1), 0); // right-handed: x × y = z
    expect(a.length()).toBeCloseTo(Math.sqrt(14), 15);
    expect(a.lengthSquared()).toBe(14);
    expect(a.distanceTo(b)).toBeCloseTo(a.sub(b).length(), 15);
    expect(a.lerp(b, 0.5)).toEqualVec3(new Vec3(-0.5, 1.25, 3.5), 0);
  });

  test('accepts plain {x, y, z} wherever it reads a vector', () => {
    const a = new Vec3(1, 2, 3);
    expect(a.add({ x: 1, y: 1, z: 1 })).toEqualVec3(new Vec3(2, 3, 4), 0);
    expect(a.cross({ x: 0, y: 0, z: 1 })).toEqualVec3(new Vec3(2, -1, 0), 0);
    expect(Vec3.from({ x: 4, y: 5, z: 6 }).toArray()).toEqual([4, 5, 6]);
  });

  test('the cross product is perpendicular to both factors and anti-commutative', () => {
    fc.assert(fc.property(vec(10), vec(10), (a, b) => {
      const c = a.cross(b);
      const tol = 1e-13 * Math.max(1, a.length() * b.length() * Math.max(a.length(), b.length()));
      expect(Math.abs(c.dot(a))).toBeLessThanOrEqual(tol);
      expect(Math.abs(c.dot(b))).toBeLessThanOrEqual(tol);
      expect(b.cross(a)).toEqualVec3(c.neg(), 0);
    }), opts);
  });

  test('normalize gives unit length at every scale, including subnormal and huge', () => {
    fc.assert(fc.property(nonZeroVec(10), fc.integer({ min: -320, max: 305 }), (v, e) => {
      const s = v.scale(10 ** e);
      if (s.x === 0 && s.y === 0 && s.z === 0) return;
      expect(Math.abs(s.normalize().length() - 1)).toBeLessThanOrEqual(4e-16);
    }), opts);
    expect(() => Vec3.zero().normalize()).toThrow(/zero vector/);
    expect(() => new Vec3(Infinity, 0, 0).normalize()).toThrow(/non-finite/);
  });

  test('length3 does not overflow or underflow', () => {
    expect(length3(3e200, 4e200, 0)).toBeCloseTo(5e200, -186);
    expect(length3(3e-200, 4e-200, 0) / 5e-200).toBeCloseTo(1, 15);
  });

  test('angleTo is in [0, π] and exact for nearly parallel vectors', () => {
    fc.assert(fc.property(nonZeroVec(10), nonZeroVec(10), (a, b) => {
      const t = a.angleTo(b);
      expect(t).toBeGreaterThanOrEqual(0);
      expect(t).toBeLessThanOrEqual(Math.PI);
    }), opts);
    expect(new Vec3(1, 0, 0).angleTo(new Vec3(1, 1e-10, 0))).toBeCloseTo(1e-10, 24);
    expect(() => new Vec3(1, 0, 0).angleTo(Vec3.zero())).toThrow(RangeError);
  });

  test('fromArray, toArray, toString, equals, clone', () => {
    expect(Vec3.fromArray([1, 2, 3])).toEqualVec3(new Vec3(1, 2, 3), 0);
    expect(() => Vec3.fromArray([1, 2])).toThrow(TypeError);
    expect(new Vec3(0.123456, -0, 2).toString()).toBe('(0.1235, 0, 2)');
    expect(new Vec3(1, 2, 3).equals(new Vec3(1, 2, 3 + 1e-13))).toBe(true);
    const a = new Vec3(1, 2, 3);
    expect(a.clone()).not.toBe(a);
    expect(new Vec3()).toEqualVec3(Vec3.zero(), 0);
  });

  test('the *Into twins agree with the value methods and may alias', () => {
    fc.assert(fc.property(vec(10), vec(10), real(-3, 3), (a, b, s) => {
      expect(Vec3.addInto(new Vec3(), a, b)).toEqualVec3(a.add(b), 0);
      expect(Vec3.subInto(new Vec3(), a, b)).toEqualVec3(a.sub(b), 0);
      expect(Vec3.scaleInto(new Vec3(), a, s)).toEqualVec3(a.scale(s), 0);
      expect(Vec3.crossInto(a.clone(), a, b)).toEqualVec3(a.cross(b), 0);
    }), { numRuns: 1000 });
  });
});
