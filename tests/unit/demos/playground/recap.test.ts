import fc from 'fast-check';
import { describe, expect, test } from 'vitest';
import { EULER_SEQUENCES, Mat3, Quaternion, Vec3 } from '../../../../src/math';
import {
  Counter,
  applyEuler,
  fromAxisAngleQ,
  fromEulerQ,
  fromRotationVectorQ,
  mulMM,
  mulMV,
  mulQ,
  recapRows,
  rodrigues,
  rotateQ,
  toAxisAngleQ,
  toEulerQ,
  toRotationVectorQ,
  type Q4,
  type V3,
} from '../../../../src/demos/playground/recap';
import { RUNS, rotation } from './arbitraries';

// The counts are only honest if the counted formulas compute what src/math computes: check that first.
const c = () => new Counter();
const q4 = (k: Counter, q: Quaternion): Q4 => [k.x(q.x), k.x(q.y), k.x(q.z), k.x(q.w)];
const v3 = (k: Counter, v: { x: number; y: number; z: number }): V3 => [k.x(v.x), k.x(v.y), k.x(v.z)];
const asQ = (q: Q4) => new Quaternion(q[0].v, q[1].v, q[2].v, q[3].v);
const asV = (v: V3) => new Vec3(v[0].v, v[1].v, v[2].v);
const vec = fc.tuple(fc.double({ min: -5, max: 5, noNaN: true }), fc.double({ min: -5, max: 5, noNaN: true }), fc.double({ min: -5, max: 5, noNaN: true })).map(([x, y, z]) => new Vec3(x, y, z));

describe('the counted formulas give the same numbers as src/math', () => {
  test('rotate, Hamilton product, matrix × vector, matrix × matrix', () => {
    fc.assert(
      fc.property(rotation, rotation, vec, (a, b, v) => {
        const k = c();
        expect(asV(rotateQ(k, q4(k, a), v3(k, v)))).toEqualVec3(a.rotate(v), 1e-12);
        expect(asQ(mulQ(k, q4(k, a), q4(k, b)))).toEqualQuaternion(a.mul(b), 1e-15);
        const m = a.toMatrix3();
        const m9 = m.toArray().map((x) => k.x(x));
        expect(asV(mulMV(k, m9, v3(k, v)))).toEqualVec3(m.mulVec3(v), 1e-12);
        const n = b.toMatrix3();
        const prod = mulMM(k, m9, n.toArray().map((x) => k.x(x))).map((s) => s.v);
        expect(Mat3.fromArray(prod).equals(m.mul(n), 1e-14)).toBe(true);
      }),
      { numRuns: RUNS },
    );
  });

  test('axis-angle and rotation-vector conversions, and Rodrigues', () => {
    fc.assert(
      fc.property(rotation.filter((q) => Math.abs(q.w) < 0.999), vec, (q, v) => {
        const k = c();
        const { axis, angle } = q.toAxisAngle();
        expect(asQ(fromAxisAngleQ(k, v3(k, axis), k.x(angle)))).toEqualQuaternion(Quaternion.fromAxisAngle(axis, angle), 1e-15);
        const back = toAxisAngleQ(k, q4(k, q));
        expect(asV(back.axis)).toEqualVec3(axis, 1e-12);
        expect(back.angle.v).toBeCloseTo(angle, 12);
        const rv = q.toRotationVector();
        expect(asQ(fromRotationVectorQ(k, v3(k, rv)))).toEqualQuaternion(Quaternion.fromRotationVector(rv), 1e-12);
        expect(asV(toRotationVectorQ(k, q4(k, q)))).toEqualVec3(rv, 1e-12);
        expect(asV(rodrigues(k, v3(k, axis), k.x(angle), v3(k, v)))).toEqualVec3(q.rotate(v), 1e-12);
      }),
      { numRuns: RUNS },
    );
  });

  test.each(EULER_SEQUENCES.map((s) => [s]))('Euler %s: three elementary turns, fromEuler, toEuler', (seq) => {
    fc.assert(
      fc.property(rotation, vec, (q, v) => {
        const { angles, gimbalLock } = q.toEuler(seq);
        const k = c();
        const a = angles.map((x) => k.x(x));
        expect(asV(applyEuler(k, a, seq, v3(k, v)))).toEqualVec3(q.rotate(v), 1e-11);
        expect(asQ(fromEulerQ(k, a, seq))).toEqualQuaternion(Quaternion.fromEuler(angles, seq), 1e-14);
        if (!gimbalLock) {
          const back = toEulerQ(k, q4(k, q), seq).map((s) => s.v);
          expect(Quaternion.fromEuler(back, seq)).toEqualRotation(q, 1e-12);
        }
      }),
      { numRuns: 100 },
    );
  });
});

describe('the recap counts', () => {
  const rows = Object.fromEntries(recapRows('XYZ').map((r) => [r.name.replace(/ \(.*/, ''), r]));
  test('matrix: apply 9 × 6 ±, invert by swaps only, compose 27 × 18 ± (slide 62)', () => {
    expect(rows['3×3 matrix']!.apply).toMatchObject({ mul: 9, add: 6, trig: 0 });
    expect(rows['3×3 matrix']!.invert).toEqual({ mul: 0, add: 0, div: 0, neg: 0, sqrt: 0, trig: 0 });
    expect(rows['3×3 matrix']!.compose).toMatchObject({ mul: 27, add: 18 });
  });
  test('quaternion: apply 18 × 12 ± (15 products plus 3 doublings), invert 3 negations, compose 16 × 12 ± (slide 63)', () => {
    expect(rows['Unit quaternion']!.apply).toMatchObject({ mul: 18, add: 12, trig: 0, sqrt: 0 });
    expect(rows['Unit quaternion']!.invert).toMatchObject({ neg: 3, mul: 0, add: 0 });
    expect(rows['Unit quaternion']!.compose).toMatchObject({ mul: 16, add: 12 });
  });
  test('Euler angles and axis-angle need trigonometry to apply and to compose', () => {
    expect(rows['Euler angles']!.apply).toMatchObject({ mul: 12, add: 6, trig: 6 });
    expect(rows['Euler angles']!.compose.trig).toBeGreaterThan(6);
    expect(rows['Axis + angle']!.apply.trig).toBe(2);
    expect(rows['Axis + angle']!.invert).toMatchObject({ neg: 1 });
    expect(rows['Axis + angle']!.compose.trig).toBe(5);
  });
  test('every sequence has a row, and the invert note names the reversed order', () => {
    for (const seq of EULER_SEQUENCES) {
      const euler = recapRows(seq)[1]!;
      expect(euler.name).toBe(`Euler angles (${seq})`);
      expect(euler.invertHow).toContain(`'${seq.split('').reverse().join('')}'`);
    }
  });
});
