import { describe, expect, test } from 'vitest';
import { read, readReal } from '../../../src/notation';

/** The value of `text` in the engine dialect, or the error message. */
const real = (text: string): number => {
  const r = readReal(text, { engine: true });
  if (!r.ok) throw new Error(r.error.message);
  return r.value;
};
const quaternion = (text: string) => {
  const r = read(text, [], {}, { engine: true });
  if (!r.ok) throw new Error(r.error.message);
  return [r.value.x, r.value.y, r.value.z, r.value.w].map((v) => v + 0);
};

describe('the engine dialect (the playground boxes and paste box)', () => {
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
    expect(real(text)).toBeCloseTo(value, 14);
  });

  test('quaternion units follow the Hamilton product: i j = k, j i = −k, i² = −1 (slide 48)', () => {
    expect(quaternion('i j')).toEqual([0, 0, 1, 0]);
    expect(quaternion('j i')).toEqual([0, 0, -1, 0]);
    expect(quaternion('i i')).toEqual([0, 0, 0, -1]);
    expect(quaternion('(√2/2)(j + 1)').map((v) => +v.toFixed(15))).toEqual([0, +Math.SQRT1_2.toFixed(15), 0, +Math.SQRT1_2.toFixed(15)]);
  });

  test.each([
    ['', /is empty/],
    ['abc', /unknown name "abc"/],
    ['j', /quaternion unit; this field takes a real number/],
    ['1 +', /ends too early/],
    ['(1', /never closed/],
    ['1/0', /division by zero/],
    ['2 $', /unexpected character "\$"/],
    ['0,5', /use a point, not a comma/],
    ['sqrt(-1)', /sqrt of a negative number/],
    ['(1, 2, 3)', /one number, not a vector/],
  ])('"%s" is rejected: %s', (text, message) => {
    const r = readReal(text, { engine: true });
    expect(r.ok).toBe(false);
    if (!r.ok) expect(r.error.message).toMatch(message);
  });

  test('engine literals are only read in the engine dialect: in an exercise answer 2f is a typo', () => {
    expect(readReal('0.5f').ok).toBe(false);
    expect(readReal('Mathf.PI').ok).toBe(false);
    expect(real('0.5f')).toBe(0.5);
  });
});
