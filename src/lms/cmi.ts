/**
 * What the site writes into an LMS's SCORM data model (the "CMI"), as pure functions from the
 * student's work to `[element, value]` pairs, for SCORM 1.2 and SCORM 2004. The LMS shows these in
 * its gradebook and reports: one score for the exercise set, the completion, and one interaction per
 * answered part and attempt (what the student answered and whether it was right).
 */
import type { AttemptDetail, AttemptPart } from '../exercises/attempt-event';

/** The two SCORM run-time versions an LMS may offer (`window.API` / `window.API_1484_11`). */
export type ScormVersion = '1.2' | '2004';

/** One write into the data model. */
export type CmiWrite = readonly [element: string, value: string];

/** The exercise set's state, as the gradebook sees it. */
export interface SetProgress {
  readonly solved: number;
  readonly total: number;
}

/** SCORM 1.2 limits CMIFeedback to 255 characters, SCORM 2004 a fill-in item to 250 and a description to 250. */
const clip = (text: string, max: number) => (text.length > max ? text.slice(0, max - 1) + '…' : text);

/** The score in percent of exercises solved, a whole number (an empty set scores 0). */
export function scorePercent({ solved, total }: SetProgress): number {
  return total > 0 ? Math.round((100 * Math.min(solved, total)) / total) : 0;
}

/** Score and completion: "completed" once every exercise is solved, "incomplete" before. */
export function progressWrites(version: ScormVersion, progress: SetProgress): CmiWrite[] {
  const score = scorePercent(progress);
  const done = progress.total > 0 && progress.solved >= progress.total;
  if (version === '1.2') {
    return [
      ['cmi.core.score.min', '0'],
      ['cmi.core.score.max', '100'],
      ['cmi.core.score.raw', String(score)],
      ['cmi.core.lesson_status', done ? 'completed' : 'incomplete'],
    ];
  }
  return [
    ['cmi.score.min', '0'],
    ['cmi.score.max', '100'],
    ['cmi.score.raw', String(score)],
    ['cmi.score.scaled', String(score / 100)],
    ['cmi.completion_status', done ? 'completed' : 'incomplete'],
  ];
}

/** The interaction's identifier: exercise and part (`left-90.answer`); no white space, as both versions require. */
export function interactionId(exerciseId: string, part: AttemptPart): string {
  return `${exerciseId}.${part.id}`.replace(/[^A-Za-z0-9_.:-]/g, '_');
}

const pad = (n: number) => String(n).padStart(2, '0');

/** SCORM 1.2 CMITime (`HH:MM:SS`, local time) and SCORM 2004 time (`YYYY-MM-DDThh:mm:ss`). */
function scormTime(version: ScormVersion, at: number): string {
  const d = new Date(at);
  const time = `${pad(d.getHours())}:${pad(d.getMinutes())}:${pad(d.getSeconds())}`;
  return version === '1.2' ? time : `${d.getFullYear()}-${pad(d.getMonth() + 1)}-${pad(d.getDate())}T${time}`;
}

/**
 * SCORM 1.2 "choice" responses are single letters or digits separated by commas; choices with longer
 * ids are reported as "fill-in" so that a strict LMS does not refuse them.
 */
function type12(part: AttemptPart): string {
  if (part.kind === 'choice') return /^([0-9a-z](,[0-9a-z])*)?$/.test(part.response) ? 'choice' : 'fill-in';
  return part.kind === 'orientation' ? 'performance' : 'fill-in';
}

/** The writes of one part of an attempt as interaction number `index` (the LMS's `_count` before it). */
export function interactionWrites(version: ScormVersion, index: number, attempt: AttemptDetail, part: AttemptPart): CmiWrite[] {
  const n = `cmi.interactions.${index}`;
  const id = interactionId(attempt.exerciseId, part);
  if (version === '1.2') {
    return [
      [`${n}.id`, id],
      [`${n}.type`, type12(part)],
      [`${n}.student_response`, clip(part.response, 255)],
      [`${n}.result`, part.result === 'incorrect' ? 'wrong' : part.result],
      [`${n}.weighting`, part.result === 'neutral' ? '0' : '1'],
      [`${n}.time`, scormTime(version, attempt.at)],
    ];
  }
  const description = clip(part.label ? `${attempt.title} (${part.label})` : attempt.title, 250);
  const choice = part.kind === 'choice';
  return [
    [`${n}.id`, id],
    [`${n}.type`, choice ? 'choice' : part.kind === 'orientation' ? 'other' : 'fill-in'],
    [`${n}.description`, description],
    // 2004 separates items with "[,]"; a fill-in answer is one item (its own commas stay).
    [`${n}.learner_response`, choice ? part.response.split(',').join('[,]') : clip(part.response.replaceAll('[,]', ','), 250)],
    [`${n}.result`, part.result],
    [`${n}.weighting`, part.result === 'neutral' ? '0' : '1'],
    [`${n}.timestamp`, scormTime(version, attempt.at)],
  ];
}

/** The data-model element that counts the interactions stored so far. */
export const INTERACTION_COUNT = 'cmi.interactions._count';
