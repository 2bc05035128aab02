import fc from 'fast-check';
import { describe, expect, test } from 'vitest';
import { EULER_SEQUENCES, Quaternion } from '../../../../src/math';
import { DEFAULT_STATE, readState, stateHash, stateQuery } from '../../../../src/demos/playground/state';
import { parseQuery } from '../../../../src/app/router';
import { RUNS, rotation } from './arbitraries';

describe('the URL state #/demo/playground?q=x,y,z,w', () => {
  test('a state survives the trip through the link (to 1e-8, sign of q kept)', () => {
    fc.assert(
      fc.property(rotation, fc.constantFrom(...EULER_SEQUENCES), fc.constantFrom(2, 4, 8), (q, seq, digits) => {
        const hash = stateHash({ q, seq, digits });
        const query = parseQuery(hash.slice(hash.indexOf('?') + 1));
        const { state, problems } = readState(query);
        expect(problems).toEqual([]);
        expect(state.q).toEqualQuaternion(q, 1e-8);
        expect(state.seq).toBe(seq);
        expect(state.digits).toBe(digits);
      }),
      { numRuns: RUNS },
    );
  });

  test('the link of the 90° left turn reads like the quaternion, w last', () => {
    const q = new Quaternion(0, Math.SQRT1_2, 0, Math.SQRT1_2);
    expect(stateQuery({ q, seq: 'XYZ', digits: 4 })).toBe('q=0,0.70710678,0,0.70710678');
    expect(stateQuery({ q, seq: 'zxz', digits: 6 })).toBe('q=0,0.70710678,0,0.70710678&seq=zxz&digits=6');
  });

  test('no query gives the default state; a non-unit q is normalized', () => {
    expect(readState({}).state).toEqual(DEFAULT_STATE);
    expect(readState({ q: '0,2,0,2' }).state.q).toEqualQuaternion(new Quaternion(0, Math.SQRT1_2, 0, Math.SQRT1_2), 1e-15);
  });

  test.each([
    [{ q: '1,2,3' }, /not four numbers x,y,z,w/],
    [{ q: '1,a,0,0' }, /not four numbers/],
    [{ q: '0,0,0,0' }, /zero quaternion/],
    [{ seq: 'XYY' }, /not one of the 24 Euler sequences/],
    [{ digits: '7' }, /not one of 2, 3, 4, 5, 6, 8/],
  ])('a bad link %o is reported and the default is used', (query, message) => {
    const { state, problems } = readState(query);
    expect(problems).toHaveLength(1);
    expect(problems[0]).toMatch(message);
    if ('q' in query) expect(state.q).toEqualQuaternion(DEFAULT_STATE.q);
  });
});
