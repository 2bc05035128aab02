import { describe, expect, test } from 'vitest';
import { Quaternion, Vec3, stereographic } from '../../../../src/math';
import {
  KEY_PAIRS,
  TURN_AXES,
  arcPoints,
  chordPoints,
  defaultHypersphereState,
  describeHypersphere,
  hypersphereState,
  interpolationAt,
  modelQuaternion,
  parseHypersphereState,
  pathRuns,
  poseReadout,
  rotationAt,
  type TurnAxis,
} from '../../../../src/demos/hypersphere/state';
import '../../matchers';

const axes = Object.keys(TURN_AXES) as TurnAxis[];
const q0 = Quaternion.identity();

describe('the deep link', () => {
  test('no keys: the defaults, no problems', () => {
    expect(parseHypersphereState({})).toEqual({ state: defaultHypersphereState(), problems: [] });
    expect(hypersphereState.defaults()).toEqual(defaultHypersphereState());
  });

  test('good values are read', () => {
    const { state, problems } = parseHypersphereState({ angle: '360', axis: 'xy', keys: 'tilted', t: '0.75', model: 'nlerp' });
    expect(problems).toEqual([]);
    expect(state).toEqual({ angleDeg: 360, axis: 'xy', keys: 'tilted', t: 0.75, model: 'nlerp', panels: 'both' });
    expect(parseHypersphereState({ angle: '0', t: '1' }).state).toMatchObject({ angleDeg: 0, t: 1 });
    expect(parseHypersphereState({ angle: '720', t: '0' }).state).toMatchObject({ angleDeg: 720, t: 0 });
  });

  test('out-of-range values are ignored, each with a problem', () => {
    const { state, problems } = parseHypersphereState({ angle: '721', t: '-0.1' });
    expect(state.angleDeg).toBe(defaultHypersphereState().angleDeg);
    expect(state.t).toBe(defaultHypersphereState().t);
    expect(problems).toEqual(['angle="721" is not a number from 0 to 720', 't="-0.1" is not a number from 0 to 1']);
  });

  test('garbage is ignored with a problem and never throws', () => {
    const { state, problems } = parseHypersphereState({ angle: 'lots', axis: 'w', keys: '%%', t: '', model: 'matrix', other: 'x' });
    expect(state).toEqual(defaultHypersphereState());
    expect(problems).toHaveLength(5);
    expect(problems.join('; ')).toContain('axis="w" is not one of y, x, z, xy');
    expect(problems.join('; ')).toContain('keys="%%" is not one of wide, quarter, tilted, none');
    expect(problems.join('; ')).toContain('model="matrix" is not one of q, slerp, nlerp');
  });

  test('a model that needs keys without keys shows q, and says so', () => {
    const { state, problems } = parseHypersphereState({ keys: 'none', model: 'slerp' });
    expect(state.model).toBe('q');
    expect(problems[0]).toMatch(/model="slerp" needs two keys/);
  });

  test('panels: one idea per slide, the turn alone without keys, the keys alone showing SLERP or NLERP', () => {
    expect(parseHypersphereState({ panels: 'turn' })).toEqual({ state: { ...defaultHypersphereState(), panels: 'turn', keys: 'none', model: 'q' }, problems: [] });
    expect(parseHypersphereState({ panels: 'turn', keys: 'wide', model: 'slerp' }).state).toMatchObject({ keys: 'none', model: 'q' });
    expect(parseHypersphereState({ panels: 'keys' }).state).toMatchObject({ panels: 'keys', keys: 'wide', model: 'slerp' });
    expect(parseHypersphereState({ panels: 'keys', model: 'nlerp', keys: 'tilted' }).state).toMatchObject({ keys: 'tilted', model: 'nlerp' });
    const noKeys = parseHypersphereState({ panels: 'keys', keys: 'none' });
    expect(noKeys.state.keys).toBe('wide');
    expect(noKeys.problems[0]).toMatch(/panels="keys" needs two keys/);
    expect(parseHypersphereState({ panels: 'all' }).problems[0]).toContain('panels="all" is not one of both, turn, keys');
    // The keys alone describe no turn α, q or −q.
    const keysOnly = describeHypersphere(parseHypersphereState({ panels: 'keys' }).state);
    expect(keysOnly).toContain('SLERP');
    expect(keysOnly).not.toContain('−q');
  });
});

