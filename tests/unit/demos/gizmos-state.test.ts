import { describe, expect, test } from 'vitest';
import { Quaternion, Vec3, degToRad } from '../../../src/math';
import {
  MAX_OFFSET,
  MAX_SCALE,
  MIN_SCALE,
  formatNumber,
  identityTransform,
  modelMatrix,
  nudgeRotation,
  nudgeScale,
  nudgeTranslation,
  rotationFromEulerDeg,
  transformReadout,
} from '../../../src/demos/gizmos-state';

const deg = degToRad;

describe('rotation nudges', () => {
  test('15° about world Y from the identity is the slide-55 quaternion', () => {
    const q = nudgeRotation(Quaternion.identity(), 'y', deg(15), 'world');
    expect(q).toEqualQuaternion(new Quaternion(0, Math.sin(deg(7.5)), 0, Math.cos(deg(7.5))), 1e-15);
  });

  test('world and local nudges differ after a first rotation, and match the order of slide 54', () => {
    const first = Quaternion.fromAxisAngle(new Vec3(1, 0, 0), deg(90));
    const world = nudgeRotation(first, 'y', deg(90), 'world');
    const local = nudgeRotation(first, 'y', deg(90), 'local');
    expect(world).toEqualRotation(Quaternion.fromAxisAngle(new Vec3(0, 1, 0), deg(90)).mul(first), 1e-12);
    expect(local).toEqualRotation(first.mul(Quaternion.fromAxisAngle(new Vec3(0, 1, 0), deg(90))), 1e-12);
    expect(world.equalsRotation(local, 1e-6)).toBe(false);
  });

  test('24 nudges of 15° make a full turn and come back, staying unit length', () => {
    let q = Quaternion.identity();
    for (let i = 0; i < 24; i++) q = nudgeRotation(q, 'z', deg(15), 'local');
    expect(q.norm()).toBeCloseTo(1, 14);
    expect(q).toEqualRotation(Quaternion.identity(), 1e-12);
  });

  test('a bad axis is refused with a message', () => {
    expect(() => nudgeRotation(Quaternion.identity(), 'w' as 'x', 1, 'world')).toThrow(/axis must be 'x', 'y' or 'z'/);
  });
});

describe('translation and scale nudges', () => {
  test('a local translation follows the model’s rotated axis', () => {
    const q = Quaternion.fromAxisAngle(new Vec3(0, 1, 0), deg(90)); // the model's X now points along −Z
    expect(nudgeTranslation(Vec3.zero(), 'x', 1, 'local', q)).toEqualVec3(new Vec3(0, 0, -1), 1e-12);
    expect(nudgeTranslation(Vec3.zero(), 'x', 1, 'world', q)).toEqualVec3(new Vec3(1, 0, 0));
  });

  test('translations are clamped to the visible box', () => {
    expect(nudgeTranslation(new Vec3(MAX_OFFSET, 0, 0), 'x', 1, 'world', Quaternion.identity()).x).toBe(MAX_OFFSET);
  });

  test('per-axis scale changes one factor, uniform scale all three', () => {
    expect(nudgeScale(new Vec3(1, 1, 1), 'y', 2)).toEqualVec3(new Vec3(1, 2, 1));
    expect(nudgeScale(new Vec3(1, 2, 3), 'uniform', 0.5)).toEqualVec3(new Vec3(0.5, 1, 1.5));
  });

  test('scale stays within its limits and refuses a factor ≤ 0', () => {
    expect(nudgeScale(new Vec3(MIN_SCALE, 1, 1), 'x', 0.5).x).toBe(MIN_SCALE);
    expect(nudgeScale(new Vec3(MAX_SCALE, 1, 1), 'uniform', 2).x).toBe(MAX_SCALE);
    expect(() => nudgeScale(new Vec3(1, 1, 1), 'x', 0)).toThrow(/positive finite/);
  });
});

describe('readouts', () => {
  test('the identity reads q = 1, zero Euler angles, the identity matrix', () => {
    const r = transformReadout(identityTransform(), 'XYZ');
    expect(r.quaternion).toEqualQuaternion(Quaternion.identity());
    expect(r.eulerDeg).toEqual([0, 0, 0]);
    expect(r.angleDeg).toBe(0);
    expect(r.matrix).toEqual([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]);
  });

  test('Euler angles in the chosen sequence reproduce the rotation', () => {
    const q = Quaternion.fromEuler([deg(20), deg(-35), deg(50)], 'YXZ');
    const r = transformReadout({ ...identityTransform(), quaternion: q }, 'YXZ');
    expect(r.eulerDeg[0]).toBeCloseTo(20, 10);
    expect(r.eulerDeg[1]).toBeCloseTo(-35, 10);
    expect(r.eulerDeg[2]).toBeCloseTo(50, 10);
    expect(r.gimbalLock).toBe(false);
    const xyz = transformReadout({ ...identityTransform(), quaternion: q }, 'XYZ');
    expect(rotationFromEulerDeg(xyz.eulerDeg, 'XYZ')).toEqualRotation(q, 1e-12);
  });

  test('a 90° middle angle is reported as gimbal lock', () => {
    const q = Quaternion.fromEuler([deg(10), deg(90), deg(0)], 'XYZ');
    expect(transformReadout({ ...identityTransform(), quaternion: q }, 'XYZ').gimbalLock).toBe(true);
  });

  test('the model matrix is T·R·S: columns are the rotated axes times the scale, translation last', () => {
    const q = Quaternion.fromAxisAngle(new Vec3(0, 0, 1), deg(90));
    const m = modelMatrix({ position: new Vec3(1, 2, 3), quaternion: q, scale: new Vec3(2, 1, 1) });
    const expected = [[0, -1, 0, 1], [2, 0, 0, 2], [0, 0, 1, 3], [0, 0, 0, 1]];
    m.forEach((row, i) => row.forEach((v, j) => expect(v).toBeCloseTo(expected[i][j], 14)));
  });

  test('the quaternion readout keeps the sign the editing produced (−q is the same rotation)', () => {
    const q = Quaternion.fromAxisAngle(new Vec3(0, 1, 0), deg(30)).neg();
    const r = transformReadout({ ...identityTransform(), quaternion: q }, 'XYZ');
    expect(r.quaternion.w).toBeLessThan(0);
    expect(r.eulerDeg[1]).toBeCloseTo(30, 10);
    expect(r.angleDeg).toBeCloseTo(30, 10);
  });

  test('typed Euler angles that are not numbers are refused, naming the field', () => {
    expect(() => rotationFromEulerDeg([0, Number.NaN, 0], 'YXZ')).toThrow(/second Euler angle \(X\)/);
  });

  test('numbers are formatted with a real minus sign and no −0', () => {
    expect(formatNumber(-0.5)).toBe('−0.500');
    expect(formatNumber(-0.0001)).toBe('0.000');
    expect(formatNumber(1, 1)).toBe('1.0');
  });
});
