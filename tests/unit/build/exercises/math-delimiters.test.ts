import { describe, expect, test } from 'vitest';
import { unclosedMathLines } from '../../../../build/exercises/math-delimiters';

const lines = (text: string) => text.split('\n');

describe('unclosed $ in an exercise body', () => {
  test('closed inline and display formulas are fine, also across lines of one paragraph', () => {
    expect(unclosedMathLines(lines('A $q$ and $$\\theta$$.\nSpread $a +\nb$ here.\n\n$$\nx\n$$'), 10)).toEqual([]);
  });
  test('an inline formula not closed in its paragraph is reported at the line that opens it', () => {
    expect(unclosedMathLines(lines('First line.\nTurn about $+Y.\n\nNext paragraph $x$.'), 10)).toEqual([11]);
  });
  test('an open display formula is reported at its opening line', () => {
    expect(unclosedMathLines(lines('$$\n\\frac12\n\n## Solution\nj'), 5)).toEqual([5]);
  });
  test('code and escaped dollars are not math', () => {
    expect(unclosedMathLines(lines('Costs \\$5. Type `$x` here.\n```\necho $HOME\n```'), 1)).toEqual([]);
  });
});
