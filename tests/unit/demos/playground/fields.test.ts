import fc from 'fast-check';
import { describe, expect, test } from 'vitest';
import { EULER_SEQUENCES, Quaternion, isProperEuler, type EulerSequence } from '../../../../src/math';
import {
  AXIS_ANGLE_FIELD,
  COMPONENTS_FIELD,
  EULER_FIELD,
  MATRIX_FIELD,
  NUMERIC_FIELDS,
  ROTATION_VECTOR_FIELD,
  RPY_FIELD,
  formatAlgebraic,
  formatNumber,
  gimbalFamily,
  readAlgebraic,
  readField,
  readMatrix,
  type FieldResult,
} from '../../../../src/demos/playground/fields';
import { RUNS, rotation } from './arbitraries';

const DEG = Math.PI / 180;
const S = Math.SQRT1_2;
const LEFT_90 = new Quaternion(0, S, 0, S); // slide 59: (√2/2)(j + 1)

function ok(r: FieldResult): Quaternion {
  if (!r.ok) throw new Error(`expected a rotation, got the error: ${r.message}`);
  return r.q;
}

describe('every field round-trips through src/math for random rotations', () => {
  test.each(NUMERIC_FIELDS.filter((f) => f.id !== 'euler').map((f) => [f.id, f] as const))('%s: values → rotation → same rotation', (_id, field) => {
    fc.assert(
      fc.property(rotation, (q) => {
        const ctx = { seq: 'XYZ' as EulerSequence };
        expect(ok(field.fromValues(field.toValues(q, ctx), ctx))).toEqualRotation(q, 1e-12);
      }),
      { numRuns: RUNS },
    );
  });

  test.each(EULER_SEQUENCES.map((s) => [s]))('Euler %s: angles → rotation → same rotation, also as typed text', (seq) => {
    fc.assert(
      fc.property(rotation, (q) => {
        const ctx = { seq };
        const values = EULER_FIELD.toValues(q, ctx);
        expect(ok(EULER_FIELD.fromValues(values, ctx))).toEqualRotation(q, 1e-12);
        // The text the page shows at 12 decimals reads back to the same rotation.
        const texts = values.map((v) => formatNumber(v, 12));
        expect(ok(readField(EULER_FIELD, texts, ctx))).toEqualRotation(q, 1e-9);
      }),
      { numRuns: 150 },
    );
  });

  test('between any two fields: A → rotation → B → rotation is the same rotation (all 24 sequences)', () => {
    fc.assert(
      fc.property(rotation, fc.constantFrom(...EULER_SEQUENCES), (q, seq) => {
        const ctx = { seq };
        for (const a of NUMERIC_FIELDS) {
          const viaA = ok(a.fromValues(a.toValues(q, ctx), ctx));
          for (const b of NUMERIC_FIELDS) {
            expect(ok(b.fromValues(b.toValues(viaA, ctx), ctx))).toEqualRotation(q, 1e-11);
          }
        }
      }),
      { numRuns: RUNS },
    );
  });

  test('the algebraic notation reads back (15 decimals exact to 1e-12, 4 decimals to the shown precision)', () => {
    fc.assert(
      fc.property(rotation, (q) => {
        expect(ok(readAlgebraic(formatAlgebraic(q, 15)))).toEqualRotation(q, 1e-12);
        expect(ok(readAlgebraic(formatAlgebraic(q, 4)))).toEqualRotation(q, 2e-4);
      }),
      { numRuns: RUNS },
    );
  });

  test('rounded matrix text (4 decimals) is accepted as the nearest rotation, with a note', () => {
    fc.assert(
      fc.property(rotation, (q) => {
        const texts = MATRIX_FIELD.toValues(q, { seq: 'XYZ' }).map((v) => formatNumber(v, 4));
        const r = readField(MATRIX_FIELD, texts, { seq: 'XYZ' });
        expect(ok(r)).toEqualRotation(q, 5e-4);
      }),
      { numRuns: RUNS },
    );
  });
});

