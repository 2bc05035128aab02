/**
 * The orientation answer's keys turn about the world's axes, as the buttons' labels say: ← is a left
 * turn about up (+Y), → a right turn, ↑ lifts the nose, Shift gives the larger step, and the one
 * match-orientation exercise (120° to the left) is a handful of presses.
 */
import { describe, expect, test } from 'vitest';
import { Quaternion, Vec3 } from '../../../../src/math';
import { KEY_BIG_STEP_DEG, KEY_STEP_DEG, ORIENTATION_KEYS_HELP, orientationKeyTurn } from '../../../../src/exercises/widget/orientation-keys';
import { quat as Qm, type Q } from '../../../../src/notation';

const toMath = (q: Q): Quaternion => new Quaternion(q.x, q.y, q.z, q.w);
const turn = (key: string, shift = false): Quaternion => toMath(orientationKeyTurn(key, shift)!);
const deg = (rad: number): number => (rad * 180) / Math.PI;

describe('orientationKeyTurn', () => {
  test('← turns to the left about world up: counter-clockwise seen from above', () => {
    const left = turn('ArrowLeft');
    const { axis, angle } = left.toAxisAngle();
    expect(axis.y).toBeCloseTo(1, 12);
    expect(deg(angle)).toBeCloseTo(KEY_STEP_DEG, 10);
    // Counter-clockwise seen from above (+Y): the direction +X goes towards −Z, the nose +Z towards +X.
    expect(left.rotate(new Vec3(1, 0, 0)).z).toBeLessThan(0);
    expect(left.rotate(new Vec3(0, 0, 1)).x).toBeGreaterThan(0);
    // → is the same turn the other way.
    expect(turn('ArrowRight').mul(left).angleTo(Quaternion.identity())).toBeCloseTo(0, 12);
  });

  test('↑ lifts the nose and ↓ lowers it, about world X; Page Up / Page Down turn about world Z', () => {
    expect(turn('ArrowUp').rotate(new Vec3(0, 0, 1)).y).toBeGreaterThan(0);
    expect(turn('ArrowDown').rotate(new Vec3(0, 0, 1)).y).toBeLessThan(0);
    expect(Math.abs(turn('ArrowUp').toAxisAngle().axis.x)).toBeCloseTo(1, 12);
    const pageUp = turn('PageUp');
    expect(pageUp.toAxisAngle().axis.z).toBeCloseTo(1, 12);
    expect(pageUp.rotate(new Vec3(1, 0, 0)).y).toBeGreaterThan(0); // counter-clockwise seen from +Z
    expect(turn('PageDown').mul(pageUp).angleTo(Quaternion.identity())).toBeCloseTo(0, 12);
  });

  test('Shift gives the larger step; other keys turn nothing', () => {
    expect(KEY_BIG_STEP_DEG).toBeGreaterThan(KEY_STEP_DEG);
    for (const key of ['ArrowLeft', 'ArrowRight', 'ArrowUp', 'ArrowDown', 'PageUp', 'PageDown']) {
      expect(deg(turn(key).toAxisAngle().angle), key).toBeCloseTo(KEY_STEP_DEG, 10);
      expect(deg(turn(key, true).toAxisAngle().angle), `Shift+${key}`).toBeCloseTo(KEY_BIG_STEP_DEG, 10);
    }
    for (const key of ['Enter', ' ', 'a', 'Home', 'Tab']) expect(orientationKeyTurn(key, false)).toBeNull();
  });

  test('every turn about one axis comes within the 5° tolerance by keys alone, and 120° left takes four presses', () => {
    expect(KEY_STEP_DEG / 2).toBeLessThanOrEqual(5);
    const target = Quaternion.fromAxisAngle({ x: 0, y: 1, z: 0 }, (120 * Math.PI) / 180);
    let q: Q = Qm.ONE;
    for (let i = 0; i < 4; i++) q = Qm.mul(orientationKeyTurn('ArrowLeft', true)!, q);
    expect(deg(toMath(q).angleTo(target))).toBeLessThan(1e-9);
    // The fewest presses to any angle about Y, 0°…180°, within 5°: never more than a handful.
    for (let a = 0; a <= 180; a++) {
      const big = Math.floor(a / KEY_BIG_STEP_DEG);
      const rest = a - big * KEY_BIG_STEP_DEG;
      const small = Math.round(rest / KEY_STEP_DEG);
      expect(Math.abs(rest - small * KEY_STEP_DEG), `${a}°`).toBeLessThanOrEqual(5);
      expect(big + small, `${a}°`).toBeLessThanOrEqual(8);
    }
  });

  test('the help says what each key does', () => {
    expect(ORIENTATION_KEYS_HELP).toMatch(/← → turn left and right about up \(Y\)/);
    expect(ORIENTATION_KEYS_HELP).toContain(`${KEY_BIG_STEP_DEG}° with Shift`);
  });
});
