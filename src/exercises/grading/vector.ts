/**
 * Grader of `vector` parts: a 3D vector typed as `(a, b, c)` or as a pure quaternion `a i + b j + c k`
 * (the student may also type the product itself, `j*(x i + y j + z k)*conj(j)`), numeric or symbolic
 * in the exercise's variables, compared component-wise at the sample points.
 */
import { quat as Qm } from '../../notation';
import type { FeedbackItem, GradeContext, VectorPart, Verdict } from '../types';
import { exerciseMisconceptions, fmt, fmtQ, sampleAnswer } from './common';
import { pointRules, roundedRule, type RuleInput } from './rules';
import { allClose } from './sample';

/** Grades a vector typed as text. */
export function gradeVector(part: VectorPart, text: string, ctx: GradeContext): Verdict {
  const sampled = sampleAnswer(part, text, ctx);
  if (!sampled.ok) return sampled.verdict;
  const { tolerance, points, expected, student } = sampled;
  const s = student.values;
  // A vector has no real part: compare all four components, so a leftover real part is wrong.
  if (allClose(s, expected, tolerance)) return { status: 'correct', feedback: [] };

  const same = (values: typeof s) => allClose(s, values, tolerance);
  const feedback: FeedbackItem[] = exerciseMisconceptions(part.misconceptions, text, part.variables, ctx, points, same);
  const input: RuleInput = { node: student.node, student: s, expected, points, tolerance, rotation: false };
  const point = part.variables.length === 3 ? part.variables : undefined;
  const builtin = [...pointRules(input, point), ...roundedRule(input)];
  for (const item of builtin) if (!feedback.some((f) => f.rule === item.rule)) feedback.push(item);
  if (feedback.length === 0 && s.every((v) => Math.abs(v.w) < 1e-9) && expected.every((e, i) => Math.abs(Qm.norm(e) - Qm.norm(s[i])) > 1e-6)) {
    feedback.push({ rule: 'length', text: 'Your vector has a different length from the expected one: a rotation never changes lengths.' });
  }
  if (feedback.length === 0 && part.variables.length > 0) {
    // Nothing recognized: show what the answer gives at one sample point, so the student can check it by hand.
    const at = part.variables.map((v) => `${v} = ${fmt(points[0][v])}`).join(', ');
    feedback.push({ rule: 'describe', text: `At the sample point ${at} your answer is ${fmtVector(s[0])}, which is not the expected point there.` });
  }
  return { status: 'incorrect', feedback };
}

function fmtVector(v: { x: number; y: number; z: number; w: number }): string {
  return Math.abs(v.w) > 1e-12 ? fmtQ(v) : `(${fmt(v.x)}, ${fmt(v.y)}, ${fmt(v.z)})`;
}
