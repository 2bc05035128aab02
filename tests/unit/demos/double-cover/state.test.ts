import { describe, expect, test } from 'vitest';
import { Quaternion, Vec3, degToRad } from '../../../../src/math';
import {
  AXIS_PRESETS,
  beltCentreLine,
  beltPath,
  beltTurningDeg,
  componentCurves,
  coverReadout,
  coverSign,
  doubleCoverQuaternion,
  perpendicular,
} from '../../../../src/demos/double-cover/state';

const axes = Object.values(AXIS_PRESETS).map((p) => p.axis);
const q0 = Quaternion.identity();

describe('the sign of q along two full turns', () => {
  test.each(axes.map((a) => [a.toString(), a]))('about %s: q(0°) = q₀, q(360°) = −q₀, q(720°) = q₀', (_, axis) => {
    expect(doubleCoverQuaternion(axis, 0)).toEqualQuaternion(q0);
    expect(doubleCoverQuaternion(axis, 2 * Math.PI)).toEqualQuaternion(q0.neg(), 1e-15);
    expect(doubleCoverQuaternion(axis, 4 * Math.PI)).toEqualQuaternion(q0, 1e-15);
  });

  test('q(360°) and q₀ are the same rotation although they are different quaternions', () => {
    const q = doubleCoverQuaternion(AXIS_PRESETS.y.axis, 2 * Math.PI);
    expect(q).toEqualRotation(q0, 1e-15);
    expect(q.equals(q0, 1e-3)).toBe(false);
    const v = new Vec3(0.3, -1, 2);
    expect(q.rotate(v)).toEqualVec3(v, 1e-14);
  });

  test('coverSign tells q₀, −q₀ and neither apart', () => {
    expect(coverSign(q0, q0)).toBe(1);
    expect(coverSign(q0.neg(), q0)).toBe(-1);
    expect(coverSign(doubleCoverQuaternion(AXIS_PRESETS.x.axis, degToRad(90)), q0)).toBe(0);
  });

  test('the readout says q = −q₀ at 360° and q = q₀ at 0° and 720°', () => {
    const axis = AXIS_PRESETS.diagonal.axis;
    expect(coverReadout(axis, 360).sign).toBe(-1);
    expect(coverReadout(axis, 360).status).toMatch(/^q = −q₀/);
    expect(coverReadout(axis, 360).modelBack).toBe(true);
    expect(coverReadout(axis, 0).status).toMatch(/^q = q₀/);
    expect(coverReadout(axis, 720).sign).toBe(1);
    expect(coverReadout(axis, 720).status).toMatch(/^q = q₀: after two full turns/);
  });

  test('in between, the readout says neither and gives the visible turn', () => {
    const r = coverReadout(AXIS_PRESETS.y.axis, 450);
    expect(r.sign).toBe(0);
    expect(r.modelBack).toBe(false);
    expect(r.status).toContain('90°');
  });

  test('a non-finite α is refused with a message', () => {
    expect(() => coverReadout(AXIS_PRESETS.y.axis, Number.NaN)).toThrow(/α must be a finite number/);
  });
});

describe('the component curves', () => {
  test('w = cos(α/2) and the vector part is sin(α/2)·â at every sample', () => {
    const axis = AXIS_PRESETS.diagonal.axis;
    for (const s of componentCurves(axis, 72)) {
      const h = degToRad(s.alphaDeg) / 2;
      expect(s.w).toBeCloseTo(Math.cos(h), 14);
      expect(s.x).toBeCloseTo(Math.sin(h) * axis.x, 14);
      expect(s.z).toBeCloseTo(Math.sin(h) * axis.z, 14);
    }
  });

  test('they run from 0° to 720° and end where they started', () => {
    const c = componentCurves(AXIS_PRESETS.x.axis, 10);
    expect(c).toHaveLength(11);
    expect(c[0].alphaDeg).toBe(0);
    expect(c[10].alphaDeg).toBe(720);
    expect(c[10].w).toBeCloseTo(1, 14);
    expect(c[5].w).toBeCloseTo(-1, 14);
  });
});

