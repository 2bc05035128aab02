/**
 * The connection to an LMS, through the pipwerks SCORM API wrapper (as the npm package
 * `@szenadam/scorm-api-wrapper`): it finds `API_1484_11` (SCORM 2004) or `API` (SCORM 1.2) in this
 * window, its parents and its opener, initializes the session, marks a new attempt "incomplete", and
 * on terminate sets the exit mode ("suspend" while not completed), the parts that are easy to get wrong.
 */
import WrapperModule from '@szenadam/scorm-api-wrapper';
import type { CmiWrite, ScormVersion } from './cmi';

// The package is CommonJS with `exports.default`; Vite 8 hands the whole exports object to a default
// import (Node's interop), other tools the class itself: accept both.
const ScormApiWrapper: typeof WrapperModule =
  typeof WrapperModule === 'function' ? WrapperModule : (WrapperModule as unknown as { default: typeof WrapperModule }).default;

/** What the reporter needs from an LMS session (tests pass a fake). */
export interface LmsSession {
  readonly version: ScormVersion;
  get(element: string): string;
  /** Writes each pair; returns the elements the LMS refused (empty when all went in). */
  set(writes: readonly CmiWrite[]): string[];
  /** Asks the LMS to store what was written (LMSCommit / Commit). */
  commit(): boolean;
  /** Ends the session (LMSFinish / Terminate); later calls do nothing. */
  finish(): void;
}

/** Connects to the LMS that launched this page, or returns undefined when there is none (or it refuses). */
export function connectToLms(): LmsSession | undefined {
  const scorm = new ScormApiWrapper(false);
  try {
    // Reading `API` on a parent from another origin throws: then there is no LMS for us.
    if (!scorm.initialize()) return undefined;
  } catch {
    return undefined;
  }
  const version: ScormVersion = scorm.scormVersion === '2004' ? '2004' : '1.2';
  let open = true;
  return {
    version,
    get: (element) => (open ? String(scorm.dataGet(element) ?? '') : ''),
    set: (writes) => (open ? writes.filter(([element, value]) => !scorm.dataSet(element, value)).map(([element]) => element) : []),
    commit: () => open && scorm.save(),
    finish() {
      if (!open) return;
      open = false;
      scorm.terminate();
    },
  };
}
