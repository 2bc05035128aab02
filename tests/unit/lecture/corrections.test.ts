/**
 * The corrections of the deck's text and the blocks added for students, each pinned: the slide says
 * the corrected statement, and the statement is computed with src/math (or with a reference
 * implementation of the engine function it describes).
 */
import fc from 'fast-check';
import { describe, expect, test } from 'vitest';
import { readSlideSources } from '../../../build/lecture-plugin';
import { lockAnglesDeg } from '../../../src/demos/gimbal-lock/state';
import { DEMO_DESCRIPTIONS } from '../../../src/lecture/demo-descriptions';
import { Quaternion, Vec3, degToRad, lerp, nlerp, slerp, type Vec3Like } from '../../../src/math';

const slides = new Map(readSlideSources().map((s) => [s.n, s]));
const body = (n: number): string => slides.get(n)!.body;

/** The Markdown table row of slide `n` whose first cell starts with `firstCell`. */
function tableRow(n: number, firstCell: string): string {
  const row = body(n)
    .split('\n')
    .find((line) => line.startsWith(`| ${firstCell}`));
  expect(row, `slide ${n}: a table row starting "${firstCell}"`).toBeDefined();
  return row!;
}

const unitQuaternion = fc
  .tuple(fc.double({ min: -1, max: 1, noNaN: true }), fc.double({ min: -1, max: 1, noNaN: true }), fc.double({ min: -1, max: 1, noNaN: true }), fc.double({ min: -1, max: 1, noNaN: true }))
  .filter(([x, y, z, w]) => x * x + y * y + z * z + w * w > 0.01)
  .map(([x, y, z, w]) => new Quaternion(x, y, z, w).normalize());
const coordinate = fc.double({ min: -10, max: 10, noNaN: true });
const vector = fc.record({ x: coordinate, y: coordinate, z: coordinate });
const angleDeg = fc.double({ min: -180, max: 180, noNaN: true });
const t01 = fc.double({ min: 0, max: 1, noNaN: true });

const closeVec = (a: Vec3Like, b: Vec3Like, eps = 1e-9) => Math.abs(a.x - b.x) < eps && Math.abs(a.y - b.y) < eps && Math.abs(a.z - b.z) < eps;
const closeQuat = (a: Quaternion, b: Quaternion, eps = 1e-9) => a.sub(b).norm() < eps;
const about = (axis: Vec3Like, deg: number) => Quaternion.fromAxisAngle(axis, degToRad(deg));
const X = { x: 1, y: 0, z: 0 };
const Y = { x: 0, y: 1, z: 0 };
const Z = { x: 0, y: 0, z: 1 };

