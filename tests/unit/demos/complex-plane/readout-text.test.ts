import { describe, expect, test } from 'vitest';
import { plural, powerText } from '../../../../src/demos/complex-plane/state';

describe('complex-plane readout wording', () => {
  test('one multiplication is singular, more are plural', () => {
    expect(plural(1, 'multiplication')).toBe('1 multiplication');
    expect(plural(2, 'multiplication')).toBe('2 multiplications');
    expect(plural(0, 'step')).toBe('0 steps');
  });

  test('powers are written as on the slides: no exponent 1, superscript digits otherwise', () => {
    expect(powerText('z·c', 1)).toBe('z·c');
    expect(powerText('z·c', 2)).toBe('z·c²');
    expect(powerText('z·c', 12)).toBe('z·c¹²');
  });
});