describe('q, −q and the path of the turn', () => {
  test.each(axes)('about %s: q(0°) = q₀ at the centre, q(360°) = −q₀ at infinity, q(720°) = q₀ again', (axis) => {
    expect(rotationAt(axis, 0)).toEqualQuaternion(q0, 0);
    expect(rotationAt(axis, 360)).toEqualQuaternion(q0.neg(), 1e-15);
    expect(rotationAt(axis, 720)).toEqualQuaternion(q0, 1e-15);
    const start = poseReadout(axis, 0);
    expect(start.p).toEqual(Vec3.zero());
    expect(start.pMinus).toBeNull();
    expect(start.sign).toBe(1);
    const half = poseReadout(axis, 360);
    expect(half.sign).toBe(-1);
    expect(half.p).toBeNull();
    expect(half.place).toBe('infinity');
    expect(half.pMinus).toEqual(Vec3.zero());
    expect(half.status).toMatch(/^q = −q₀ = −1/);
    expect(poseReadout(axis, 720).status).toMatch(/^q = q₀ = 1 again/);
  });

  test('q and −q are one rotation on opposite sides at distances r and 1/r', () => {
    for (const axis of axes) {
      for (const deg of [1, 45, 120, 200, 359, 361, 500, 719]) {
        const r = poseReadout(axis, deg);
        expect(r.minus).toEqualQuaternion(r.q.neg(), 0);
        expect(r.minus).toEqualRotation(r.q, 1e-15);
        expect(r.p!).toEqualVec3(stereographic(r.q), 1e-9 * (1 + r.p!.length()));
        expect(r.pMinus!).toEqualVec3(stereographic(r.minus), 1e-9 * (1 + r.pMinus!.length()));
        expect(r.p!.length() * r.pMinus!.length()).toBeCloseTo(1, 9);
        expect(r.p!.dot(r.pMinus!)).toBeLessThan(0);
      }
    }
  });

  test('half turns are on the unit sphere; w > 0 inside, w < 0 outside', () => {
    expect(poseReadout('x', 180).place).toBe('sphere');
    expect(poseReadout('x', 180).placeMinus).toBe('sphere');
    expect(poseReadout('x', 180).status).toMatch(/half turn/);
    expect(poseReadout('y', 120).place).toBe('inside');
    expect(poseReadout('y', 120).placeMinus).toBe('outside');
    expect(poseReadout('y', 500).place).toBe('outside');
  });

  test('the projected path runs out along +â and back in from −â, within the radius', () => {
    const [out, back] = pathRuns('xy', 2, 12);
    const a = TURN_AXES.xy.axis;
    expect(out[0]).toEqualVec3(Vec3.zero(), 0);
    expect(out.at(-1)!).toEqualVec3(a.scale(2), 1e-12);
    expect(back[0]).toEqualVec3(a.scale(-2), 1e-12);
    expect(back.at(-1)!).toEqualVec3(Vec3.zero(), 0);
    for (const p of [...out, ...back]) {
      expect(p.length()).toBeLessThanOrEqual(2 + 1e-12);
      expect(p.cross(a).length()).toBeLessThan(1e-12);
    }
    expect(() => pathRuns('x', 0)).toThrow(RangeError);
  });

  test('poseReadout refuses a non-finite angle', () => {
    expect(() => poseReadout('y', Number.NaN)).toThrow(RangeError);
  });
});

describe('SLERP and NLERP between two keys', () => {
  test.each(Object.entries(KEY_PAIRS))('%s: a·b > 0 (no flip), shared ends, different middle', (_, pair) => {
    expect(pair.a.dot(pair.b)).toBeGreaterThan(0);
    for (const t of [0, 1]) {
      const r = interpolationAt(pair, t);
      expect(r.slerp).toEqualQuaternion(r.nlerp, 1e-12);
      expect(r.gapDeg).toBeLessThan(1e-6);
    }
    const mid = interpolationAt(pair, 0.5);
    expect(mid.gapDeg).toBeLessThan(1e-6);
    const quarter = interpolationAt(pair, 0.25);
    expect(quarter.gapDeg).toBeGreaterThan(0.5);
    expect(quarter.nlerpTurnDeg).toBeLessThan(quarter.slerpTurnDeg); // NLERP is behind before t = ½
    expect(interpolationAt(pair, 0.75).nlerpTurnDeg).toBeGreaterThan(interpolationAt(pair, 0.75).slerpTurnDeg);
    // The chord point is inside S³; normalizing it is NLERP, on the ray from the centre in the projection.
    expect(quarter.chord.norm()).toBeLessThan(1);
    expect(quarter.chord.normalize()).toEqualQuaternion(quarter.nlerp, 1e-12);
    expect(quarter.pChord.cross(quarter.pNlerp).length()).toBeLessThan(1e-12);
    expect(quarter.pChord.sub(quarter.pNlerp).length()).toBeGreaterThan(0.01);
  });

  test('the arc and the chord share their ends; the chord is straight', () => {
    const pair = KEY_PAIRS.wide;
    const arc = arcPoints(pair, 16), chord = chordPoints(pair, 4);
    expect(arc[0]).toEqualVec3(chord[0]!, 1e-15);
    expect(arc.at(-1)!).toEqualVec3(chord.at(-1)!, 1e-15);
    const d = chord.at(-1)!.sub(chord[0]!).normalize();
    for (const p of chord) expect(p.sub(chord[0]!).cross(d).length()).toBeLessThan(1e-12);
    expect(arc[8]!.sub(chord[2]!).length()).toBeGreaterThan(0.05);
  });

  test('the model shows q, SLERP or NLERP at t', () => {
    const base = { axis: 'y' as const, angleDeg: 90, keys: 'quarter' as const, t: 0.3 };
    expect(modelQuaternion({ ...base, model: 'q' })).toEqualQuaternion(rotationAt('y', 90), 0);
    expect(modelQuaternion({ ...base, model: 'slerp' })).toEqualQuaternion(interpolationAt(KEY_PAIRS.quarter, 0.3).slerp, 0);
    expect(modelQuaternion({ ...base, model: 'nlerp' })).toEqualQuaternion(interpolationAt(KEY_PAIRS.quarter, 0.3).nlerp, 0);
    expect(modelQuaternion({ ...base, keys: 'none', model: 'nlerp' })).toEqualQuaternion(rotationAt('y', 90), 0);
  });
});

describe('the text description states the current values', () => {
  test('at the default state', () => {
    const text = describeHypersphere(defaultHypersphereState());
    expect(text).toContain('stereographic projection from −1');
    expect(text).toContain('α = 120° about Y (up)');
    expect(text).toContain('q = 0.866 j + 0.5');
    expect(text).toContain('−q = −0.866 j − 0.5');
    expect(text).toContain('SLERP');
    expect(text).toContain('t = 0.25');
  });

  test('at 360°, q = −q₀ at infinity; without keys, no interpolation', () => {
    const text = describeHypersphere({ ...defaultHypersphereState(), angleDeg: 360, keys: 'none' });
    expect(text).toContain('q = −q₀ = −1');
    expect(text).toContain('at infinity');
    expect(text).not.toContain('SLERP');
  });
});
