import fc from 'fast-check';
import { describe, expect, test } from 'vitest';
import { drawParams, evaluateArithmetic, formatNumber, interpolate, InterpolationError, paramValues } from '../../../../build/exercises/params';

describe('drawing parameters per seed', () => {
  const specs = { theta: { values: [15, 30, 45, 60, 90] }, n: { min: 1, max: 3, step: 1 } };

  test('is deterministic: the same id and seed always give the same values', () => {
    fc.assert(
      fc.property(fc.string({ minLength: 1, maxLength: 20 }), fc.integer({ min: 1, max: 1000 }), (id, seed) => {
        expect(drawParams(specs, id, seed)).toEqual(drawParams(specs, id, seed));
      }),
    );
  });

  test('pins the values of a known exercise (a changed generator would change every shared link)', () => {
    expect([1, 2, 3].map((seed) => drawParams({ theta: { values: [30, 60] } }, 'unknown-placeholder', seed).theta)).toEqual([60, 30, 60]);
  });

  test('walks a shuffled deck: the first seeds cover every combination before any repeats', () => {
    const seen = new Set(Array.from({ length: 15 }, (_, i) => JSON.stringify(drawParams(specs, 'deck', i + 1))));
    expect(seen.size).toBe(15);
    expect(drawParams(specs, 'deck', 16)).toEqual(drawParams(specs, 'deck', 1));
  });

  test('different exercises get different orders', () => {
    const order = (id: string) => Array.from({ length: 5 }, (_, i) => drawParams({ t: { values: [1, 2, 3, 4, 5] } }, id, i + 1).t).join();
    expect(order('left-turn')).not.toBe(order('complex-inverse'));
  });

  test('every drawn value belongs to its parameter', () => {
    fc.assert(
      fc.property(fc.integer({ min: 1, max: 10_000 }), (seed) => {
        const p = drawParams(specs, 'x', seed);
        expect(specs.theta.values).toContain(p.theta);
        expect([1, 2, 3]).toContain(p.n);
      }),
    );
  });

  test('ranges are exact at every step (no 0.1 drift) and include max', () => {
    expect(paramValues({ min: 0, max: 0.5, step: 0.1 })).toEqual([0, 0.1, 0.2, 0.3, 0.4, 0.5]);
  });

  test('no parameters: an empty record', () => {
    expect(drawParams({}, 'x', 3)).toEqual({});
  });
});

describe('interpolating {{ … }} into text', () => {
  test('values, arithmetic, degree trigonometry and fixed decimals', () => {
    expect(interpolate('turn {{theta}}° then {{ theta/2 }}°', { theta: 45 })).toBe('turn 45° then 22.5°');
    expect(interpolate('{{cosd(theta/2) | 4}}', { theta: 60 })).toBe('0.8660');
    expect(interpolate('{{a^2 + b^2}}', { a: 3, b: 4 })).toBe('25');
    expect(interpolate('{{ -x | 2 }}', { x: 0.001 })).toBe('0.00');
  });

  test('leaves LaTeX with a backslash inside double braces alone', () => {
    expect(interpolate('$\\frac{{\\sqrt2}}{2}$', {})).toBe('$\\frac{{\\sqrt2}}{2}$');
  });

  test('names an unknown parameter and the known ones', () => {
    expect(() => interpolate('{{phi}}', { theta: 1 })).toThrow(
      new InterpolationError('in {{phi}}: unknown parameter "phi" (the parameters are theta; for LaTeX braces write "{ {" instead of "{{")'),
    );
  });

  test('reports bad syntax, unknown functions and non-finite values', () => {
    expect(() => evaluateArithmetic('1 +', {})).toThrow('the expression ended early');
    expect(() => evaluateArithmetic('(1', {})).toThrow('expected ")" at the end');
    expect(() => evaluateArithmetic('foo(1)', {})).toThrow(/unknown function "foo"/);
    expect(() => evaluateArithmetic('1/0', {})).toThrow('the value is not a finite number (Infinity)');
    expect(() => interpolate('{{ x | many }}', { x: 1 })).toThrow('in {{ x | many }}: after "|" write a number of decimals (0–20), got "many"');
  });

  test('powers are right-associative and bind tighter than unary minus', () => {
    expect(evaluateArithmetic('2^3^2', {})).toBe(512);
    expect(evaluateArithmetic('-2^2', {})).toBe(-4);
  });

  test('formats without binary noise', () => {
    expect(formatNumber(0.1 + 0.2)).toBe('0.3');
    expect(formatNumber(-0)).toBe('0');
    expect(formatNumber(-0.0001, 2)).toBe('0.00');
  });

  test('never throws anything but InterpolationError on random placeholders', () => {
    fc.assert(
      fc.property(fc.string({ maxLength: 30 }), (inner) => {
        try {
          interpolate(`{{${inner}}}`, { theta: 30 });
        } catch (error) {
          expect(error).toBeInstanceOf(InterpolationError);
        }
      }),
      { numRuns: 2000 },
    );
  });
});