describe('slide 74: GLM interpolation, as GLM defines it', () => {
  // Reference implementations of GLM's functions (glm/ext/quaternion_common.inl, glm/gtx/quaternion.inl).
  const glmLerp = (a: Quaternion, b: Quaternion, t: number) => a.scale(1 - t).add(b.scale(t));
  const glmFastMix = (a: Quaternion, b: Quaternion, t: number) => glmLerp(a, b, t).normalize();
  const glmMix = (a: Quaternion, b: Quaternion, t: number) => {
    const cos = a.dot(b);
    if (cos > 1 - 1e-7) return glmLerp(a, b, t);
    const angle = Math.acos(cos);
    return a.scale(Math.sin((1 - t) * angle)).add(b.scale(Math.sin(t * angle))).scale(1 / Math.sin(angle));
  };
  const glmSlerp = (a: Quaternion, b: Quaternion, t: number) => (a.dot(b) < 0 ? glmMix(a, b.neg(), t) : glmMix(a, b, t));

  test('the row pairs NLERP with glm::fastMix, says mix has no flip and lerp does not normalize', () => {
    const row = tableRow(74, 'interpolate');
    expect(row).toContain('NLERP is `glm::fastMix(a, b, t)`');
    expect(row).toMatch(/`glm::mix\(a, b, t\)` is a SLERP \*\*without\*\* the flip/);
    expect(row).toMatch(/`glm::lerp\(a, b, t\)` does not normalize/);
    expect(row).toContain('corrected');
  });

  test('each GLM function equals the interpolation written beside it (the site\'s calls in the notes), also when the keys are far apart', () => {
    const row = tableRow(74, 'interpolate');
    expect(row).toContain('SLERP with the flip (slide 58); SLERP without it; NLERP without it; LERP, not normalized');
    expect(slides.get(74)!.notes).toContain('`slerp(a, b, t)`; `slerp(a, b, t, { shortestPath: false })`; `nlerp(a, b, t, { shortestPath: false })`; `lerp(a, b, t)`');
    fc.assert(
      fc.property(unitQuaternion, unitQuaternion, t01, (a, b, t) => {
        fc.pre(Math.abs(a.dot(b)) < 0.999 && glmLerp(a, b, t).norm() > 1e-3);
        expect(closeQuat(glmSlerp(a, b, t), slerp(a, b, t), 1e-7)).toBe(true);
        expect(closeQuat(glmMix(a, b, t), slerp(a, b, t, { shortestPath: false }), 1e-7)).toBe(true);
        expect(closeQuat(glmFastMix(a, b, t), nlerp(a, b, t, { shortestPath: false }), 1e-9)).toBe(true);
        expect(closeQuat(glmLerp(a, b, t), lerp(a, b, t), 1e-12)).toBe(true);
      }),
      { numRuns: 300 },
    );
  });

  test('glm::mix is not NLERP: they differ away from t = ½', () => {
    const left90 = about(Y, 90);
    const third = 1 / 3;
    expect(glmMix(Quaternion.identity(), left90, third).angleTo(glmFastMix(Quaternion.identity(), left90, third))).toBeGreaterThan(degToRad(0.5));
  });
});

describe('slide 73: Unreal declares X, Y, Z, W and Pitch, Yaw, Roll', () => {
  test('the seed text is kept and each contradiction is marked as corrected', () => {
    const text = body(73);
    expect(text).toContain('fields: W X Y Z');
    expect(text).toContain('fields: `Pitch Roll Yaw`');
    const corrections = [...text.matchAll(/<div class="correction">([\s\S]*?)<\/div>/g)].map((m) => m[1]);
    expect(corrections).toHaveLength(2);
    expect(corrections[0]).toMatch(/`FQuat` in the order \*\*X, Y, Z, W\*\*/);
    expect(corrections[1]).toMatch(/\*\*Pitch, Yaw, Roll\*\*.*`FRotator\(Pitch, Yaw, Roll\)`/);
    expect(text).toContain('`FRotator(Pitch, Yaw, Roll).Quaternion()`');
    expect(text).toContain('the constructor is `FQuat(X, Y, Z, W)`');
  });
});

