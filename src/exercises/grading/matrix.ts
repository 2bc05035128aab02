/**
 * The `matrix` answer kind: a 3×3 matrix typed as rows, `[[a, b, c], [d, e, f], [g, h, i]]`,
 * `[a, b, c; d, e, f; g, h, i]` or one row per line, each entry in the answer language
 * (`cos(30°)`, `sqrt(2)/2`). Graded entry by entry; a `rotation` part also names what makes a
 * matrix not a rotation (slides 60–62, 66: the columns are the images of the X, Y, Z axes).
 */
import { Mat3, Quaternion } from '../../math/index.ts';
import type { Env, Q } from '../../notation/index.ts';
import type { FeedbackItem, GradeContext, MatrixPart, Tolerance, Verdict } from '../types.ts';
import { ExerciseError, fmt, ownMisconceptions } from './common.ts';
import { insideBrackets, readReal, splitTopLevel, type Piece, type PieceResult } from './pieces.ts';
import { describeRotation } from './rules.ts';
import { closeTo, instructorNames, partTolerance, samplePoints } from './sample.ts';

/** Rows of numbers, as written on paper. */
export type Rows = readonly (readonly number[])[];

const ORDINAL = ['first', 'second', 'third'];

/** Splits the text into rows of entry pieces (not yet read), or says why it is not a 3×3 layout. */
function layout(text: string): PieceResult<Piece[][]> {
  const whole: Piece = { text: text.trim(), start: text.length - text.trimStart().length };
  let body = whole;
  let rows: Piece[];
  const inner = insideBrackets(whole);
  if (inner && /^[[(]/.test(inner.text)) {
    // [[…], […], […]]: the rows are the bracketed groups inside.
    body = inner;
    rows = splitTopLevel(body, ',;\n');
  } else {
    if (inner && /[;\n]/.test(inner.text)) body = inner; // [a, b, c; d, e, f; …]
    rows = splitTopLevel(body, ';\n');
  }
  rows = rows.filter((r) => r.text !== '').map((r) => insideBrackets(r) ?? r);
  if (rows.length !== 3) {
    return {
      ok: false,
      error: { message: `a 3×3 matrix has 3 rows, this has ${rows.length}: write [[a, b, c], [d, e, f], [g, h, i]] or one row per line`, position: (rows[3] ?? whole).start + 1 },
    };
  }
  const out: Piece[][] = [];
  for (const [r, row] of rows.entries()) {
    const entries = row.text.includes(',') ? splitTopLevel(row, ',') : splitTopLevel(row, ' \t').filter((p) => p.text !== '');
    if (entries.length !== 3) {
      return {
        ok: false,
        error: { message: `the ${ORDINAL[r]} row has ${entries.length} ${entries.length === 1 ? 'entry' : 'entries'}, a row of a 3×3 matrix has 3 (separate them with commas)`, position: row.start + 1 },
      };
    }
    out.push(entries);
  }
  return { ok: true, value: out };
}

/** Reads a matrix typed as rows; each entry may use `names` (the exercise's parameters, for expected answers). */
export function readMatrix(text: string, names: readonly string[] = [], env: Env = {}): PieceResult<Rows> {
  if (text.trim() === '') return { ok: false, error: { message: 'the answer is empty: type the matrix row by row', position: 1 } };
  const l = layout(text);
  if (!l.ok) return l;
  const rows: number[][] = [];
  for (const [r, row] of l.value.entries()) {
    const values: number[] = [];
    for (const [c, piece] of row.entries()) {
      const v = readReal(piece, names, env, `entry (${r + 1}, ${c + 1})`);
      if (!v.ok) return v;
      values.push(v.value);
    }
    rows.push(values);
  }
  return { ok: true, value: rows };
}

/** The `Mat3` of rows. */
export const toMat3 = (rows: Rows): Mat3 => Mat3.fromRows(rows);

/** The rotation of a matrix if it is one (orthonormal within `eps`, det > 0). */
export function rotationOfMatrix(rows: Rows, eps = 1e-6): Q | undefined {
  const m = toMat3(rows);
  if (!m.isRotation(eps)) return undefined;
  const q = Quaternion.fromMatrix3(m, eps);
  return { x: q.x, y: q.y, z: q.z, w: q.w };
}

const transpose = (m: Rows): Rows => [0, 1, 2].map((r) => [0, 1, 2].map((c) => m[c][r]));
const columnOf = (m: Rows, c: number): number[] => [m[0][c], m[1][c], m[2][c]];
const dot = (a: readonly number[], b: readonly number[]): number => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];

/** True when every entry is within the tolerance. */
export function sameMatrix(a: Rows, b: Rows, tolerance: Tolerance): boolean {
  return a.every((row, r) => row.every((v, c) => closeTo(v, b[r][c], tolerance)));
}

const LOOSE: Tolerance = { abs: 1e-3 };
const AXES = ['X', 'Y', 'Z'];

/**
 * The column that is furthest from a rotation's (unit length, perpendicular to the others), with
 * what is wrong with it; undefined when the matrix is orthonormal within 1e-3.
 */
export function worstColumn(m: Rows): { column: number; text: string } | undefined {
  const cols = [0, 1, 2].map((c) => columnOf(m, c));
  let worst: { column: number; error: number; text: string } | undefined;
  for (let c = 0; c < 3; c++) {
    const length = Math.sqrt(dot(cols[c], cols[c]));
    const lengthError = Math.abs(length - 1);
    const others = [0, 1, 2].filter((o) => o !== c).map((o) => ({ o, d: dot(cols[c], cols[o]) / (Math.max(length, 1e-12) * Math.max(Math.sqrt(dot(cols[o], cols[o])), 1e-12)) }));
    const skew = others.reduce((a, b) => (Math.abs(b.d) > Math.abs(a.d) ? b : a));
    const error = Math.max(lengthError, Math.abs(skew.d));
    if (error <= 1e-3 || (worst && worst.error >= error)) continue;
    const parts: string[] = [];
    if (lengthError > 1e-3) parts.push(`has length ${fmt(length)}, not 1`);
    if (Math.abs(skew.d) > 1e-3) parts.push(`is not perpendicular to column ${skew.o + 1} (the angle between them is ${fmt((Math.acos(Math.max(-1, Math.min(1, skew.d))) * 180) / Math.PI)}°)`);
    worst = { column: c, error, text: `column ${c + 1} (the image of the ${AXES[c]} axis) ${parts.join(' and ')}` };
  }
  return worst && { column: worst.column, text: worst.text };
}

/** The built-in rules for a matrix answer that is not the expected one. */
export function matrixRules(student: Rows, expected: Rows, tolerance: Tolerance, rotation: boolean): FeedbackItem[] {
  const out: FeedbackItem[] = [];
  const e = toMat3(expected);
  const s = toMat3(student);
  const expectedRotation = e.isRotation(1e-6);
  const near = (a: Rows, b: Rows) => sameMatrix(a, b, tolerance) || sameMatrix(a, b, LOOSE);

  if (near(student, [[1, 0, 0], [0, 1, 0], [0, 0, 1]]) && !near(expected, [[1, 0, 0], [0, 1, 0], [0, 0, 1]])) {
    out.push({ rule: 'identity', text: 'That is the identity matrix: it leaves every point where it is. The columns must be where the X, Y and Z axes go.' });
  }
  if (near(student, transpose(expected)) && !near(student, expected)) {
    if (expectedRotation) {
      const q = Quaternion.fromMatrix3(e, 1e-6);
      const { axis, angle } = q.toAxisAngle();
      const aboutCoordinateAxis = [axis.x, axis.y, axis.z].filter((v) => Math.abs(v) < 1e-9).length === 2;
      if (aboutCoordinateAxis) {
        out.push({
          rule: 'opposite-angle',
          text: `This is the matrix of the opposite angle, ${fmt((-angle * 180) / Math.PI)}° instead of ${fmt((angle * 180) / Math.PI)}°: the two sines have swapped signs. With Y up and right-handed axes, a positive angle turns counter-clockwise seen from the tip of the axis (about +Y: to the left).`,
        });
      }
      out.push({
        rule: 'transpose',
        text: 'This is the transpose of the expected matrix, and for a rotation the transpose is the inverse: it turns the same amount the other way. Did you write the images of the axes as rows? They are the columns (slide 66).',
      });
    } else {
      out.push({ rule: 'rows-for-columns', text: 'Your rows are the expected columns: you wrote the matrix transposed. Each column is where one axis goes (slide 66).' });
    }
  }
  if (rotation || expectedRotation) {
    const det = s.determinant();
    const orthonormal = s.orthonormalityError() <= 1e-3;
    if (orthonormal && det < 0) {
      const flipped = [0, 1, 2].find((c) => closeRow(columnOf(student, c).map((v) => -v), columnOf(expected, c)));
      out.push({
        rule: 'reflection',
        text: `The determinant is ${fmt(det)}: this matrix is a reflection (a mirror image), not a rotation, which has determinant +1.${flipped === undefined ? '' : ` Column ${flipped + 1} points the wrong way.`}`,
      });
    } else if (!orthonormal) {
      const worst = worstColumn(student);
      if (worst) out.push({ rule: 'not-orthonormal', text: `This is not a rotation matrix: ${worst.text}. The columns of a rotation are unit vectors at right angles (slide 62).` });
    }
  }
  if (out.length === 0 && !sameMatrix(student, expected, tolerance) && sameMatrix(student, expected, { abs: 5e-3, rel: 5e-3 })) {
    const tol = tolerance.abs ?? (tolerance.rel === undefined ? 1e-6 : undefined);
    out.push({
      rule: 'rounded',
      text: `Very close, but not within the tolerance${tol !== undefined ? ` (${tol})` : ''}: rounded decimals such as 0.7071 are too coarse here. Type exact values, e.g. sqrt(2)/2 or cos(30°).`,
    });
  }
  return out;
}

function closeRow(a: readonly number[], b: readonly number[]): boolean {
  return a.every((v, i) => closeTo(v, b[i], LOOSE));
}

/** The expected matrix of a part for one variant; a broken one is the exercise's error. */
export function expectedMatrix(part: MatrixPart, ctx: GradeContext): Rows {
  const env = samplePoints([], ctx, part.id)[0];
  const r = readMatrix(part.expected, instructorNames([], ctx), env);
  if (!r.ok) throw new ExerciseError(`${part.id}: the expected matrix "${part.expected}" cannot be read: ${r.error.message}`);
  return r.value;
}

/** Grades a matrix typed as text. */
export function gradeMatrix(part: MatrixPart, text: string, ctx: GradeContext): Verdict {
  const expected = expectedMatrix(part, ctx);
  const tolerance = partTolerance(part.tolerance);
  const read = readMatrix(text);
  if (!read.ok) return { status: 'unreadable', message: read.error.message, position: read.error.position };
  const student = read.value;
  if (sameMatrix(student, expected, tolerance)) return { status: 'correct', feedback: [] };
  const feedback = ownMisconceptions(part.misconceptions, text, (equals) => {
    const r = readMatrix(equals, instructorNames([], ctx), ctx.params);
    return r.ok && sameMatrix(student, r.value, tolerance);
  });
  for (const item of matrixRules(student, expected, tolerance, part.equivalence === 'rotation')) if (!feedback.some((f) => f.rule === item.rule)) feedback.push(item);
  const rotation = feedback.length === 0 ? rotationOfMatrix(student) : undefined;
  if (rotation) feedback.push({ rule: 'describe', text: `Your matrix is ${describeRotation(rotation)}, which is not the asked rotation.` });
  return { status: 'incorrect', feedback };
}

/** Rows as LaTeX, for the preview. */
export function matrixLatex(rows: Rows): string {
  return `\\begin{bmatrix} ${rows.map((r) => r.map((v) => fmt(v)).join(' & ')).join(' \\\\ ')} \\end{bmatrix}`;
}
