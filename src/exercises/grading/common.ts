/**
 * Pieces every grader shares: reading the student's text at the sample points, and matching the
 * exercise's own misconceptions (`equals` an answer, or `pattern` on the input without spaces).
 */
import { parse, type Env, type Node, type Q } from '../../notation/index.ts';
import { formatNumber, formatNumberApart, formatQuaternion, type NumberStyle } from '../../notation/print.ts';
import type { AnswerForm, FeedbackItem, GradeContext, Misconception, QuaternionPart, Tolerance, VectorPart, Verdict } from '../types.ts';
import { forbiddenForm, forbiddenVerdict } from './forbid.ts';
import { coarseMessage, type PrecisionJudgement } from './precision.ts';
import { DEFAULT_TOLERANCE, instructorNames, instructorValues, partTolerance, samplePoints, valuesAt } from './sample.ts';

/** The student's answer read at every point, or the `unreadable` verdict that says why not. */
export type StudentRead = { ok: true; node: Node; values: Q[]; text: string } | { ok: false; verdict: Verdict };

/** Parses and evaluates the student's text; an error becomes `unreadable` (no attempt counted). */
export function readStudent(text: string, variables: readonly string[], points: readonly Env[]): StudentRead {
  if (text.trim() === '') return { ok: false, verdict: { status: 'unreadable', message: 'the answer is empty: type an answer first' } };
  const parsed = parse(text, { variables });
  if (!parsed.ok) return { ok: false, verdict: unreadable(parsed.error.message, parsed.error.position) };
  const values = valuesAt(parsed.node, points);
  if (!values.ok) return { ok: false, verdict: unreadable(values.error.message, values.error.position) };
  return { ok: true, node: parsed.node, values: values.values, text };
}

/** An `unreadable` verdict with its 1-based position. */
export function unreadable(message: string, position?: number): Verdict {
  return position === undefined ? { status: 'unreadable', message } : { status: 'unreadable', message, position };
}

/** An instructor's expression that does not work is the exercise's bug, not the student's: say so. */
export class ExerciseError extends Error {
  constructor(message: string) {
    super(message);
    this.name = 'ExerciseError';
  }
}

/** Evaluates an instructor expression (expected answer) or throws `ExerciseError`. */
export function expectedValues(text: string, variables: readonly string[], ctx: GradeContext, points: readonly Env[], what: string): Q[] {
  const r = instructorValues(text, instructorNames(variables, ctx), points);
  if (!r.ok) throw new ExerciseError(`${what} ${r.message}`);
  return r.values;
}

/**
 * The exercise's own misconceptions that fit, in file order. `same(values)` compares a
 * misconception's value with the student's under the part's equivalence and tolerance.
 * A misconception whose expression or pattern is broken is skipped (check-exercises reports it).
 */
export function exerciseMisconceptions(
  misconceptions: readonly Misconception[],
  text: string,
  variables: readonly string[],
  ctx: GradeContext,
  points: readonly Env[],
  same: (values: Q[]) => boolean,
): FeedbackItem[] {
  return ownMisconceptions(misconceptions, text, (equals) => {
    const r = instructorValues(equals, instructorNames(variables, ctx), points);
    return r.ok && same(r.values);
  });
}

/**
 * The exercise's own misconceptions that fit an answer of a kind with its own reader (matrix, Euler
 * angles, axis-angle), in file order: `pattern` on the input without white space, or `equals`
 * judged by `equalsFits` (which reads the misconception's value the way the kind reads answers).
 */
export function ownMisconceptions(misconceptions: readonly Misconception[], text: string, equalsFits: (equals: string) => boolean): FeedbackItem[] {
  const compact = text.replace(/\s+/g, '');
  const out: FeedbackItem[] = [];
  for (const m of misconceptions) {
    let fits = false;
    if (m.pattern !== undefined) {
      try {
        fits = new RegExp(m.pattern).test(compact);
      } catch {
        fits = false;
      }
    }
    if (!fits && m.equals !== undefined) fits = equalsFits(m.equals);
    if (fits && !out.some((f) => f.html === m.feedbackHtml)) out.push({ rule: 'exercise', html: m.feedbackHtml });
  }
  return out;
}