describe("Dirac's belt", () => {
  const axis = AXIS_PRESETS.x.axis;
  const ends = (path: Quaternion[], alphaDeg: number): void => {
    expect(path[0]).toEqualQuaternion(q0);
    expect(path[path.length - 1]).toEqualQuaternion(doubleCoverQuaternion(axis, degToRad(alphaDeg)), 1e-14);
  };

  test.each([0, 0.3, 0.5, 0.8, 1])('keeps both ends fixed and every cross-section a unit quaternion (untangle %s)', (u) => {
    for (const alphaDeg of [90, 360, 540, 700, 720]) {
      const path = beltPath(axis, degToRad(alphaDeg), u, 32);
      ends(path, alphaDeg);
      for (const q of path) expect(q.norm()).toBeCloseTo(1, 12);
    }
  });

  test('untwisted, the belt turns through α in total (α/360° full twists)', () => {
    expect(beltTurningDeg(beltPath(axis, degToRad(360), 0))).toBeCloseTo(360, 8);
    expect(beltTurningDeg(beltPath(axis, degToRad(720), 0))).toBeCloseTo(720, 8);
  });

  test('at 720° the belt untangles completely', () => {
    const flat = beltPath(axis, degToRad(720), 1);
    expect(beltTurningDeg(flat)).toBeLessThan(1e-6);
    for (const q of flat) expect(q).toEqualRotation(q0, 1e-9);
  });

  test('at 360° a full twist always remains, however far it is swung', () => {
    for (const u of [0, 0.25, 0.5, 0.75, 1]) {
      expect(beltTurningDeg(beltPath(axis, degToRad(360), u))).toBeCloseTo(360, 6);
    }
  });

  test('at 540° swinging the belt over leaves 180° of twist, the short way', () => {
    expect(beltTurningDeg(beltPath(axis, degToRad(540), 1))).toBeCloseTo(180, 6);
  });

  test('the deformation is continuous: neighbouring cross-sections stay close for every untangle value', () => {
    for (let u = 0; u <= 1.0001; u += 0.05) {
      const path = beltPath(axis, degToRad(700), Math.min(u, 1), 64);
      for (let i = 1; i < path.length; i++) expect(path[i - 1].angleTo(path[i])).toBeLessThan(degToRad(25));
    }
  });

  test('bad arguments are refused with a message', () => {
    expect(() => beltPath(axis, 1, 2)).toThrow(/untangle must be in \[0, 1\]/);
    expect(() => beltPath(axis, Number.NaN, 0)).toThrow(/α must be finite/);
    expect(() => beltPath(axis, 1, 0, 0)).toThrow(/segments/);
  });

  test('the centre line starts at the wall, ends at the model and is straight while the belt only twists', () => {
    const start = new Vec3(-3, 0, 0), end = new Vec3(-1, 0, 0);
    const line = beltCentreLine(beltPath(axis, degToRad(400), 0, 20), axis, start, end);
    expect(line[0]).toEqualVec3(start);
    expect(line[20]).toEqualVec3(end, 1e-12);
    for (const p of line) {
      expect(Math.abs(p.y) + Math.abs(p.z)).toBeLessThan(1e-12);
    }
    const swung = beltCentreLine(beltPath(axis, degToRad(720), 0.25, 20), axis, start, end);
    expect(swung[20]).toEqualVec3(end, 1e-12);
    expect(Math.max(...swung.map((p) => Math.hypot(p.y, p.z)))).toBeGreaterThan(0.1);
  });

  test('perpendicular gives a unit vector at right angles for every preset axis', () => {
    for (const a of axes) {
      const p = perpendicular(a);
      expect(p.length()).toBeCloseTo(1, 14);
      expect(p.dot(a)).toBeCloseTo(0, 14);
    }
  });
});
