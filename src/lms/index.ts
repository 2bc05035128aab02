/**
 * LMS reporting for the SCORM package: when the page runs inside an LMS (a SCORM API in a parent
 * frame or the opener), it reports score, completion and interactions (see reporter.ts). Outside an
 * LMS nothing happens and the site works as always; main.ts loads this module only in a frame or a
 * window opened by another.
 */
import exercises from 'virtual:exercises-index';
import { readProgress } from '../exercises/progress';
import { startReporting } from './reporter';
import { connectToLms } from './session';

/** Connects to the LMS if there is one and reports until the page is left. Returns the SCORM version, or undefined. */
export function startLmsReporting(): string | undefined {
  const session = connectToLms();
  if (!session) return undefined;
  const graded = exercises.filter((e) => !e.error);
  const stop = startReporting(session, document, () => ({ solved: graded.filter((e) => readProgress(e.id).solved).length, total: graded.length }));
  window.addEventListener('pagehide', stop, { once: true });
  document.documentElement.dataset.lms = session.version;
  return session.version;
}