describe('the 90° left turn (slide 59) in every field', () => {
  // Hand check: a left turn is +90° about +Y (DESIGN.md). q = cos45° + sin45° j = (√2/2)(j + 1).
  // Its matrix columns are the turned axes: X → (0, 0, −1), Y → Y, Z → (1, 0, 0), so the rows are
  // [0 0 1; 0 1 0; −1 0 0]. Rotation vector: (0, π/2, 0). Yaw 90°, pitch 0, roll 0.
  const ctx = { seq: 'XYZ' as EulerSequence };
  test('components, axis + angle, rotation vector, matrix, pilot angles', () => {
    expect(COMPONENTS_FIELD.toValues(LEFT_90, ctx)).toEqual([0, S, 0, S]);
    const aa = AXIS_ANGLE_FIELD.toValues(LEFT_90, ctx);
    expect(aa.map((v) => +v.toFixed(12))).toEqual([0, 1, 0, 90]);
    const rv = ROTATION_VECTOR_FIELD.toValues(LEFT_90, ctx);
    expect(rv[1]).toBeCloseTo(Math.PI / 2, 14);
    expect(MATRIX_FIELD.toValues(LEFT_90, ctx).map((v) => +v.toFixed(12))).toEqual([0, 0, 1, 0, 1, 0, -1, 0, 0]);
    expect(RPY_FIELD.toValues(LEFT_90, ctx).map((v) => +v.toFixed(12))).toEqual([90, 0, 0]);
  });
  test('the slides\' notation: "0.7071 j + 0.7071", and "(√2/2)(j + 1)" reads as the same rotation', () => {
    expect(formatAlgebraic(LEFT_90, 4)).toBe('0.7071 j + 0.7071');
    expect(ok(readAlgebraic('(√2/2)(j + 1)'))).toEqualRotation(LEFT_90, 1e-15);
    expect(ok(readAlgebraic('cos(45°) + sin(45°) j'))).toEqualRotation(LEFT_90, 1e-15);
    expect(ok(readAlgebraic('1 + j'))).toEqualRotation(LEFT_90, 1e-15); // normalized, with a note
    expect((readAlgebraic('1 + j') as { note?: string }).note).toMatch(/\|q\| = 1\.4142/);
  });
  test('pilot angles: pitch up 90° is +90° about +X, roll left 90° is +90° about +Z', () => {
    // Nose along −Z; Rx(+90°) takes (0, 0, −1) to (0, 1, 0): nose up. Rz(+90°) takes +X (right wing) to +Y: right wing up.
    expect(ok(RPY_FIELD.fromValues([0, 90, 0], ctx)).rotate({ x: 0, y: 0, z: -1 })).toEqualVec3({ x: 0, y: 1, z: 0 }, 1e-15);
    expect(ok(RPY_FIELD.fromValues([0, 0, 90], ctx)).rotate({ x: 1, y: 0, z: 0 })).toEqualVec3({ x: 0, y: 1, z: 0 }, 1e-15);
    // Yaw first, then pitch about the yawed right wing: yaw 90° left then pitch up 90° points the nose up, right wing along −Z.
    const q = ok(RPY_FIELD.fromValues([90, 45, 0], ctx));
    expect(q.rotate({ x: 0, y: 0, z: -1 })).toEqualVec3({ x: -S, y: S, z: 0 }, 1e-15);
  });
});

describe('gimbal lock: the Euler field shows a family of angles and which one was chosen', () => {
  test.each(EULER_SEQUENCES.map((s) => [s]))('%s at its singular middle angle', (seq) => {
    const mids = isProperEuler(seq) ? [0, 180] : [90, -90];
    for (const mid of mids) {
      const q = Quaternion.fromEuler([40 * DEG, mid * DEG, 25 * DEG], seq);
      const family = gimbalFamily(q, seq);
      expect(family, `${seq} at middle ${mid}°`).not.toBeNull();
      // The chosen angles and the other members all give this rotation.
      for (const member of [family!.chosen, ...family!.others]) {
        expect(Quaternion.fromEuler(member.map((a) => a * DEG), seq)).toEqualRotation(q, 1e-9);
      }
      // The fixed combination is the same for all of them.
      const combo = (m: readonly number[]): number => (family!.fixed === 'sum' ? m[0]! + m[2]! : m[0]! - m[2]!);
      for (const member of family!.others) {
        const d = (((combo(member) - family!.valueDeg) % 360) + 540) % 360 - 180;
        expect(Math.abs(d)).toBeLessThan(1e-9);
      }
    }
  });

  test('away from gimbal lock there is no family', () => {
    expect(gimbalFamily(Quaternion.fromEuler([0.4, 0.3, 0.2], 'XYZ'), 'XYZ')).toBeNull();
  });

  test('the 90° left turn is gimbal locked in XYZ (middle angle 90°), with c = 0 chosen', () => {
    const family = gimbalFamily(LEFT_90, 'XYZ')!;
    expect(family.chosen.map((a) => +a.toFixed(9))).toEqual([0, 90, 0]);
  });
});

