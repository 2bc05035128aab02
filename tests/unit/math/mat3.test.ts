import fc from 'fast-check';
import { describe, expect, test } from 'vitest';
import { Mat3, Quaternion, Vec3 } from '../../../src/math';
import '../matchers';
import { real, RUNS, unitQuat, vec } from './arbitraries';

const opts = { numRuns: RUNS };
/**
 * What double rounding leaves of MᵀM − I for a matrix built from a unit quaternion or by Gram–Schmidt:
 * each entry of M carries about 2 ulp, and an entry of MᵀM sums three products, so a few ulp of 1.
 * Measured over 300 000 cases: toMatrix3 up to 6 ε, orthonormalize up to 4 ε. The bound was 1e-15
 * (4.5 ε), which failed once in 2446 cases (q = −0.7999 j + 0.6001 k: 5 ε).
 */
const ROUNDING = 8 * Number.EPSILON;
const mat = fc.array(real(-3, 3), { minLength: 9, maxLength: 9 }).map((a) => Mat3.fromArray(a));

describe('Mat3 (slides 62, 66)', () => {
  test('fromRows takes rows as on paper; get(row, col) reads them back; the fields are the columns', () => {
    const m = Mat3.fromRows([[1, 2, 3], [4, 5, 6], [7, 8, 9]]);
    expect(m.get(0, 1)).toBe(2);
    expect(m.get(1, 0)).toBe(4);
    expect(m.get(2, 2)).toBe(9);
    expect(m.axisX()).toEqualVec3(new Vec3(1, 4, 7), 0); // column 0
    expect(m.column(1)).toEqualVec3(new Vec3(2, 5, 8), 0);
    expect(m.row(2)).toEqualVec3(new Vec3(7, 8, 9), 0);
    expect(m.toRows()).toEqual([[1, 2, 3], [4, 5, 6], [7, 8, 9]]);
    expect(m.toArray()).toEqual([1, 4, 7, 2, 5, 8, 3, 6, 9]); // column-major
    expect(() => m.get(3, 0)).toThrow(RangeError);
    expect(() => m.get(0, -1)).toThrow(RangeError);
    expect(() => m.get(0.5, 0)).toThrow(RangeError);
    expect(() => Mat3.fromRows([[1, 2, 3], [4, 5, 6]])).toThrow(TypeError);
  });

  test('mulVec3 is three dot products with the rows; identity leaves vectors alone', () => {
    const m = Mat3.fromRows([[1, 2, 3], [4, 5, 6], [7, 8, 9]]);
    expect(m.mulVec3(new Vec3(1, 0, -1))).toEqualVec3(new Vec3(-2, -2, -2), 0);
    fc.assert(fc.property(vec(10), (v) => {
      expect(Mat3.identity().mulVec3(v)).toEqualVec3(v, 0);
    }), opts);
  });

  test('mul composes: (a·b)·v = a·(b·v); determinants multiply; transpose reverses products', () => {
    fc.assert(fc.property(mat, mat, vec(3), (a, b, v) => {
      expect(a.mul(b).mulVec3(v)).toEqualVec3(a.mulVec3(b.mulVec3(v)), 1e-12);
      expect(a.mul(b).determinant()).toBeCloseTo(a.determinant() * b.determinant(), 9);
      expect(a.mul(b).transpose().equals(b.transpose().mul(a.transpose()), 1e-13)).toBe(true);
      expect(a.transpose().determinant()).toBeCloseTo(a.determinant(), 11);
    }), opts);
  });

  test('a rotation matrix is orthonormal with determinant 1, and its transpose is its inverse (slide 62)', () => {
    fc.assert(fc.property(unitQuat, (q) => {
      const m = q.toMatrix3();
      expect(m.isRotation()).toBe(true);
      expect(m.transpose().mul(m).equals(Mat3.identity(), ROUNDING)).toBe(true);
      expect(m.transpose().equals(q.conjugate().toMatrix3(), 1e-15)).toBe(true);
    }), opts);
  });

  test('orthonormalize repairs drift, keeps X’s direction, and gives a rotation', () => {
    fc.assert(fc.property(unitQuat, fc.array(real(-1e-3, 1e-3), { minLength: 9, maxLength: 9 }), (q, noise) => {
      const m = q.toMatrix3();
      const a = m.toArray().map((v, n) => v + noise[n]);
      const drifted = Mat3.fromArray(a);
      const r = drifted.orthonormalize();
      expect(r.orthonormalityError()).toBeLessThanOrEqual(ROUNDING);
      expect(r.determinant()).toBeCloseTo(1, 14);
      expect(r.axisX()).toEqualVec3(drifted.axisX().normalize(), 1e-15);
      expect(Quaternion.fromMatrix3(r)).toEqualRotation(q, 1e-2);
    }), opts);
    expect(() => Mat3.fromRows([[1, 1, 0], [0, 0, 0], [0, 0, 1]]).orthonormalize()).toThrow(/parallel/);
    expect(() => Mat3.fromRows([[0, 1, 0], [0, 0, 0], [0, 0, 1]]).orthonormalize()).toThrow(/X axis/);
  });

  test('isRotation is false for reflections and scaled matrices', () => {
    expect(Mat3.fromRows([[-1, 0, 0], [0, 1, 0], [0, 0, 1]]).isRotation()).toBe(false);
    expect(Mat3.fromRows([[2, 0, 0], [0, 1, 0], [0, 0, 1]]).isRotation()).toBe(false);
  });

  test('mulInto and mulVec3Into agree and may alias', () => {
    fc.assert(fc.property(mat, mat, vec(3), (a, b, v) => {
      expect(Mat3.mulInto(a.clone(), a, b).equals(a.mul(b), 0)).toBe(true);
      expect(Mat3.mulVec3Into(v.clone(), a, v)).toEqualVec3(a.mulVec3(v), 0);
    }), { numRuns: 1000 });
  });

  test('toString and toLatex show the rows', () => {
    expect(Mat3.identity().toString()).toBe('[[1, 0, 0], [0, 1, 0], [0, 0, 1]]');
    expect(Mat3.identity().toLatex()).toBe('\\begin{pmatrix} 1 & 0 & 0 \\\\ 0 & 1 & 0 \\\\ 0 & 0 & 1 \\end{pmatrix}');
  });
});