describe("slide 72: Unity's Euler angles in Unity's axes and in this site's", () => {
  // Unity's Quaternion.Euler(x, y, z): Z first, then X, then Y, computed with Unity's own numbers.
  const unityEuler = (x: number, y: number, z: number) => about(Y, y).mul(about(X, x)).mul(about(Z, z));
  // From Unity's left-handed axes to this site's: mirror Z (slide 72's conventions box).
  const quatFromUnity = (q: Quaternion) => new Quaternion(-q.x, -q.y, q.z, q.w);

  /**
   * The sign of each angle of the YXZ product `q_Y(±y)\,q_X(±x)\,q_Z(±z)` in a table row (the
   * slides' notation, for students), as +1/−1; the row also names the same triple `(±y, ±x, ±z)`.
   */
  function fromEulerSigns(row: string): [number, number, number] {
    const m = /q_Y\((-?)y\)\\,q_X\((-?)x\)\\,q_Z\((-?)z\)/.exec(row);
    expect(m, `no q_Y(…y)\\,q_X(…x)\\,q_Z(…z) in "${row}"`).not.toBeNull();
    const signs = [m![1], m![2], m![3]];
    expect(row).toContain(`Euler angles YXZ $(${signs[0]}y, ${signs[1]}x, ${signs[2]}z)$`);
    return signs.map((sign) => (sign === '-' ? -1 : 1)) as [number, number, number];
  }

  test("the site's code for each row moved to the notes, with the same signs", () => {
    const notes = slides.get(72)!.notes;
    expect(notes).toContain("`Quaternion.fromEuler([y, x, z].map(degToRad), 'YXZ')`");
    expect(notes).toContain("`Quaternion.fromEuler([-y, -x, z].map(degToRad), 'YXZ')`");
  });

  test("the Unity-axes row gives Unity's own numbers", () => {
    const [sy, sx, sz] = fromEulerSigns(tableRow(72, 'build from Euler angles (Unity'));
    fc.assert(
      fc.property(angleDeg, angleDeg, angleDeg, (x, y, z) => {
        const mine = Quaternion.fromEuler([sy * y, sx * x, sz * z].map(degToRad), 'YXZ');
        expect(mine.equalsRotation(unityEuler(x, y, z), 1e-9)).toBe(true);
      }),
      { numRuns: 200 },
    );
  });

  test("the this-site row gives the same physical rotation in this site's axes", () => {
    const row = tableRow(72, 'the same rotation in **this site');
    expect(row).toContain('corrected');
    const [sy, sx, sz] = fromEulerSigns(row);
    expect([sy, sx, sz]).toEqual([-1, -1, 1]);
    fc.assert(
      fc.property(angleDeg, angleDeg, angleDeg, (x, y, z) => {
        const mine = Quaternion.fromEuler([sy * y, sx * x, sz * z].map(degToRad), 'YXZ');
        expect(mine.equalsRotation(quatFromUnity(unityEuler(x, y, z)), 1e-9)).toBe(true);
      }),
      { numRuns: 200 },
    );
  });

  test('Euler(0, 90, 0) turns right: (0, −0.7071, 0, 0.7071) here, forward −Z goes to +X', () => {
    const here = quatFromUnity(unityEuler(0, 90, 0));
    expect(here.equals(new Quaternion(0, -Math.SQRT1_2, 0, Math.SQRT1_2), 1e-12)).toBe(true);
    expect(closeVec(here.rotate({ x: 0, y: 0, z: -1 }), X)).toBe(true);
    // fromEuler([90°, 0, 0], 'YXZ') is the left turn here: forward goes to −X.
    expect(closeVec(Quaternion.fromEuler([degToRad(90), 0, 0], 'YXZ').rotate({ x: 0, y: 0, z: -1 }), { x: -1, y: 0, z: 0 })).toBe(true);
  });
});

