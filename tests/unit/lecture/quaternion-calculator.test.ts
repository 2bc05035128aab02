import fc from 'fast-check';
import { describe, expect, test } from 'vitest';
import { readQuaternion } from '../../../src/lecture/quaternion-calculator';

const ok = (text: string) => {
  const r = readQuaternion(text);
  if (!r.ok) throw new Error(`${text}: ${r.error.message}`);
  const { x, y, z, w } = r.value;
  return { x: x + 0, y: y + 0, z: z + 0, w: w + 0 };
};

describe('reading a quaternion typed into the slide-52 calculator', () => {
  test('the slides\' notation, in any term order', () => {
    expect(ok('2i - j + 0.5k + 1')).toEqual({ x: 2, y: -1, z: 0.5, w: 1 });
    expect(ok('1 + 0.5 k - j + 2 i')).toEqual({ x: 2, y: -1, z: 0.5, w: 1 });
    expect(ok('0.7071 j + 0.7071')).toEqual({ x: 0, y: 0.7071, z: 0, w: 0.7071 });
  });
  test('bare units, signs, a unicode minus and multiplication signs', () => {
    expect(ok('k')).toEqual({ x: 0, y: 0, z: 1, w: 0 });
    expect(ok('-i')).toEqual({ x: -1, y: 0, z: 0, w: 0 });
    expect(ok('−3')).toEqual({ x: 0, y: 0, z: 0, w: -3 });
    expect(ok('2*i + 3·j - 1e-1×k')).toEqual({ x: 2, y: 3, z: -0.1, w: 0 });
    expect(ok('i + i')).toEqual({ x: 2, y: 0, z: 0, w: 0 });
  });
  test('everything an exercise answer may be: the slides\' own (√2/2)(j + 1) and j*i', () => {
    const left = ok('(√2/2)(j + 1)');
    expect(left.y).toBeCloseTo(Math.SQRT1_2, 15);
    expect(left.w).toBeCloseTo(Math.SQRT1_2, 15);
    expect(left.x).toBe(0);
    expect(left.z).toBe(0);
    expect(ok('j*i')).toEqual({ x: 0, y: 0, z: -1, w: 0 });
    expect(ok('ij')).toEqual({ x: 0, y: 0, z: 1, w: 0 });
    expect(ok('(x: 0, y: 1, z: 0, w: 0)')).toEqual({ x: 0, y: 1, z: 0, w: 0 });
    expect(ok('w: 0, x: 0, y: 1, z: 0')).toEqual({ x: 0, y: 1, z: 0, w: 0 });
    // As in the exercises, four bare numbers are never guessed as (x, y, z, w) or (w, x, y, z).
    const bare = readQuaternion('(0, 1, 0, 0)');
    expect(bare.ok).toBe(false);
    if (!bare.ok) expect(bare.error.message).toMatch(/label them/);
  });
  test('unreadable input says what and where', () => {
    const cases: [string, RegExp, number][] = [
      ['', /the answer is empty/, 1],
      ['2i + ', /ends too early/, 6],
      ['2x', /unknown name "x"/, 2],
      ['2 *', /ends too early/, 4],
      ['(1 + j', /never closed/, 1],
    ];
    for (const [text, message, position] of cases) {
      const r = readQuaternion(text);
      expect(r.ok, text).toBe(false);
      if (!r.ok) {
        expect(r.error.message, text).toMatch(message);
        expect(r.error.position, text).toBe(position);
      }
    }
  });
  test('whatever four numbers are written out, they are read back exactly', () => {
    const num = fc.double({ min: -1e6, max: 1e6, noNaN: true, noDefaultInfinity: true }).map((v) => Math.round(v * 1000) / 1000);
    fc.assert(
      fc.property(num, num, num, num, (x, y, z, w) => {
        const term = (v: number, u: string) => `${v < 0 ? '-' : '+'} ${Math.abs(v)}${u}`;
        const text = [term(x, 'i'), term(y, ' j'), term(z, '*k'), term(w, '')].join(' ');
        expect(ok(text)).toEqual({ x: x + 0, y: y + 0, z: z + 0, w: w + 0 });
      }),
      { numRuns: 500 },
    );
  });
});
