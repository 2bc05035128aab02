import { describe, expect, test } from 'vitest';
import { Quaternion, Vec3, degToRad } from '../../../../src/math';
import {
  MAX_OFFSET,
  NUDGE,
  applyNudge,
  keyAction,
  MAX_SCALE,
  MIN_SCALE,
  identityTransform,
  modelMatrix,
  nudgeRotation,
  nudgeScale,
  nudgeTranslation,
  rotationFromEulerDeg,
  transformReadout,
} from '../../../../src/demos/gizmos/state';
import { formatFixed } from '../../../../src/notation/print';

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
    expect(formatFixed(-0.5, 3)).toBe('−0.500');
    expect(formatFixed(-0.0001, 3)).toBe('0.000');
    expect(formatFixed(1, 1)).toBe('1.0');
  });
});

describe('keyboard operation', () => {
  test('W, E, R pick the gizmo and Q toggles the space', () => {
    expect(keyAction('w')).toEqual({ kind: 'mode', mode: 'translate' });
    expect(keyAction('E')).toEqual({ kind: 'mode', mode: 'rotate' });
    expect(keyAction('r')).toEqual({ kind: 'mode', mode: 'scale' });
    expect(keyAction('q')).toEqual({ kind: 'space' });
  });

  test('arrows and Page Up/Down choose the axis and the direction; other keys do nothing', () => {
    expect(keyAction('ArrowRight')).toEqual({ kind: 'nudge', axis: 'x', sign: 1 });
    expect(keyAction('ArrowDown')).toEqual({ kind: 'nudge', axis: 'y', sign: -1 });
    expect(keyAction('PageUp')).toEqual({ kind: 'nudge', axis: 'z', sign: 1 });
    expect(keyAction('+')).toEqual({ kind: 'nudge', axis: 'uniform', sign: 1 });
    expect(keyAction('a')).toBeNull();
  });

  test('a nudge rotates, moves or scales depending on the mode', () => {
    const start = identityTransform();
    const turned = applyNudge(start, 'rotate', 'y', 1, 'world');
    expect(turned.quaternion.toAxisAngle().angle).toBeCloseTo(deg(NUDGE.rotateDeg), 14);
    expect(turned.position).toEqualVec3(start.position);
    const moved = applyNudge(start, 'translate', 'z', -1, 'world');
    expect(moved.position).toEqualVec3(new Vec3(0, 0, -NUDGE.translate));
    const scaled = applyNudge(start, 'scale', 'x', 1, 'local');
    expect(scaled.scale).toEqualVec3(new Vec3(NUDGE.scaleFactor, 1, 1));
    const uniform = applyNudge(start, 'rotate', 'uniform', -1, 'world');
    expect(uniform.scale.x).toBeCloseTo(1 / NUDGE.scaleFactor, 14);
    expect(uniform.quaternion).toEqualQuaternion(start.quaternion);
  });
});
