/**
 * Who is answering, and in which deployment: the progress store, the answer memory and the choice of
 * variant are keyed by it. Outside an LMS the learner is this browser (a random id kept in storage),
 * and progress keeps its plain keys (`rotations:exercise:<id>`), as every earlier version wrote them.
 * Inside an LMS the learner is the LMS's `student_id` and the deployment is the package's path, so
 * two students on one lab PC, or two packages of the course in one LMS, never share progress.
 */
import { hashString } from '../math/random';

/** The learner the page works for. */
export interface Learner {
  /** The LMS's learner id, or this browser's id outside an LMS. */
  readonly id: string;
  /** True inside an LMS: the LMS is then the store of record. */
  readonly lms: boolean;
  /** The deployment (the package's folder), inside an LMS. */
  readonly deployment?: string;
}

const BROWSER_ID_KEY = 'rotations:browser-id';
let lmsLearner: Learner | undefined;

/** Makes the LMS's learner the page's learner (called once the LMS session is open, before any exercise shows). */
export function setLmsLearner(id: string, deployment: string): void {
  lmsLearner = { id: id.trim() === '' ? 'anonymous' : id, lms: true, deployment };
}

/** Forgets the LMS learner (tests; a page that leaves its LMS). */
export function clearLmsLearner(): void {
  lmsLearner = undefined;
}

/** True inside an LMS (the LMS is then the store of record); touches no storage. */
export function inLms(): boolean {
  return lmsLearner !== undefined;
}

/** The learner the page works for now. */
export function currentLearner(storage: () => Storage | null = defaultStorage): Learner {
  return lmsLearner ?? { id: browserId(storage), lms: false };
}

/** The deployment of a page at `pathname`: its folder (`/course/a/index.html` → `/course/a/`). */
export function deploymentOf(pathname: string): string {
  return pathname.replace(/[^/]*$/, '') || '/';
}

/**
 * The prefix of this learner's storage keys: `rotations:` outside an LMS (the keys every version
 * wrote), `rotations:lms:<deployment>:<learner>:` inside one (both hashed: short, and no separator
 * inside them).
 */
export function storagePrefix(): string {
  if (!lmsLearner) return 'rotations:';
  const h = (text: string) => (hashString(text) >>> 0).toString(36);
  return `rotations:lms:${h(lmsLearner.deployment ?? '')}:${h(lmsLearner.id)}:`;
}

/**
 * The variant a learner gets when the address names none: fixed by the learner and the exercise, so
 * it is the same at every launch and on every device of the learner, and neighbours differ.
 */
export function learnerSeed(exerciseId: string, seeds: readonly number[], learner: Learner = currentLearner()): number {
  if (seeds.length <= 1) return seeds[0] ?? 1;
  return seeds[(hashString(`${learner.id}\u0000${exerciseId}`) >>> 0) % seeds.length];
}

/** This browser's learner id: made once, kept in storage (a fresh one per visit when storage fails). */
function browserId(storage: () => Storage | null): string {
  let store: Storage | null = null;
  try {
    store = storage();
    const known = store?.getItem(BROWSER_ID_KEY);
    if (known && /^[a-z0-9]{6,32}$/.test(known)) return known;
  } catch {
    store = null;
  }
  const id = fallbackId ?? Math.random().toString(36).slice(2, 12).padEnd(8, '0');
  fallbackId = id;
  try {
    store?.setItem(BROWSER_ID_KEY, id);
  } catch {
    // Storage refused: the id lives as long as the page.
  }
  return id;
}
let fallbackId: string | undefined;

function defaultStorage(): Storage | null {
  try {
    return typeof localStorage === 'undefined' ? null : localStorage;
  } catch {
    return null;
  }
}