/** Formats a number for feedback: up to 4 significant decimals, no float noise. */
export function fmt(v: number): string {
  return formatNumber(v, FEEDBACK);
}

/** Numbers in feedback: up to 4 decimals, an exponent for tiny and huge values, float noise as 0. */
export const FEEDBACK: NumberStyle = { digits: 4, zeroBelow: 5e-13, exponent: { below: 1e-3, above: 1e5, digits: 2 }, minus: 'ascii' };

/** A number for a message that compares it with `other` (a norm with 1), with the digits it takes to differ. */
export function fmtApart(v: number, other: number): string {
  return formatNumberApart(v, other, { minus: 'ascii' });
}

/** A quaternion for feedback, labelled and real part last: `0.7071 j + 0.7071`. */
export function fmtQ(a: Q): string {
  return formatQuaternion(a, { ...FEEDBACK, minus: 'true' });
}

/** What the quaternion and vector graders compare: both sides at the same sample points. */
export type SampledAnswer =
  | { ok: true; tolerance: Tolerance; points: Env[]; expected: Q[]; student: Extract<StudentRead, { ok: true }> }
  | { ok: false; verdict: Verdict };

/**
 * Evaluates the expected answer and the student's text at the part's sample points (seeded by the
 * variant), with the part's tolerance or the default one; an unreadable answer gives its verdict.
 */
export function sampleAnswer(part: QuaternionPart | VectorPart, text: string, ctx: GradeContext): SampledAnswer {
  const tolerance = partTolerance(part.tolerance);
  const points = samplePoints(part.variables, ctx, part.id);
  const expected = expectedValues(part.expected, part.variables, ctx, points, `${part.id}: the expected answer`);
  const student = readStudent(text, part.variables, points);
  if (!student.ok) return { ok: false, verdict: student.verdict };
  const restated = restatedForm(part, student.node, points, ctx);
  if (restated) return { ok: false, verdict: restated };
  return { ok: true, tolerance, points, expected, student };
}

/** The `forbidden` verdict if the answer restates the question (the part's `forbid:`), else undefined. */
export function restatedForm(part: AnswerForm & { variables?: readonly string[] }, node: Node, points: readonly Env[], ctx: GradeContext): Verdict | undefined {
  if (!part.forbid?.length) return undefined;
  const names = instructorNames(part.variables ?? [], ctx);
  const items = part.forbid.map((text) => {
    const parsed = text === '/' ? undefined : parse(text, { variables: names });
    return { text, node: parsed?.ok ? parsed.node : undefined };
  });
  const what = forbiddenForm(node, points, items);
  return what === undefined ? undefined : forbiddenVerdict(what);
}

/** The part's absolute tolerance at the expected values (a relative one scaled by their size). */
export function absoluteTolerance(tolerance: Tolerance, expected: readonly Q[]): number {
  const size = Math.max(0, ...expected.flatMap((e) => [e.x, e.y, e.z, e.w].map(Math.abs)));
  const abs = tolerance.abs ?? (tolerance.rel === undefined ? DEFAULT_TOLERANCE.abs : 0);
  return Math.max(abs, (tolerance.rel ?? 0) * size);
}

/** The verdict for an answer that is right to the digits typed, but with too few of them. */
export function closeVerdict(judgement: Extract<PrecisionJudgement, { kind: 'coarse' }>): Verdict {
  return { status: 'unreadable', lead: CLOSE_LEAD, message: coarseMessage(judgement) };
}

/** The lead of a "close" verdict. */
export const CLOSE_LEAD = 'Close:';

/** Component differences of two quaternion lists, flattened (the residual a precision check compares with 0). */
export function differences(as: readonly Q[], bs: readonly Q[]): number[] {
  return as.flatMap((a, i) => [a.x - bs[i].x, a.y - bs[i].y, a.z - bs[i].z, a.w - bs[i].w]);
}
