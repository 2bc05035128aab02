/**
 * The numbers and formulas written on the slides, checked against src/math: a typo on a slide would
 * teach a wrong fact, so each claim that can be computed is computed here.
 */
import fc from 'fast-check';
import { describe, expect, test } from 'vitest';
import { Quaternion, degToRad, radToDeg, type Vec3Like } from '../../../src/math';

const unitQuaternion = fc
  .tuple(fc.double({ min: -1, max: 1, noNaN: true }), fc.double({ min: -1, max: 1, noNaN: true }), fc.double({ min: -1, max: 1, noNaN: true }), fc.double({ min: -1, max: 1, noNaN: true }))
  .filter(([x, y, z, w]) => x * x + y * y + z * z + w * w > 0.01)
  .map(([x, y, z, w]) => new Quaternion(x, y, z, w).normalize());
const vector = fc.record({ x: fc.double({ min: -10, max: 10, noNaN: true }), y: fc.double({ min: -10, max: 10, noNaN: true }), z: fc.double({ min: -10, max: 10, noNaN: true }) });
const close = (a: Vec3Like, b: Vec3Like, eps = 1e-9) => Math.abs(a.x - b.x) < eps && Math.abs(a.y - b.y) < eps && Math.abs(a.z - b.z) < eps;

describe('slide 61: the quaternion-to-matrix formula', () => {
  test('the written matrix equals src/math toMatrix3 for any unit quaternion', () => {
    fc.assert(
      fc.property(unitQuaternion, (q) => {
        const { x, y, z, w } = q;
        const rows = [
          [1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
          [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
          [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)],
        ];
        const m = q.toMatrix3();
        for (let r = 0; r < 3; r++) for (let c = 0; c < 3; c++) expect(m.get(r, c)).toBeCloseTo(rows[r][c], 12);
      }),
      { numRuns: 300 },
    );
  });
});

describe('slide 67: one rotation, four representations', () => {
  const q = new Quaternion(0.5, 0.5, 0.5, 0.5);
  test('the quaternion is 120° about (1, 1, 1)/√3', () => {
    const s = 1 / Math.sqrt(3);
    expect(q.equalsRotation(Quaternion.fromAxisAngle({ x: s, y: s, z: s }, degToRad(120)), 1e-12)).toBe(true);
    const { axis, angle } = q.toAxisAngle();
    expect(radToDeg(angle)).toBeCloseTo(120, 10);
    expect(close(axis, { x: s, y: s, z: s })).toBe(true);
    const rv = q.toRotationVector();
    expect(rv.x).toBeCloseTo(1.209, 3);
  });
  test('it takes X to Y, Y to Z, Z to X: the matrix written on the slide', () => {
    expect(close(q.rotate({ x: 1, y: 0, z: 0 }), { x: 0, y: 1, z: 0 })).toBe(true);
    expect(close(q.rotate({ x: 0, y: 1, z: 0 }), { x: 0, y: 0, z: 1 })).toBe(true);
    expect(close(q.rotate({ x: 0, y: 0, z: 1 }), { x: 1, y: 0, z: 0 })).toBe(true);
    const written = [
      [0, 0, 1],
      [1, 0, 0],
      [0, 1, 0],
    ];
    const m = q.toMatrix3();
    for (let r = 0; r < 3; r++) for (let c = 0; c < 3; c++) expect(m.get(r, c)).toBeCloseTo(written[r][c], 12);
  });
  test('Euler YXZ is (90°, 0°, 90°); in XYZ it is (90°, 90°, 0°) at gimbal lock', () => {
    const yxz = q.toEuler('YXZ');
    expect(yxz.angles.map((a) => radToDeg(a))).toEqual([expect.closeTo(90, 9), expect.closeTo(0, 9), expect.closeTo(90, 9)]);
    expect(Quaternion.fromEuler([90, 0, 90].map(degToRad), 'YXZ').equalsRotation(q, 1e-12)).toBe(true);
    const xyz = q.toEuler('XYZ');
    expect(xyz.gimbalLock).toBe(true);
    expect(Quaternion.fromEuler([90, 90, 0].map(degToRad), 'XYZ').equalsRotation(q, 1e-12)).toBe(true);
  });
});

/** A property: an engine's quaternion and vector, both converted, rotate as they did in the engine. */
const carriesEveryRotation = (quatFrom: (q: Quaternion) => Quaternion, vecFrom: (v: Vec3Like) => Vec3Like) => () =>
  fc.assert(
    fc.property(unitQuaternion, vector, (q, v) => {
      expect(close(quatFrom(q).rotate(vecFrom(v)), vecFrom(q.rotate(v)), 1e-8)).toBe(true);
    }),
    { numRuns: 300 },
  );

describe('slide 72: Unity ↔ this project', () => {
  // Unity is left-handed (Z forward); mirroring Z maps it to this project's right-handed frame.
  const vecFromUnity = (v: Vec3Like) => ({ x: v.x, y: v.y, z: -v.z });
  const quatFromUnity = (q: Quaternion) => new Quaternion(-q.x, -q.y, q.z, q.w);

  test('the written conversion carries every rotation of every vector', carriesEveryRotation(quatFromUnity, vecFromUnity));
  test('a positive turn about +Y is a right turn in Unity and a left turn here', () => {
    const q = Quaternion.fromAxisAngle({ x: 0, y: 1, z: 0 }, degToRad(90)); // same numbers as Quaternion.Euler(0, 90, 0)
    // Unity: forward is +Z, right is +X.
    expect(close(q.rotate({ x: 0, y: 0, z: 1 }), { x: 1, y: 0, z: 0 })).toBe(true);
    // Here: forward is −Z, left is −X.
    expect(close(q.rotate({ x: 0, y: 0, z: -1 }), { x: -1, y: 0, z: 0 })).toBe(true);
  });
  test('Quaternion.Euler(x, y, z) (Z, then X, then Y) is fromEuler([y, x, z], "YXZ")', () => {
    const [x, y, z] = [30, 40, 50].map(degToRad);
    const rot = (axis: Vec3Like, a: number) => Quaternion.fromAxisAngle(axis, a);
    const unity = rot({ x: 0, y: 1, z: 0 }, y).mul(rot({ x: 1, y: 0, z: 0 }, x)).mul(rot({ x: 0, y: 0, z: 1 }, z));
    expect(Quaternion.fromEuler([y, x, z], 'YXZ').equalsRotation(unity, 1e-12)).toBe(true);
  });
});

describe('slide 73: Unreal ↔ this project', () => {
  // Unreal: left-handed, Z up, X forward, Y right. Here: right-handed, Y up, X right, −Z forward.
  const vecFromUnreal = (v: Vec3Like) => ({ x: v.y, y: v.z, z: -v.x });
  const quatFromUnreal = (q: Quaternion) => new Quaternion(-q.y, -q.z, q.x, q.w);

  test('the written conversion carries every rotation of every vector', carriesEveryRotation(quatFromUnreal, vecFromUnreal));
  test('forward, right and up land where they should', () => {
    expect(vecFromUnreal({ x: 1, y: 0, z: 0 })).toEqual({ x: 0, y: 0, z: -1 });
    expect(vecFromUnreal({ x: 0, y: 1, z: 0 })).toEqual({ x: 1, y: 0, z: -0 });
    expect(vecFromUnreal({ x: 0, y: 0, z: 1 })).toEqual({ x: 0, y: 1, z: -0 });
  });
  test('FRotator(Pitch, Yaw, Roll): yaw turns right, pitch raises the nose (the negated signs of the slide)', () => {
    const fromRotator = (pitch: number, yaw: number, roll: number) => Quaternion.fromEuler([yaw, -pitch, -roll].map(degToRad), 'ZYX');
    // Positive yaw: forward (+X) turns towards right (+Y), in Unreal's own axes.
    expect(close(fromRotator(0, 90, 0).rotate({ x: 1, y: 0, z: 0 }), { x: 0, y: 1, z: 0 })).toBe(true);
    // Positive pitch: forward (+X) turns towards up (+Z).
    expect(close(fromRotator(90, 0, 0).rotate({ x: 1, y: 0, z: 0 }), { x: 0, y: 0, z: 1 })).toBe(true);
    // Unreal's FRotator::Quaternion closed form, for a random rotator.
    const [p, y, r] = [20, -35, 50];
    const [SP, CP] = [Math.sin(degToRad(p) / 2), Math.cos(degToRad(p) / 2)];
    const [SY, CY] = [Math.sin(degToRad(y) / 2), Math.cos(degToRad(y) / 2)];
    const [SR, CR] = [Math.sin(degToRad(r) / 2), Math.cos(degToRad(r) / 2)];
    const unreal = new Quaternion(CR * SP * SY - SR * CP * CY, -CR * SP * CY - SR * CP * SY, CR * CP * SY - SR * SP * CY, CR * CP * CY + SR * SP * SY);
    expect(fromRotator(p, y, r).equalsRotation(unreal, 1e-12)).toBe(true);
  });
});

describe('slide 74: OpenGL', () => {
  test('glRotatef(90, 0, 1, 0) is a turn to the left, as fromAxisAngle with radians', () => {
    const q = Quaternion.fromAxisAngle({ x: 0, y: 2, z: 0 }, degToRad(90)); // glRotatef normalizes the axis too
    expect(close(q.rotate({ x: 0, y: 0, z: -1 }), { x: -1, y: 0, z: 0 })).toBe(true);
  });
});

describe('slide 59 notes: the expected answers', () => {
  test('turnabout ±j, identity ±1, 90° left (√2/2)(j + 1), 45° left = nlerp at ½', () => {
    const up = { x: 0, y: 1, z: 0 };
    expect(Quaternion.fromAxisAngle(up, Math.PI).equalsRotation(new Quaternion(0, 1, 0, 0), 1e-12)).toBe(true);
    const p = new Quaternion(0, 1, 0, 0).mul(new Quaternion(2, 3, 4, 0)).mul(new Quaternion(0, -1, 0, 0));
    expect([p.x, p.y, p.z, p.w]).toEqual([expect.closeTo(-2, 12), expect.closeTo(3, 12), expect.closeTo(-4, 12), expect.closeTo(0, 12)]);
    const left90 = new Quaternion(0, Math.SQRT1_2, 0, Math.SQRT1_2);
    expect(Quaternion.fromAxisAngle(up, Math.PI / 2).equalsRotation(left90, 1e-12)).toBe(true);
    const mid = Quaternion.identity().add(left90).normalize();
    expect(Quaternion.fromAxisAngle(up, Math.PI / 4).equalsRotation(mid, 1e-12)).toBe(true);
  });
});

describe('slide 64: conversions', () => {
  test('quaternion → axis + angle by atan2, after flipping to d ≥ 0', () => {
    fc.assert(
      fc.property(unitQuaternion, (q0) => {
        const q = q0.w < 0 ? q0.neg() : q0;
        const len = Math.hypot(q.x, q.y, q.z);
        fc.pre(len > 1e-6);
        const angle = 2 * Math.atan2(len, q.w);
        const { axis, angle: expected } = q0.toAxisAngle();
        expect(angle).toBeCloseTo(expected, 10);
        expect(close(axis, { x: q.x / len, y: q.y / len, z: q.z / len }, 1e-9)).toBe(true);
        expect(angle).toBeLessThanOrEqual(Math.PI + 1e-12);
      }),
      { numRuns: 300 },
    );
  });
  test('intrinsic YXZ Euler angles are q_Y(α)·q_X(β)·q_Z(γ), with q_Y(α) = sin(α/2) j + cos(α/2)', () => {
    fc.assert(
      fc.property(fc.double({ min: -3, max: 3, noNaN: true }), fc.double({ min: -1.5, max: 1.5, noNaN: true }), fc.double({ min: -3, max: 3, noNaN: true }), (a, b, c) => {
        const qY = new Quaternion(0, Math.sin(a / 2), 0, Math.cos(a / 2));
        const qX = new Quaternion(Math.sin(b / 2), 0, 0, Math.cos(b / 2));
        const qZ = new Quaternion(0, 0, Math.sin(c / 2), Math.cos(c / 2));
        expect(qY.mul(qX).mul(qZ).equalsRotation(Quaternion.fromEuler([a, b, c], 'YXZ'), 1e-12)).toBe(true);
      }),
      { numRuns: 300 },
    );
  });
  test('the rotation vector is α â and q = exp(r/2)', () => {
    fc.assert(
      fc.property(unitQuaternion, (q) => {
        const r = q.toRotationVector();
        const { axis, angle } = q.toAxisAngle();
        expect(close(r, { x: axis.x * angle, y: axis.y * angle, z: axis.z * angle }, 1e-9)).toBe(true);
        expect(new Quaternion(r.x / 2, r.y / 2, r.z / 2, 0).exp().equalsRotation(q, 1e-9)).toBe(true);
        expect(Quaternion.fromRotationVector(r).equalsRotation(q, 1e-9)).toBe(true);
      }),
      { numRuns: 300 },
    );
  });
});