describe('slide 63: axis + angle compose by Rodrigues’ formula', () => {
  test('the cell no longer says there is no direct formula, and is marked corrected', () => {
    const text = body(63);
    expect(text).not.toContain('hard: no direct formula (via quaternions or matrices)');
    expect(text).toMatch(/Rodrigues' composition formula \(the quaternion product in disguise\)[^<]*<\/span> <span class="correction-badge"/);
    expect(text).toContain('\\vec g = \\dfrac{\\vec g_1 + \\vec g_2 + \\vec g_1 \\times \\vec g_2}{1 - \\vec g_1 \\cdot \\vec g_2}');
  });

  test('(g₁ + g₂ + g₁ × g₂) / (1 − g₁·g₂), with g = tan(α/2) â, is first g₂ then g₁', () => {
    const gibbs = (q: Quaternion) => new Vec3(q.x / q.w, q.y / q.w, q.z / q.w);
    fc.assert(
      fc.property(unitQuaternion, unitQuaternion, (q1, q2) => {
        const product = q1.mul(q2);
        fc.pre(Math.abs(q1.w) > 0.1 && Math.abs(q2.w) > 0.1 && Math.abs(product.w) > 0.1);
        const [g1, g2] = [gibbs(q1), gibbs(q2)];
        const composed = g1.add(g2).add(g1.cross(g2)).scale(1 / (1 - g1.dot(g2)));
        expect(closeVec(composed, gibbs(product), 1e-7)).toBe(true);
      }),
      { numRuns: 300 },
    );
  });
});

describe('slide 67 is marked as a reconstructed slide', () => {
  test('added: true and reconstructed: true', () => {
    expect(slides.get(67)!.added).toBe(true);
    expect(slides.get(67)!.reconstructed).toBe(true);
  });
});

describe('the gimbal-lock demo description', () => {
  test('names both singular middle angles, as the demo computes them', () => {
    const text = DEMO_DESCRIPTIONS['gimbal-lock'];
    expect(lockAnglesDeg('XYZ')).toEqual([-90, 90]);
    expect(lockAnglesDeg('ZXZ')).toEqual([0, 180]);
    expect(text).toMatch(/±90° for sequences of three different axes such as XYZ/);
    expect(text).toMatch(/0° or 180° for sequences such as ZXZ/);
  });
});

describe('the blocks added for students', () => {
  test('slide 58: the SLERP formula as written equals src/math slerp, after the flip rule', () => {
    const text = body(58);
    expect(text).toContain('\\operatorname{slerp}(q_0, q_1, t) = \\frac{\\sin((1 - t)\\,\\Omega)\\,q_0 + \\sin(t\\,\\Omega)\\,q_1}{\\sin\\Omega}');
    expect(text).toContain('if $q_0 \\cdot q_1 < 0$, use $-q_1$ instead');
    expect(text).toMatch(/\\sin\\Omega \\approx 0.*use NLERP there/);
    fc.assert(
      fc.property(unitQuaternion, unitQuaternion, t01, (q0, q1raw, t) => {
        const q1 = q0.dot(q1raw) < 0 ? q1raw.neg() : q1raw;
        const omega = Math.acos(Math.min(1, q0.dot(q1)));
        fc.pre(Math.sin(omega) > 1e-3);
        const written = q0.scale(Math.sin((1 - t) * omega)).add(q1.scale(Math.sin(t * omega))).scale(1 / Math.sin(omega));
        expect(closeQuat(written, slerp(q0, q1raw, t), 1e-7)).toBe(true);
      }),
      { numRuns: 300 },
    );
  });

  test('slide 58: the relative rotation q₁ q̄₀ takes q₀ to q₁ and turns by 2 acos|q₀·q₁| = 2Ω', () => {
    expect(body(58)).toContain('$r = q_1\\,\\bar q_0$ (so that $r\\,q_0 = q_1$); its angle is $2\\arccos|q_0 \\cdot q_1| = 2\\,\\Omega$');
    fc.assert(
      fc.property(unitQuaternion, unitQuaternion, (q0, q1) => {
        const r = q1.mul(q0.conjugate());
        expect(closeQuat(r.mul(q0), q1, 1e-9)).toBe(true);
        expect(r.toAxisAngle().angle).toBeCloseTo(2 * Math.acos(Math.min(1, Math.abs(q0.dot(q1)))), 6);
      }),
      { numRuns: 300 },
    );
    // The 90° left turn: Ω = 45°, the relative angle 90°.
    expect(Math.acos(Quaternion.identity().dot(about(Y, 90)))).toBeCloseTo(degToRad(45), 12);
  });

  test('slide 55: q p q̄ keeps the part along the axis and turns the part across it by q²', () => {
    expect(body(55)).toContain('q\\,p_\\perp\\,\\bar q = q^2\\,p_\\perp');
    fc.assert(
      fc.property(vector, angleDeg, vector, (axisRaw, alpha, p) => {
        fc.pre(Math.hypot(axisRaw.x, axisRaw.y, axisRaw.z) > 0.1);
        const axis = Vec3.from(axisRaw).normalize();
        const q = Quaternion.fromAxisAngle(axis, degToRad(alpha));
        const along = axis.scale(axis.dot(p));
        const across = Vec3.from(p).sub(along);
        expect(closeVec(q.rotate(along), along, 1e-8)).toBe(true);
        const q2pPerp = q.mul(q).mul(Quaternion.pure(across));
        expect(Math.abs(q2pPerp.w)).toBeLessThan(1e-8);
        expect(closeVec(q.rotate(across), q2pPerp.vector(), 1e-8)).toBe(true);
        const turned = across.scale(Math.cos(degToRad(alpha))).add(axis.cross(across).scale(Math.sin(degToRad(alpha))));
        expect(closeVec(q.rotate(across), turned, 1e-8)).toBe(true);
      }),
      { numRuns: 300 },
    );
  });

  test('slide 60: p + 2w(v × p) + 2 v × (v × p) is q p q̄', () => {
    expect(body(60)).toContain('$p\' = p + 2w\\,(\\vec v \\times p) + 2\\,\\vec v \\times (\\vec v \\times p)$');
    fc.assert(
      fc.property(unitQuaternion, vector, (q, p) => {
        const v = q.vector();
        const vp = v.cross(p);
        const written = Vec3.from(p).add(vp.scale(2 * q.w)).add(v.cross(vp).scale(2));
        expect(closeVec(written, q.rotate(p), 1e-8)).toBe(true);
      }),
      { numRuns: 300 },
    );
  });

  test('slide 54: q₀ q₁ is also "first q₀, then q₁ about the local axes"', () => {
    expect(body(54)).toContain('$(q_0\\,q_1\\,\\bar q_0)\\,q_0 = q_0\\,q_1$');
    fc.assert(
      fc.property(unitQuaternion, unitQuaternion, vector, (q0, q1, p) => {
        const { axis, angle } = q1.toAxisAngle();
        // q₁'s axis carried along by q₀: the same turn about the object's local axis, in world coordinates.
        const local = Quaternion.fromAxisAngle(q0.rotate(axis), angle);
        expect(closeVec(local.rotate(q0.rotate(p)), q0.mul(q1).rotate(p), 1e-8)).toBe(true);
      }),
      { numRuns: 300 },
    );
  });

  test('slide 61: tr is defined, and tr R = 1 + 2 cos α = 4w² − 1', () => {
    expect(body(61)).toContain('$\\operatorname{tr} R = R_{11} + R_{22} + R_{33}$, the **trace**');
    fc.assert(
      fc.property(unitQuaternion, (q) => {
        const m = q.toMatrix3();
        const trace = m.get(0, 0) + m.get(1, 1) + m.get(2, 2);
        expect(trace).toBeCloseTo(1 + 2 * Math.cos(q.toAxisAngle().angle), 9);
        expect(trace).toBeCloseTo(4 * q.w * q.w - 1, 9);
      }),
      { numRuns: 300 },
    );
  });

  test('slide 64: exp of a pure quaternion is defined, and exp(r/2) is slide 55’s quaternion', () => {
    expect(body(64)).toContain('$\\exp(\\vec u) = \\cos\\|\\vec u\\| + \\sin\\|\\vec u\\|\\,\\dfrac{\\vec u}{\\|\\vec u\\|}$');
    fc.assert(
      fc.property(vector, (u) => {
        const len = Math.hypot(u.x, u.y, u.z);
        fc.pre(len > 1e-6);
        const written = new Quaternion((Math.sin(len) * u.x) / len, (Math.sin(len) * u.y) / len, (Math.sin(len) * u.z) / len, Math.cos(len));
        expect(closeQuat(Quaternion.pure(u).exp(), written, 1e-9)).toBe(true);
      }),
      { numRuns: 300 },
    );
  });

  test('slide 57: both flips invert; the example 0.8 + 0.6 j against −0.8 + 0.6 j', () => {
    expect(body(57)).toContain('$(\\vec v, -d) = -\\bar q$');
    const q = new Quaternion(0, 0.6, 0, 0.8);
    const flippedReal = new Quaternion(0, 0.6, 0, -0.8);
    expect(flippedReal.equalsRotation(q.conjugate(), 1e-12)).toBe(true);
    expect(q.equalsRotation(about(Y, 73.7398), 1e-5)).toBe(true);
    expect(flippedReal.equalsRotation(about(Y, -73.7398), 1e-5)).toBe(true);
  });

  test('the symbols that change meaning say so where they change', () => {
    expect(body(42)).toMatch(/symbol-note[\s\S]*Here \$d\$ is the coefficient of \$i\$/);
    expect(body(46)).toMatch(/symbol-note[\s\S]*\$d\$ means the real part/);
    for (const n of [51, 52]) expect(body(n)).toMatch(/symbol-note[\s\S]*Here \$\\vec w\$ is the \*\*vector\*\* part/);
    expect(body(64)).toMatch(/symbol-note[\s\S]*\$\\alpha\$ is the rotation angle[\s\S]*\*\*first Euler angle\*\*/);
  });

  test('every added block carries the "added" badge', () => {
    for (const s of slides.values()) {
      for (const m of s.body.matchAll(/<div class="(added-block|symbol-note)">\s*([^\n]*)/g)) {
        expect(m[2], `slide ${s.n}`).toMatch(/^<span class="added-badge">added<\/span>/);
      }
    }
  });
});

describe('production notes are for instructors, not on the slides', () => {
  test('no slide body talks about the text extraction, unit tests or where the code lives', () => {
    for (const s of slides.values()) {
      expect(s.body, `slide ${s.n}`).not.toMatch(/extracted to text|unit test|In this project:/);
      // The site's source is no student's business: no folder, no "this project's" API column.
      expect(s.body, `slide ${s.n}`).not.toMatch(/src\/|This project \(|this project's/);
    }
    expect(slides.get(61)!.notes).toContain('`Quaternion.fromMatrix3(m)` in `src/math`');
    // The calls the slides 64, 72, 73 and 74 showed to students are kept for instructors in the notes.
    expect(slides.get(64)!.notes).toContain("`Quaternion.fromEuler([a, b, c], 'YXZ')`");
    expect(slides.get(73)!.notes).toContain("`Quaternion.fromEuler([yaw, -pitch, -roll].map(degToRad), 'ZYX')`");
    expect(slides.get(74)!.notes).toContain('`Quaternion.fromAxisAngle({ x, y, z }, degToRad(angleDeg))`');
    for (const n of [62, 63]) expect(slides.get(n)!.notes).toContain('lost when the deck was extracted to text');
  });
});

describe('issue 32: the claims corrected or qualified on slides 50, 62, 63, 72, 73, 74', () => {
  const deg = (angles: readonly number[]) => angles.map((a) => Math.round((a * 180) / Math.PI * 1e9) / 1e9);
  const unityEuler = (x: number, y: number, z: number) => about(Y, y).mul(about(X, x)).mul(about(Z, z));
  const fromRotator = (pitch: number, yaw: number, roll: number) => Quaternion.fromEuler([yaw, -pitch, -roll].map(degToRad), 'ZYX');

  test('slide 72: eulerAngles is by axis, toEuler("YXZ") in letter order: Euler(10, 20, 30) reads back as [20, 10, 30]', () => {
    const row = tableRow(72, 'read Euler angles');
    expect(row).toContain('corrected');
    expect(row).toContain('**by axis**, $(x, y, z)$');
    expect(row).toContain('**in the order of the letters**, $[y, x, z]$');
    expect(row).toContain('for `Euler(10, 20, 30)` it is $[20^\\circ, 10^\\circ, 30^\\circ]$');
    expect(deg(unityEuler(10, 20, 30).toEuler('YXZ').angles)).toEqual([20, 10, 30]);
    // Read by axis instead, [10, 20, 30] is another rotation.
    expect(Quaternion.fromEuler([10, 20, 30].map(degToRad), 'YXZ').equalsRotation(unityEuler(10, 20, 30), 1e-6)).toBe(false);
  });

  test('slide 73: Euler() is (Roll, Pitch, Yaw), toEuler("ZYX") is [yaw, −pitch, −roll]: (30, 10, 20) against (20, −10, −30)', () => {
    const row = tableRow(73, 'read Euler angles');
    expect(row).toContain('corrected');
    expect(row).toContain('`FVector(Roll, Pitch, Yaw)`');
    expect(row).toContain('`Euler()` is $(30, 10, 20)$ and the Euler angles ZYX are $(20^\\circ, -10^\\circ, -30^\\circ)$');
    const [pitch, yaw, roll] = [10, 20, 30];
    expect([roll, pitch, yaw]).toEqual([30, 10, 20]); // FRotator::Euler() returns FVector(Roll, Pitch, Yaw)
    expect(deg(fromRotator(pitch, yaw, roll).toEuler('ZYX').angles)).toEqual([20, -10, -30]);
    // The roll sign written in the conventions: a positive Roll lowers the right wing (+Y towards −Z).
    expect(body(73)).toContain('a positive Roll lowers the right wing');
    expect(closeVec(fromRotator(0, 0, 90).rotate(Y), { x: 0, y: 0, z: -1 })).toBe(true);
  });

  test('slide 62: XYZ(a, b, c)⁻¹ = ZYX(−c, −b, −a), while XYZ(−c, −b, −a) is another rotation', () => {
    expect(body(62)).toContain('reverse their order <b>and the order of the axes</b>: XYZ(<i>a</i>, <i>b</i>, <i>c</i>)<sup>−1</sup> = ZYX(−<i>c</i>, −<i>b</i>, −<i>a</i>)');
    fc.assert(
      fc.property(angleDeg, angleDeg, angleDeg, (a, b, c) => {
        const inverse = Quaternion.fromEuler([a, b, c].map(degToRad), 'XYZ').inverse();
        expect(inverse.equalsRotation(Quaternion.fromEuler([-c, -b, -a].map(degToRad), 'ZYX'), 1e-9)).toBe(true);
      }),
      { numRuns: 300 },
    );
    const [a, b, c] = [20, 30, 40].map(degToRad);
    const wrong = Quaternion.fromEuler([-c, -b, -a], 'XYZ');
    expect(wrong.angleTo(Quaternion.fromEuler([a, b, c], 'XYZ').inverse())).toBeGreaterThan(degToRad(30));
  });

  test('slide 63: blending rotation vectors from 90° about X to 90° about Y, the midpoint is 60.36° from each end (SLERP: 60°)', () => {
    const text = body(63);
    expect(text).toContain('<td>easy + best result <span class="added-cell">(about one fixed axis; see below)</span> <span class="correction-badge"');
    expect(text).toContain('its midpoint is $60.36^\\circ$ from each end, SLERP\'s is $60^\\circ$');
    const [q0, q1] = [about(X, 90), about(Y, 90)];
    const blended = Quaternion.fromRotationVector(q0.toRotationVector().lerp(q1.toRotationVector(), 0.5));
    for (const end of [q0, q1]) expect(((blended.angleTo(end) * 180) / Math.PI).toFixed(2)).toBe('60.36');
    expect((slerp(q0, q1, 0.5).angleTo(q0) * 180) / Math.PI).toBeCloseTo(60, 9);
    // About one fixed axis, blending the rotation vectors is SLERP.
    expect(Quaternion.fromRotationVector(about(Y, 20).toRotationVector().lerp(about(Y, 100).toRotationVector(), 0.3)).equalsRotation(slerp(about(Y, 20), about(Y, 100), 0.3), 1e-12)).toBe(true);
  });

  test('slide 50 notes: only the off-diagonal cells of the imaginary block flip sign', () => {
    expect(slides.get(50)!.notes).toContain("the imaginary block's off-diagonal cells");
    const units = [new Quaternion(1, 0, 0, 0), new Quaternion(0, 1, 0, 0), new Quaternion(0, 0, 1, 0)];
    for (const a of units)
      for (const b of units) {
        if (a === b) expect(a.mul(b).equals(new Quaternion(0, 0, 0, -1), 0)).toBe(true); // i² = −1: the same, not flipped
        else expect(a.mul(b).equals(b.mul(a).neg(), 0)).toBe(true);
      }
  });

  test('slide 74: w first is GLM’s default constructor order, and the macros that change it are named', () => {
    const row = tableRow(74, 'quaternion');
    expect(row).toContain('**w first** in the constructor by default; `GLM_FORCE_QUAT_DATA_XYZW` makes it `glm::quat(x, y, z, w)`');
    expect(row).toContain('corrected');
    expect(body(74)).toContain('`GLM_FORCE_QUAT_DATA_WXYZ` stores $w$ first');
  });
});
