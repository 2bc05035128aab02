/**
 * The deep-link readers of the demos whose state used to be read inside `mount`: every key is read
 * in the pure state.ts, a bad value falls back to the default and is named in `problems`.
 */
import { describe, expect, test } from 'vitest';
import { defaultDoubleCoverState, parseDoubleCoverState } from '../../../src/demos/double-cover/state';
import { defaultGizmosState, parseGizmosState } from '../../../src/demos/gizmos/state';
import { defaultSlerpNlerpState, parseSlerpNlerpState } from '../../../src/demos/slerp-nlerp/state';

describe('double-cover deep links', () => {
  test('reads alpha, axis, copy and untangle', () => {
    expect(parseDoubleCoverState({ alpha: '360', axis: 'diagonal', copy: '1', untangle: '50' })).toEqual({
      state: { alphaDeg: 360, axis: 'diagonal', showCopy: true, untangle: 0.5 },
      problems: [],
    });
  });
  test('no link gives the defaults; bad values are ignored and named', () => {
    expect(parseDoubleCoverState({}).state).toEqual(defaultDoubleCoverState());
    const { state, problems } = parseDoubleCoverState({ alpha: '800', axis: 'w', untangle: 'x', copy: 'yes' });
    expect(state).toEqual(defaultDoubleCoverState());
    expect(problems).toEqual(['alpha="800" is not a number from 0 to 720', 'axis="w" is not one of y, x, z, diagonal', 'untangle="x" is not a number from 0 to 100']);
  });
});

describe('slerp-nlerp deep links', () => {
  test('reads preset, t and shortest', () => {
    expect(parseSlerpNlerpState({ preset: 'negative', t: '0.5', shortest: '0' })).toEqual({ state: { preset: 'negative', t: 0.5, shortest: false }, problems: [] });
  });
  test('bad values are ignored and named', () => {
    const { state, problems } = parseSlerpNlerpState({ preset: 'round', t: '2' });
    expect(state).toEqual(defaultSlerpNlerpState());
    expect(problems).toEqual(['preset="round" is not one of quarter, wide, negative, tilted', 't="2" is not a number from 0 to 1']);
  });
});

describe('gizmos deep links', () => {
  test('reads mode, space and euler', () => {
    expect(parseGizmosState({ mode: 'scale', space: 'local', euler: 'ZYX' })).toEqual({ state: { mode: 'scale', space: 'local', sequence: 'ZYX' }, problems: [] });
  });
  test('bad values are ignored and named', () => {
    const { state, problems } = parseGizmosState({ mode: 'shear', space: 'screen', euler: 'XXX' });
    expect(state).toEqual(defaultGizmosState());
    expect(problems).toHaveLength(3);
    expect(problems[0]).toBe('mode="shear" is not one of rotate, translate, scale');
  });
});