describe('invalid input in each field is rejected with a message naming the box', () => {
  const ctx = { seq: 'ZXZ' as EulerSequence };
  test.each(NUMERIC_FIELDS.map((f) => [f.id, f] as const))('%s: a word instead of a number', (_id, field) => {
    const texts = field.toValues(LEFT_90, ctx).map((v) => formatNumber(v, 4));
    texts[1] = 'abc';
    const r = readField(field, texts, ctx);
    expect(r.ok).toBe(false);
    if (!r.ok) {
      expect(r.invalid).toEqual([1]);
      expect(r.message).toContain(field.labels(ctx)[1]!);
      expect(r.message).toMatch(/"abc" is not a number \(unknown name "abc"/);
    }
  });

  test('an empty box and a decimal comma have their own words', () => {
    const empty = readField(COMPONENTS_FIELD, ['', '1', '0', '0'], ctx);
    expect(!empty.ok && empty.message).toMatch(/x \(i\): "" is not a number \(it is empty\)/);
    const comma = readField(COMPONENTS_FIELD, ['0,5', '1', '0', '0'], ctx);
    expect(!comma.ok && comma.message).toMatch(/use a point, not a comma/);
  });

  test('the zero quaternion is not a rotation', () => {
    const r = COMPONENTS_FIELD.fromValues([0, 0, 0, 0], ctx);
    expect(r.ok).toBe(false);
    expect(!r.ok && r.message).toMatch(/zero quaternion is not a rotation/);
    expect(readAlgebraic('0').ok).toBe(false);
  });

  test('the algebraic field names what it could not read', () => {
    const r = readAlgebraic('0.7 j + 0.7 q');
    expect(!r.ok && r.message).toMatch(/unknown name "q" at character 13/);
    expect(!readAlgebraic('(j + 1').ok && (readAlgebraic('(j + 1') as { message: string }).message).toMatch(/"\(" at character 1 is never closed/);
  });

  test('a zero axis with a non-zero angle is rejected; with angle 0 it is the identity', () => {
    const r = AXIS_ANGLE_FIELD.fromValues([0, 0, 0, 30], ctx);
    expect(!r.ok && r.invalid).toEqual([0, 1, 2]);
    expect(!r.ok && r.message).toMatch(/axis is the zero vector/);
    expect(ok(AXIS_ANGLE_FIELD.fromValues([0, 0, 0, 0], ctx))).toEqualRotation(Quaternion.identity());
  });

  test('matrices: reflection, singular, scale and skew are each named, with the boxes of the guilty columns', () => {
    const reflection = readMatrix([1, 0, 0, 0, 1, 0, 0, 0, -1]);
    expect(!reflection.ok && reflection.message).toMatch(/determinant is -1 < 0: this matrix mirrors/);
    const singular = readMatrix([1, 0, 0, 0, 1, 0, 0, 0, 0]);
    expect(!singular.ok && singular.message).toMatch(/determinant is 0/);
    const scaled = readMatrix([1, 0, 0, 0, 2, 0, 0, 0, 1]);
    expect(!scaled.ok && scaled.message).toMatch(/Column Y .* has length 2, not 1: this matrix scales/);
    expect(!scaled.ok && scaled.invalid).toEqual([1, 4, 7]);
    const skewed = readMatrix([1, 0.5, 0, 0, 1, 0, 0, 0, 1]);
    expect(!skewed.ok && skewed.message).toMatch(/has length 1\.118|meet at/);
    const shear = readMatrix([1, Math.sin(0.2), 0, 0, Math.cos(0.2), 0, 0, 0, 1]);
    expect(!shear.ok && shear.message).toMatch(/Columns X and Y meet at 78\.54°, not 90°: this matrix skews/);
  });
});
