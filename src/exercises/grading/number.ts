/**
 * Grader of `number` parts: a real number, optionally an angle in the part's unit. An angle typed
 * with its unit (`22.5°`, `22.5 deg`) always counts as degrees, whatever the part's unit.
 */
import { quat as Qm, usesDegrees, type Q } from '../../notation/index.ts';
import type { FeedbackItem, GradeContext, NumberPart, Verdict } from '../types.ts';
import { absoluteTolerance, expectedValues, exerciseMisconceptions } from './common.ts';
import { closeVerdict, judgePrecision } from './precision.ts';
import { readStudent, restatedForm, unreadable } from './read.ts';
import { numberRules } from './rules.ts';
import { closeTo, instructorNames, partTolerance, samplePoints } from './sample.ts';
import { parse } from '../../notation/index.ts';
import { DEG_PER_RAD } from '../../math/index.ts';

/** Grades a number typed as text. */
export function gradeNumber(part: NumberPart, text: string, ctx: GradeContext): Verdict {
  const tolerance = partTolerance(part.tolerance);
  const points = samplePoints([], ctx, part.id);
  const [e] = expectedValues(part.expected, [], ctx, points, `${part.id}: the expected answer`);
  // The expected value is in the part's unit; written with ° it evaluates to radians, so convert back.
  const expectedParsed = parse(part.expected, { variables: instructorNames([], ctx) });
  const expected = part.unit === 'deg' && expectedParsed.ok && usesDegrees(expectedParsed.node) ? e.w * DEG_PER_RAD : e.w;

  const student = readStudent(text, [], points);
  if (!student.ok) return student.verdict;
  const [s] = student.values;
  // A number first, then the question restated: "1 + 0.5 i" says it is not a number before anything else.
  if (Math.hypot(s.x, s.y, s.z) > 1e-12) return unreadable('this answer is a single number, but yours has i, j or k parts');
  const restated = restatedForm(part, student.node, points, ctx);
  if (restated) return restated;
  const explicitDegrees = usesDegrees(student.node);
  const inUnit = (q: Q) => (part.unit === 'deg' && explicitDegrees ? q.w * DEG_PER_RAD : q.w);
  const value = inUnit(s);
  if (closeTo(value, expected, tolerance)) return { status: 'correct', feedback: [] };
  const judgement = judgePrecision(student.node, points, (values) => [inUnit(values[0]) - expected], absoluteTolerance(tolerance, [Qm.real(expected)]), part.digits);
  if (judgement.kind === 'within') return { status: 'correct', feedback: [] };
  if (judgement.kind === 'coarse') return closeVerdict(judgement);

  const feedback: FeedbackItem[] = exerciseMisconceptions(part.misconceptions, text, [], ctx, points, (values) => closeTo(value, values[0].w, tolerance));
  for (const item of numberRules(value, expected, part.unit, explicitDegrees, tolerance)) {
    if (!feedback.some((f) => f.rule === item.rule)) feedback.push(item);
  }
  return { status: 'incorrect', feedback };
}
