/**
 * Reports the student's work to the LMS: on start and after every graded attempt, the exercise set's
 * score (percent of exercises solved) and completion; per attempt, one interaction per part with the
 * student's response and its result; then a commit, so the gradebook is current even if the browser
 * is closed without a goodbye. The session ends when the page is left.
 */
import { onAttempt, type AttemptDetail } from '../exercises/attempt-event';
import { INTERACTION_COUNT, interactionWrites, progressWrites, type SetProgress } from './cmi';
import type { LmsSession } from './session';

/** Where the reporter reads the set's progress (the exercise index and the progress store in the app). */
export type ProgressSource = () => SetProgress;

/** Starts reporting attempts heard under `target` to `session`; returns the function that stops it. */
export function startReporting(session: LmsSession, target: EventTarget, progress: ProgressSource): () => void {
  const refused: string[] = [];
  const write = (writes: Parameters<LmsSession['set']>[0]) => refused.push(...session.set(writes));

  write(progressWrites(session.version, progress()));
  session.commit();

  const stop = onAttempt(target, (attempt: AttemptDetail) => {
    const count = Number.parseInt(session.get(INTERACTION_COUNT), 10);
    let index = Number.isFinite(count) && count >= 0 ? count : 0;
    for (const part of attempt.parts) write(interactionWrites(session.version, index++, attempt, part));
    write(progressWrites(session.version, progress()));
    session.commit();
  });
  return () => {
    stop();
    session.finish();
  };
}
