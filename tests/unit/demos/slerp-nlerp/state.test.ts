import { describe, expect, test } from 'vitest';
import { Quaternion, Vec3, degToRad, radToDeg } from '../../../../src/math';
import { METHODS, NOSE, PRESETS, angleTravelled, angularSpeed, effectiveB, interpolate, lerpNorm, noseTrace, pathSummary, plotSamples, totalAngle, type KeyPair } from '../../../../src/demos/slerp-nlerp/state';

const pairs = Object.entries(PRESETS).map(([name, p]) => [name, p.pair] as [string, KeyPair]);
const ts = Array.from({ length: 21 }, (_, i) => i / 20);

describe('the presets', () => {
  test('the "negative" pair has a negative dot product and the others do not', () => {
    expect(PRESETS.negative.pair.a.dot(PRESETS.negative.pair.b)).toBeLessThan(0);
    expect(PRESETS.quarter.pair.a.dot(PRESETS.quarter.pair.b)).toBeGreaterThan(0);
  });
  test('shortest path flips b to −b only when a·b < 0', () => {
    expect(effectiveB(PRESETS.negative.pair, true)).toEqualQuaternion(PRESETS.negative.pair.b.neg());
    expect(effectiveB(PRESETS.negative.pair, false)).toEqualQuaternion(PRESETS.negative.pair.b);
    expect(effectiveB(PRESETS.quarter.pair, true)).toEqualQuaternion(PRESETS.quarter.pair.b);
  });
});

describe.each(pairs)('preset %s', (_, pair) => {
  test.each([true, false])('every method starts at a and ends at b (shortest path %s)', (shortest) => {
    for (const m of METHODS) {
      expect(interpolate(m, pair, 0, shortest)).toEqualRotation(pair.a, 1e-12);
      expect(interpolate(m, pair, 1, shortest)).toEqualRotation(pair.b, 1e-12);
    }
  });

  test.each([true, false])('SLERP’s angle travelled is linear in t (shortest path %s)', (shortest) => {
    const total = totalAngle(pair, shortest);
    for (const t of ts) expect(angleTravelled('slerp', pair, t, shortest)).toBeCloseTo(t * total, 10);
  });

  test('NLERP’s angle is not linear in t: behind SLERP before ½, equal at ½, ahead after', () => {
    const total = totalAngle(pair, true);
    expect(angleTravelled('nlerp', pair, 0.25, true)).toBeLessThan(0.25 * total - 1e-3);
    expect(angleTravelled('nlerp', pair, 0.5, true)).toBeCloseTo(0.5 * total, 12);
    expect(angleTravelled('nlerp', pair, 0.75, true)).toBeGreaterThan(0.75 * total + 1e-3);
  });

  test('LERP’s norm is 1 at the keys and below 1 strictly between them', () => {
    expect(lerpNorm(pair, 0, true)).toBeCloseTo(1, 14);
    expect(lerpNorm(pair, 1, true)).toBeCloseTo(1, 14);
    for (const t of ts.slice(1, -1)) expect(lerpNorm(pair, t, true)).toBeLessThan(1 - 1e-6);
  });

  test('LERP and NLERP point the same way; only the length differs', () => {
    for (const t of ts) {
      const l = interpolate('lerp', pair, t, true);
      expect(l.normalize()).toEqualQuaternion(interpolate('nlerp', pair, t, true), 1e-12);
    }
  });

  test('SLERP’s angular speed is the total angle everywhere; NLERP’s is slower at the ends and faster in the middle', () => {
    const total = totalAngle(pair, true);
    for (const t of [0, 0.2, 0.5, 0.9, 1]) expect(angularSpeed('slerp', pair, t, true)).toBeCloseTo(total, 5);
    expect(angularSpeed('nlerp', pair, 0.02, true)).toBeLessThan(total * 0.99);
    expect(angularSpeed('nlerp', pair, 0.5, true)).toBeGreaterThan(total * 1.01);
  });
});

describe('the long way round', () => {
  const pair = PRESETS.negative.pair;
  test('the negative pair is 60° the short way and 300° the long way', () => {
    expect(radToDeg(totalAngle(pair, true))).toBeCloseTo(60, 10);
    expect(radToDeg(totalAngle(pair, false))).toBeCloseTo(300, 10);
  });
  test('without the flip the travelled angle passes 180° and keeps growing', () => {
    expect(radToDeg(angleTravelled('slerp', pair, 0.8, false))).toBeCloseTo(240, 8);
    expect(radToDeg(angleTravelled('nlerp', pair, 0.9, false))).toBeGreaterThan(180);
  });
  test('without the flip LERP loses much more length (4D angle 150°, not 30°)', () => {
    expect(lerpNorm(pair, 0.5, false)).toBeCloseTo(Math.cos(degToRad(75)), 12);
    expect(lerpNorm(pair, 0.5, true)).toBeCloseTo(Math.cos(degToRad(15)), 12);
  });
  test('the summary says which way the interpolation goes', () => {
    expect(pathSummary(pair, true)).toMatch(/flipped to −b, the short way, 60°/);
    expect(pathSummary(pair, false)).toMatch(/the long way round, 300°/);
    expect(pathSummary(PRESETS.quarter.pair, true)).toMatch(/already the short way, 90°/);
  });
});

describe('plots and traces', () => {
  test('plot samples cover t = 0…1 and SLERP’s column is a straight line', () => {
    const s = plotSamples(PRESETS.wide.pair, true, 10);
    expect(s).toHaveLength(11);
    const step = s[1].angleDeg.slerp - s[0].angleDeg.slerp;
    for (let i = 1; i < s.length; i++) expect(s[i].angleDeg.slerp - s[i - 1].angleDeg.slerp).toBeCloseTo(step, 8);
    expect(s[5].lerpNorm).toBeLessThan(1);
    expect(() => plotSamples(PRESETS.wide.pair, true, 0)).toThrow(/positive integer/);
  });

  test('the nose trace runs from the nose of a to the nose of b on the unit sphere', () => {
    const pair = PRESETS.quarter.pair;
    const trace = noseTrace('slerp', pair, true);
    expect(trace[0]).toEqualVec3(NOSE, 1e-12);
    expect(trace[trace.length - 1]).toEqualVec3(pair.b.rotate(NOSE), 1e-12);
    for (const p of trace) expect(p.length()).toBeCloseTo(1, 12);
    // 90° to the left about +Y: the nose (+Z) swings to +X.
    expect(trace[trace.length - 1]).toEqualVec3(new Vec3(1, 0, 0), 1e-12);
  });

  test('equal keys give no motion and no loss of length', () => {
    const pair = { a: Quaternion.identity(), b: Quaternion.identity() };
    expect(lerpNorm(pair, 0.5, true)).toBe(1);
    expect(angleTravelled('nlerp', pair, 0.5, true)).toBe(0);
  });
});
