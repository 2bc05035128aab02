import { describe, expect, test } from 'vitest';
import fc from 'fast-check';
import { Vec3 } from '../../../../src/math';
import {
  arcPoints,
  compose,
  defaultRotatePointState,
  parseRotatePointState,
  parseVector,
  presetIdOf,
  rotationOf,
  sandwich,
} from '../../../../src/demos/rotate-point/state';

const coord = fc.double({ min: -1.5, max: 1.5, noNaN: true });
const vec = fc.tuple(coord, coord, coord).map(([x, y, z]) => new Vec3(x, y, z));
const axis = vec.filter((v) => v.length() > 0.1).map((v) => v.normalize());
const angle = fc.double({ min: -180, max: 180, noNaN: true });

describe('the sandwich q·p·q̄ (slide 53)', () => {
  test('90° about Y turns (1, 0.5, 0) to (0, 0.5, −1): a turn to the left', () => {
    const s = sandwich(rotationOf({ x: 0, y: 1, z: 0 }, 90), { x: 1, y: 0.5, z: 0 });
    expect(s.rotated.vector()).toEqualVec3(new Vec3(0, 0.5, -1), 1e-15);
    expect(s.rotated.w).toBeCloseTo(0, 15);
  });
  test('q·p alone has the real part −sin(α/2)·(â·p), so it is not a point', () => {
    const s = sandwich(rotationOf({ x: 0, y: 1, z: 0 }, 90), { x: 1, y: 0.5, z: 0 });
    expect(s.qp.w).toBeCloseTo(-Math.SQRT1_2 * 0.5, 15);
    expect(s.qpIsPure).toBe(false);
  });
  test('for p ⊥ axis, q·p is pure but only turned by half the angle', () => {
    const s = sandwich(rotationOf({ x: 0, y: 1, z: 0 }, 90), { x: 1, y: 0, z: 0 });
    expect(s.qpIsPure).toBe(true);
    expect(s.qp.vector()).toEqualVec3(rotationOf({ x: 0, y: 1, z: 0 }, 45).rotate({ x: 1, y: 0, z: 0 }), 1e-15);
  });
  test('for every p and q: q·p·q̄ is pure, keeps |p| and equals src/math rotate', () => {
    fc.assert(
      fc.property(vec, axis, angle, (p, a, deg) => {
        const q = rotationOf(a, deg);
        const s = sandwich(q, p);
        expect(Math.abs(s.rotated.w)).toBeLessThan(1e-14);
        expect(s.rotated.vector().length()).toBeCloseTo(p.length(), 12);
        expect(s.rotated.vector()).toEqualVec3(q.rotate(p), 1e-13);
        expect(s.qp.w).toBeCloseTo(-q.vector().dot(p), 13);
      }),
    );
  });
});

describe('composition (slide 54): q₀·q₁ is first q₁, then q₀', () => {
  test('the composite rotates like q₁ then q₀, for every p, q₀, q₁', () => {
    fc.assert(
      fc.property(vec, axis, angle, axis, angle, (p, a0, d0, a1, d1) => {
        const q0 = rotationOf(a0, d0);
        const q1 = rotationOf(a1, d1);
        const c = compose(q0, q1, p);
        expect(c.result).toEqualVec3(q0.rotate(q1.rotate(p)), 1e-12);
        expect(c.afterFirst).toEqualVec3(q1.rotate(p), 1e-12);
        expect(c.otherResult).toEqualVec3(q1.rotate(q0.rotate(p)), 1e-12);
      }),
    );
  });
  test('the order matters: 90° about Y and 90° about X give different points in the two orders', () => {
    const c = compose(rotationOf({ x: 0, y: 1, z: 0 }, 90), rotationOf({ x: 1, y: 0, z: 0 }, 90), { x: 1, y: 0.5, z: 0 });
    expect(c.result).toEqualVec3(new Vec3(0.5, 0, -1), 1e-15);
    expect(c.otherResult).toEqualVec3(new Vec3(0, 1, 0.5), 1e-15);
    expect(c.orderGap).toBeGreaterThan(1);
  });
  test('rotations about the same axis commute (gap 0)', () => {
    const c = compose(rotationOf({ x: 0, y: 0, z: 1 }, 30), rotationOf({ x: 0, y: 0, z: 1 }, 70), { x: 1, y: 0.2, z: 0.3 });
    expect(c.orderGap).toBeLessThan(1e-14);
    expect(c.q01).toEqualRotation(c.q10, 1e-15);
  });
});

describe('arcs and state', () => {
  test('the arc starts at p, ends at the rotated point and keeps the distance to the axis', () => {
    const p = new Vec3(1, 0.5, 0.2);
    const a = new Vec3(1, 1, 1).normalize();
    const points = arcPoints(a, 120, p, 24);
    expect(points).toHaveLength(25);
    expect(points[0]).toEqualVec3(p, 1e-15);
    expect(points[24]).toEqualVec3(rotationOf(a, 120).rotate(p), 1e-15);
    for (const point of points) expect(point.dot(a)).toBeCloseTo(p.dot(a), 14);
  });
  test('parses vectors and axis letters', () => {
    expect(parseVector('1, 2,3')).toEqual(new Vec3(1, 2, 3));
    expect(parseVector('Y', true)).toEqual(new Vec3(0, 1, 0));
    expect(parseVector('Y')).toBeNull();
    expect(parseVector('1,2')).toBeNull();
    expect(parseVector('1,,2')).toBeNull();
  });
  test('reads a deep link; an axis1 or angle1 turns composition on', () => {
    const { state, problems } = parseRotatePointState({ p: '0,1,0', axis: '0,0,2', angle: '45', angle1: '30' });
    expect(problems).toEqual([]);
    expect(state.p).toEqual(new Vec3(0, 1, 0));
    expect(state.axis0).toEqual(new Vec3(0, 0, 1));
    expect(state.angle0Deg).toBe(45);
    expect(state.compose).toBe(true);
    expect(state.angle1Deg).toBe(30);
  });
  test('ignores values it cannot read and says why', () => {
    const { state, problems } = parseRotatePointState({ p: 'a,b,c', axis: '0,0,0', angle: 'x', angle1: '400' });
    const d = defaultRotatePointState();
    expect(state.p).toEqual(d.p);
    expect(state.axis0).toEqual(d.axis0);
    expect(state.angle1Deg).toBe(180);
    expect(problems.join(' | ')).toMatch(/p="a,b,c".*length 0.*angle="x".*angle1=400/);
  });
  test('names preset axes and calls others custom', () => {
    expect(presetIdOf(new Vec3(1, 1, 1).normalize())).toBe('xyz');
    expect(presetIdOf(new Vec3(0.6, 0.8, 0))).toBe('custom');
  });
  test('the default state shows q·p with w ≠ 0', () => {
    const d = defaultRotatePointState();
    expect(sandwich(rotationOf(d.axis0, d.angle0Deg), d.p).qpIsPure).toBe(false);
  });
});
