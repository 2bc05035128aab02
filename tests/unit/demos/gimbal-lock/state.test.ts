import { describe, expect, test } from 'vitest';
import fc from 'fast-check';
import { degToRad, isProperEuler, Quaternion } from '../../../../src/math';
import {
  GIMBAL_SEQUENCES,
  lineAngleDeg,
  lockStatus,
  nearestLockAngleDeg,
  parseGimbalState,
  ringQuaternions,
  sliderAxes,
  stateFromQuaternion,
  stateQuaternion,
  defaultState,
} from '../../../../src/demos/gimbal-lock/state';

const angle = fc.double({ min: -180, max: 180, noNaN: true });

describe('the gimbal draws exactly the Euler rotation', () => {
  test.each(GIMBAL_SEQUENCES)('%s: the inner ring (the model) is fromEuler([a, b, c])', (seq) => {
    fc.assert(
      fc.property(angle, angle, angle, (a, b, c) => {
        const rad: [number, number, number] = [degToRad(a), degToRad(b), degToRad(c)];
        expect(ringQuaternions(seq, rad)[2]).toEqualRotation(Quaternion.fromEuler(rad, seq), 1e-12);
      }),
      { numRuns: 200 },
    );
  });
});

describe('gimbal-lock detection per sequence', () => {
  test.each(['XYZ', 'YXZ', 'ZYX', 'XZY', 'YZX', 'ZXY'] as const)('%s (Tait–Bryan) locks at b = ±90° and not at 45°', (seq) => {
    expect(lockStatus({ seq, anglesDeg: [20, 90, 30] }).level).toBe('locked');
    expect(lockStatus({ seq, anglesDeg: [-70, -90, 10] }).level).toBe('locked');
    expect(lockStatus({ seq, anglesDeg: [20, 45, 30] }).level).toBe('free');
    expect(lockStatus({ seq, anglesDeg: [20, 0, 30] }).level).toBe('free');
    expect(lockStatus({ seq, anglesDeg: [20, 84, 30] }).level).toBe('near');
  });
  test.each(['ZXZ', 'XYX', 'XZX', 'YXY', 'YZY', 'ZYZ'] as const)('%s (proper Euler) locks at b = 0° and 180° and not at 45° or 90°', (seq) => {
    expect(lockStatus({ seq, anglesDeg: [20, 0, 30] }).level).toBe('locked');
    expect(lockStatus({ seq, anglesDeg: [20, 180, 30] }).level).toBe('locked');
    expect(lockStatus({ seq, anglesDeg: [20, 45, 30] }).level).toBe('free');
    expect(lockStatus({ seq, anglesDeg: [20, 90, 30] }).level).toBe('free');
  });
  test.each(GIMBAL_SEQUENCES)('%s: the angle between the a and c axes is the distance of b from its singular value', (seq) => {
    fc.assert(
      fc.property(angle, fc.double({ min: 0, max: 1, noNaN: true }), angle, (a, t, c) => {
        const b = isProperEuler(seq) ? 180 * t : -90 + 180 * t;
        const distance = isProperEuler(seq) ? Math.min(b, 180 - b) : 90 - Math.abs(b);
        expect(lockStatus({ seq, anglesDeg: [a, b, c] }).axesAngleDeg).toBeCloseTo(distance, 9);
      }),
      { numRuns: 200 },
    );
  });
  test.each(GIMBAL_SEQUENCES)('%s: the geometric lock agrees with src/math toEuler(seq).gimbalLock', (seq) => {
    const lockB = isProperEuler(seq) ? 180 : 90;
    expect(stateQuaternion({ seq, anglesDeg: [20, lockB, 30] }).toEuler(seq).gimbalLock).toBe(true);
    expect(stateQuaternion({ seq, anglesDeg: [20, 45, 30] }).toEuler(seq).gimbalLock).toBe(false);
  });
  test.each(GIMBAL_SEQUENCES)('%s: at gimbal lock, sliders a and c turn the model about the same axis (one degree of freedom lost)', (seq) => {
    const lockB = isProperEuler(seq) ? 0 : 90;
    const axes = sliderAxes(seq, [degToRad(20), degToRad(lockB), degToRad(30)]);
    expect(lineAngleDeg(axes[0], axes[2])).toBeCloseTo(0, 9);
    const moveA = stateQuaternion({ seq, anglesDeg: [20 + 25, lockB, 30] });
    const sign = Math.sign(axes[0].dot(axes[2]));
    const moveC = stateQuaternion({ seq, anglesDeg: [20, lockB, 30 + sign * 25] });
    expect(moveA).toEqualRotation(moveC, 1e-12);
    // Away from the lock the same two moves give different orientations.
    const freeA = stateQuaternion({ seq, anglesDeg: [45, 45, 30] });
    const freeC = stateQuaternion({ seq, anglesDeg: [20, 45, 55] });
    expect(freeA.equalsRotation(freeC, 1e-6)).toBe(false);
  });
});

describe('go to gimbal lock and the quaternion copy', () => {
  test('"Go to gimbal lock" takes b to the nearest singular value', () => {
    expect(nearestLockAngleDeg('XYZ', 30)).toBe(90);
    expect(nearestLockAngleDeg('XYZ', -10)).toBe(-90);
    expect(nearestLockAngleDeg('ZXZ', 60)).toBe(0);
    expect(nearestLockAngleDeg('ZXZ', 120)).toBe(180);
  });
  test.each(GIMBAL_SEQUENCES)('%s: the angles read back from the quaternion reproduce it', (seq) => {
    fc.assert(
      fc.property(angle, fc.double({ min: 0.05, max: 0.95, noNaN: true }), angle, (a, t, c) => {
        const b = isProperEuler(seq) ? 180 * t : -90 + 180 * t;
        const q = stateQuaternion({ seq, anglesDeg: [a, b, c] });
        expect(stateQuaternion(stateFromQuaternion(q, seq))).toEqualRotation(q, 1e-12);
      }),
      { numRuns: 100 },
    );
  });
  test('the default pose is not locked in any sequence', () => {
    for (const seq of GIMBAL_SEQUENCES) expect(lockStatus(defaultState(seq)).level).toBe('free');
  });
});

describe('deep-link state', () => {
  test('reads seq (any case) and the three angles in degrees', () => {
    expect(parseGimbalState({ seq: 'zxz', a: '10', b: '0', c: '-20' })).toEqual({
      state: { seq: 'ZXZ', anglesDeg: [10, 0, -20] },
      problems: [],
    });
  });
  test('ignores what it cannot read and says why', () => {
    const { state, problems } = parseGimbalState({ seq: 'ABC', b: 'ninety', c: '' });
    expect(state).toEqual(defaultState('XYZ'));
    expect(problems).toHaveLength(3);
    expect(problems[0]).toContain('"ABC" is not one of');
    expect(problems[1]).toContain('b="ninety" is not a number');
  });
  test('clamps the middle angle into its range and says so', () => {
    const { state, problems } = parseGimbalState({ seq: 'XYZ', b: '120' });
    expect(state.anglesDeg[1]).toBe(90);
    expect(problems[0]).toContain('outside');
  });
});
