import { describe, expect, test } from 'vitest';
import { ExprError, evaluate, evaluateReal } from '../../../../src/demos/playground/expr';

describe('the expression reader', () => {
  test.each([
    ['0.7071', 0.7071],
    ['-.5', -0.5],
    ['1e-3', 0.001],
    ['90.0f', 90],
    ['√2/2', Math.SQRT1_2],
    ['sqrt(2) / 2', Math.SQRT1_2],
    ['pi/2', Math.PI / 2],
    ['Math.PI / 2', Math.PI / 2],
    ['Mathf.PI * 0.5f', Math.PI / 2],
    ['90 * Mathf.Deg2Rad', Math.PI / 2],
    ['glm::radians(90.0f)', Math.PI / 2],
    ['THREE.MathUtils.degToRad(45)', Math.PI / 4],
    ['45°', Math.PI / 4],
    ['cos(60°)', 0.5],
    ['2^3', 8],
    ['2 (3 + 1)', 8],
    ['−1', -1],
  ])('%s = %d', (text, value) => {
    expect(evaluateReal(text)).toBeCloseTo(value, 14);
  });

  test('quaternion units follow the Hamilton product: i j = k, j i = −k, i² = −1 (slide 48)', () => {
    expect(evaluate('i j', { quaternion: true })).toEqual([0, 0, 1, 0]);
    expect(evaluate('j i', { quaternion: true })).toEqual([0, 0, -1, 0]);
    expect(evaluate('i i', { quaternion: true })).toEqual([0, 0, 0, -1]);
    expect(evaluate('(√2/2)(j + 1)', { quaternion: true }).map((v) => +v.toFixed(15))).toEqual([0, +Math.SQRT1_2.toFixed(15), 0, +Math.SQRT1_2.toFixed(15)]);
  });

  test.each([
    ['', /it is empty/],
    ['abc', /unknown name "abc"/],
    ['j', /quaternion unit; this field takes a real number/],
    ['1 +', /ends too early/],
    ['(1', /expected "\)"/],
    ['1/0', /division by zero/],
    ['2 $', /unexpected character "\$"/],
    ['0,5', /use a point, not a comma/],
    ['sqrt(-1)', /not a finite number/],
  ])('"%s" is rejected: %s', (text, message) => {
    expect(() => evaluateReal(text)).toThrow(ExprError);
    expect(() => evaluateReal(text)).toThrow(message);
  });
});
