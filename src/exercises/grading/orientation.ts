/**
 * Grader of `orientation` parts: the student turned a model to match a ghost target; graded by the
 * angle between the two rotations (q and −q are the same), within `toleranceDeg`.
 */
import { quat as Qm, type Q } from '../../notation/index.ts';
import type { FeedbackItem, GradeContext, OrientationPart, Verdict } from '../types.ts';
import { expectedValues, exerciseMisconceptions, fmt } from './common.ts';
import { describeRotation } from './rules.ts';
import { samplePoints } from './sample.ts';
import { DEG_PER_RAD } from '../../math/index.ts';

/** Grades the student's rotation (a quaternion, normalized here). */
export function gradeOrientation(part: OrientationPart, student: Q, ctx: GradeContext): Verdict {
  const points = samplePoints([], ctx, part.id);
  const [target] = expectedValues(part.expected, [], ctx, points, `${part.id}: the target`);
  const n = Qm.norm(student);
  if (!(n > 0) || !Number.isFinite(n)) return { status: 'unreadable', message: 'the model has no valid orientation (its quaternion is 0 or not finite)' };
  const s = Qm.scale(student, 1 / n);
  const off = Qm.rotationAngleBetween(s, target) * DEG_PER_RAD;
  if (off <= part.toleranceDeg) {
    return { status: 'correct', feedback: [{ rule: 'orientation-off', text: `Your model is within ${fmt(off)}° of the target (tolerance ${fmt(part.toleranceDeg)}°).` }] };
  }
  // The exercise's own misconceptions first: a listed wrong orientation matches within the same tolerance.
  const feedback: FeedbackItem[] = exerciseMisconceptions(part.misconceptions, '', [], ctx, points, (values) =>
    Qm.rotationAngleBetween(s, values[0]) * DEG_PER_RAD <= part.toleranceDeg,
  );
  const start = part.start ? expectedValues(part.start, [], ctx, points, `${part.id}: the start orientation`)[0] : Qm.ONE;
  const startOff = Qm.rotationAngleBetween(s, start) * DEG_PER_RAD;
  if (startOff <= part.toleranceDeg) {
    feedback.push({ rule: 'identity', text: 'The model is still where it started: turn it (drag it, or use the buttons or the arrow keys) until it covers the ghost.' });
  } else {
    const inverse = Qm.rotationAngleBetween(s, Qm.conj(target)) * DEG_PER_RAD;
    if (inverse <= part.toleranceDeg) {
      feedback.push({ rule: 'sign', text: 'You turned the right amount but the other way: with Y up, a positive turn about +Y is to the left.' });
    }
    const { axis, angle } = Qm.toAxisAngle(target);
    const twice = Qm.rotationAngleBetween(s, Qm.fromAxisAngle(axis, 2 * angle)) * DEG_PER_RAD;
    if (angle > 1e-6 && twice <= part.toleranceDeg) feedback.push({ rule: 'full-angle', text: 'You turned twice as far as the target.' });
  }
  feedback.push({ rule: 'orientation-off', text: `Your model is ${fmt(off)}° away from the target (it must be within ${fmt(part.toleranceDeg)}°). It is now ${describeRotation(s)}.` });
  return { status: 'incorrect', feedback };
}
