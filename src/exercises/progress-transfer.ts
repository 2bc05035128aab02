/**
 * Export and import of a student's progress, for students without an LMS who change device: a JSON
 * file with each exercise's status, score, attempts and last answers, and the stored entries
 * themselves (copied whole, so whatever the progress store keeps survives the trip). Importing
 * refuses a file that is not one of ours, or is damaged, with a clear message and changes nothing;
 * an accepted file never replaces progress that is further ahead on this device.
 *
 * An imported file is anyone's to write (a student can edit it, a friend can send one), and what it
 * holds is later formatted, compared and exported again: `"updatedAt": 1e300` once made "Download my
 * progress" throw ("Invalid time value") and the printable summary never render. So import checks
 * every field it will use against IMPORT_LIMITS and refuses the whole file naming the field; and the
 * exporter and the summary read stored data that never came through import (an older version, a
 * curious student) without throwing.
 */
import { onAttempt } from './attempt-event';
import { inLms, storagePrefix } from './learner';
import { PROGRESS_KEY_PREFIX, progressKey, ProgressStore, type Progress } from './progress';
import { exerciseCredit } from './set-score';
import { LIMITS } from '../notation/errors';
import { quote } from '../notation/errors';

/** Where the last answers of an exercise are kept (`{ at, answers: { partId: text } }`). */
export const ANSWERS_KEY_PREFIX = 'rotations:answers:';

/** The key of an exercise's last answers for the current learner (./learner). */
export function answersKey(id: string): string {
  return `${storagePrefix()}answers:${id}`;
}
/** What an imported file may hold; anything outside refuses the file, naming the field. */
export const IMPORT_LIMITS = {
  /** No date before the site existed: an earlier one is a damaged or made-up file. */
  earliest: Date.UTC(2020, 0, 1),
  /** A clock up to a day ahead of this one (time zones, a device set wrong) is accepted. */
  aheadMs: 24 * 60 * 60 * 1000,
  /** Graded attempts of one exercise. */
  maxAttempts: 100_000,
  /** Stored entries in one file (two per exercise at most). */
  maxEntries: 2_000,
  /** Characters of one stored entry. */
  maxEntryLength: 20_000,
  /** Parts with a last answer in one exercise, and characters of a part's id. */
  maxParts: 50,
  maxPartIdLength: 64,
  /** Characters of one last answer: what an answer field takes (its maxlength). */
  maxAnswerLength: LIMITS.maxLength,
  /** Characters of an exercise id in a key. */
  maxIdLength: 64,
} as const;

/** The file's `format`: a file without it is not ours. */
export const PROGRESS_FILE_FORMAT = 'rotations-lecture-progress';
/** Version 2 adds each exercise's attempt records (diagnosis, mistake, answer) inside its stored entry; version 1 files still import. */
export const PROGRESS_FILE_VERSION = 2;
/** The oldest file version this site still reads. */
export const OLDEST_PROGRESS_FILE_VERSION = 1;
/** Larger files are refused before reading: ours are a few kilobytes. */
export const MAX_FILE_BYTES = 1_000_000;

/** The last answers of one exercise. */
export interface LastAnswers {
  readonly at: number;
  readonly answers: Readonly<Record<string, string>>;
}

/** One exercise in the file, for people (the import reads `storage`). */
export interface ExerciseSummary {
  readonly id: string;
  readonly title: string;
  readonly status: 'solved' | 'tried' | 'not started';
  /** 1 when solved, else 0 (or the stored partial score, 0…1, where the store keeps one). */
  readonly score: number;
  readonly attempts: number;
  readonly lastAttempt?: string;
  readonly lastAnswers?: Readonly<Record<string, string>>;
}

/** The exported file. */
export interface ProgressFile {
  readonly format: typeof PROGRESS_FILE_FORMAT;
  readonly version: number;
  readonly exportedAt: string;
  readonly exercises: readonly ExerciseSummary[];
  /** The stored entries, key → value, exactly as in localStorage. */
  readonly storage: Readonly<Record<string, string>>;
  /** Stored entries left out because they were damaged (an import would refuse the file with them); absent when none. */
  readonly leftOut?: readonly string[];
}

/** What an import did, or why it refused. */
export type ImportResult =
  | { readonly ok: true; readonly imported: number; readonly keptLocal: number; readonly unknown: number }
  | { readonly ok: false; readonly message: string };

const ENTRY_KEY = new RegExp(`^rotations:(exercise|answers):([a-z0-9][a-z0-9-]{0,${IMPORT_LIMITS.maxIdLength - 1}})$`);

function safeGet(storage: Storage, key: string): string | null {
  try {
    return storage.getItem(key);
  } catch {
    return null;
  }
}

/** Parses stored last answers; anything else is undefined. */
export function parseLastAnswers(raw: string | null): LastAnswers | undefined {
  if (raw === null) return undefined;
  try {
    const v = JSON.parse(raw) as { at?: unknown; answers?: unknown };
    if (typeof v !== 'object' || v === null || typeof v.at !== 'number' || typeof v.answers !== 'object' || v.answers === null) return undefined;
    const answers = Object.entries(v.answers as Record<string, unknown>);
    if (!answers.every(([, text]) => typeof text === 'string')) return undefined;
    return { at: v.at, answers: Object.fromEntries(answers) as Record<string, string> };
  } catch {
    return undefined;
  }
}

/** Keeps the last answers of every graded attempt heard under `target` in `storage` (a failure only loses them). */
export function startAnswerMemory(target: EventTarget, storage: () => Storage | null): () => void {
  return onAttempt(target, (attempt) => {
    const value: LastAnswers = { at: attempt.at, answers: Object.fromEntries(attempt.parts.map((p) => [p.id, p.response])) };
    try {
      storage()?.setItem(answersKey(attempt.exerciseId), JSON.stringify(value));
    } catch {
      // Storage full or disabled: the progress store already tells the student.
    }
  });
}

/** `ms` as an ISO date, or undefined when it is absent, 0 or outside what a Date can hold (toISOString would throw). */
export function isoDate(ms: number | undefined): string | undefined {
  if (!ms || !Number.isFinite(ms)) return undefined;
  const d = new Date(ms);
  return Number.isNaN(d.getTime()) ? undefined : d.toISOString();
}

/** The summary of one exercise from `storage` (what the file and the printable summary show). */
export function summarize(storage: Storage, exercise: { id: string; title: string }): ExerciseSummary {
  const { progress } = new ProgressStore(() => storage).get(exercise.id);
  const last = parseLastAnswers(safeGet(storage, answersKey(exercise.id)));
  return {
    id: exercise.id,
    title: exercise.title,
    status: progress.solved ? 'solved' : progress.attempts > 0 ? 'tried' : 'not started',
    // The one credit rule of the set (./set-score): the stored partial score, 0 after the solution was seen.
    score: exerciseCredit(progress),
    attempts: progress.attempts,
    // Stored data need not have come through import: a time Date cannot hold is left out, never thrown on.
    lastAttempt: isoDate(progress.updatedAt),
    lastAnswers: last?.answers,
  };
}

/**
 * The progress file for `exercises` from `storage`. A stored entry that import would refuse (damaged,
 * or from a clock gone wrong) is left out and named in `leftOut`, so the file can always be imported.
 */
export function exportProgress(storage: Storage, exercises: readonly { id: string; title: string }[], now = new Date()): ProgressFile {
  const entries: Record<string, string> = {};
  const leftOut: string[] = [];
  for (const e of exercises) {
    // The file keeps plain keys whoever exported it, so it reads the same on any device.
    for (const [key, fileKey] of [[progressKey(e.id), PROGRESS_KEY_PREFIX + e.id], [answersKey(e.id), ANSWERS_KEY_PREFIX + e.id]]) {
      const value = safeGet(storage, key);
      if (value === null) continue;
      if (entryProblem(fileKey, value, now.getTime()) === undefined) entries[fileKey] = value;
      else leftOut.push(fileKey);
    }
  }
  return {
    format: PROGRESS_FILE_FORMAT,
    version: PROGRESS_FILE_VERSION,
    exportedAt: now.toISOString(),
    exercises: exercises.map((e) => summarize(storage, e)),
    storage: entries,
    ...(leftOut.length ? { leftOut } : {}),
  };
}

/** Why a file is not imported inside an LMS. */
export const IMPORT_IN_LMS = 'Inside your course (LMS) your progress and grade are kept by the LMS, so a progress file cannot be imported here. Nothing was changed.';

const NOT_OURS = 'This file is not a progress file of this lecture (export one with "Download my progress"). Nothing was changed.';

/** A value as a message shows it: numbers as written by JavaScript, text quoted and cut (quote). */
function shown(value: unknown): string {
  if (value === undefined) return 'missing';
  if (value === null) return 'null';
  if (typeof value === 'string') return quote(value, 40);
  if (typeof value === 'number' || typeof value === 'boolean') return String(value);
  return Array.isArray(value) ? 'a list' : 'an object';
}

const dayOf = (ms: number) => new Date(ms).toISOString().slice(0, 10);

/** Why `value` is not a date the site could have written (undefined when it is one). */
function dateProblem(value: unknown, now: number): string | undefined {
  const latest = now + IMPORT_LIMITS.aheadMs;
  if (typeof value === 'number' && Number.isFinite(value) && value >= IMPORT_LIMITS.earliest && value <= latest) return undefined;
  return `is ${shown(value)}, not a time from ${dayOf(IMPORT_LIMITS.earliest)} to ${dayOf(latest)} (milliseconds since 1970)`;
}

function countProblem(value: unknown, max: number): string | undefined {
  if (typeof value === 'number' && Number.isInteger(value) && value >= 0 && value <= max) return undefined;
  return `is ${shown(value)}, not a whole number from 0 to ${max}`;
}

function shareProblem(value: unknown): string | undefined {
  if (typeof value === 'number' && Number.isFinite(value) && value >= 0 && value <= 1) return undefined;
  return `is ${shown(value)}, not a score from 0 to 1`;
}

/**
 * Why one stored entry (`rotations:exercise:<id>` or `rotations:answers:<id>`) cannot be imported, as
 * `the field "updatedAt" … is 1e+300, not a time from …`; undefined when every field it has that the
 * site reads is in range. Other fields are kept as they are (the entry is copied whole) within its size.
 */
export function entryProblem(key: string, raw: unknown, now = Date.now()): string | undefined {
  const match = ENTRY_KEY.exec(key);
  if (!match) return `the entry ${quote(key, 60)} is not one of this lecture's (rotations:exercise:<id> or rotations:answers:<id>)`;
  const entry = `of the entry "${key}"`;
  if (typeof raw !== 'string') return `the entry "${key}" is ${shown(raw)}, not the text of a saved entry`;
  if (raw.length > IMPORT_LIMITS.maxEntryLength) return `the entry "${key}" is ${raw.length} characters long (at most ${IMPORT_LIMITS.maxEntryLength})`;
  let value: unknown;
  try {
    value = JSON.parse(raw);
  } catch {
    return `the entry "${key}" cannot be read (it is not JSON)`;
  }
  if (typeof value !== 'object' || value === null || Array.isArray(value)) return `the entry "${key}" is ${shown(value)}, not a saved entry`;
  const v = value as Record<string, unknown>;
  const field = (name: string, problem: string | undefined) => (problem === undefined ? undefined : `the field "${name}" ${entry} ${problem}`);
  if (match[1] === 'exercise') {
    return (
      field('attempts', countProblem(v.attempts, IMPORT_LIMITS.maxAttempts)) ??
      field('solved', typeof v.solved === 'boolean' ? undefined : `is ${shown(v.solved)}, not true or false`) ??
      (v.updatedAt === undefined ? undefined : field('updatedAt', dateProblem(v.updatedAt, now))) ??
      (v.best === undefined ? undefined : field('best', shareProblem(v.best))) ??
      (v.score === undefined ? undefined : field('score', shareProblem(v.score)))
    );
  }
  const at = field('at', dateProblem(v.at, now));
  if (at) return at;
  const answers = v.answers;
  if (typeof answers !== 'object' || answers === null || Array.isArray(answers)) return field('answers', `is ${shown(answers)}, not the answers by part`);
  const parts = Object.entries(answers as Record<string, unknown>);
  if (parts.length > IMPORT_LIMITS.maxParts) return field('answers', `has ${parts.length} parts (at most ${IMPORT_LIMITS.maxParts})`);
  for (const [part, text] of parts) {
    if (part.length === 0 || part.length > IMPORT_LIMITS.maxPartIdLength) return field('answers', `names a part ${quote(part, 40)}, which is not a part id (1 to ${IMPORT_LIMITS.maxPartIdLength} characters)`);
    if (typeof text !== 'string') return field(`answers.${part}`, `is ${shown(text)}, not the text of an answer`);
    if (text.length > IMPORT_LIMITS.maxAnswerLength) return field(`answers.${part}`, `is ${text.length} characters long (an answer field takes at most ${IMPORT_LIMITS.maxAnswerLength})`);
  }
  return undefined;
}

/**
 * Reads and checks a progress file: every stored entry must be readable and every field the site
 * uses in range, else the whole file is refused with the entry and field named.
 * @param now the time dates are checked against (a file cannot be from more than a day ahead)
 */
export function parseProgressFile(text: string, now = Date.now()): { ok: true; file: ProgressFile } | { ok: false; message: string } {
  if (text.length > MAX_FILE_BYTES) return { ok: false, message: 'This file is far too large to be a progress file of this lecture. Nothing was changed.' };
  let value: unknown;
  try {
    value = JSON.parse(text);
  } catch {
    return { ok: false, message: NOT_OURS };
  }
  const v = value as Partial<ProgressFile> | null;
  if (typeof v !== 'object' || v === null || v.format !== PROGRESS_FILE_FORMAT) return { ok: false, message: NOT_OURS };
  if (typeof v.version !== 'number' || !Number.isInteger(v.version) || v.version < OLDEST_PROGRESS_FILE_VERSION || v.version > PROGRESS_FILE_VERSION)
    return { ok: false, message: `This progress file was made by another version of the site (format version ${shown(v.version)}); this one reads versions ${OLDEST_PROGRESS_FILE_VERSION} to ${PROGRESS_FILE_VERSION}. Nothing was changed.` };
  if (typeof v.storage !== 'object' || v.storage === null || Array.isArray(v.storage)) return { ok: false, message: 'This progress file is damaged: it has no saved progress in it. Nothing was changed.' };
  const entries = Object.entries(v.storage as Record<string, unknown>);
  if (entries.length > IMPORT_LIMITS.maxEntries) return { ok: false, message: `This progress file is damaged: it has ${entries.length} entries (at most ${IMPORT_LIMITS.maxEntries}). Nothing was changed.` };
  for (const [key, entry] of entries) {
    const problem = entryProblem(key, entry, now);
    if (problem) return { ok: false, message: `This progress file is damaged: ${problem}. Nothing was changed.` };
    // The store's own reading, too: what it cannot read, import must not write.
    const match = ENTRY_KEY.exec(key)!;
    if (match[1] === 'answers' ? !parseLastAnswers(entry as string) : !readEntry(match[2], entry as string))
      return { ok: false, message: `This progress file is damaged (the entry "${key}" cannot be read). Nothing was changed.` };
  }
  // Only what import uses goes on: the summaries (`exercises`) are for people and are not read.
  return { ok: true, file: { format: PROGRESS_FILE_FORMAT, version: PROGRESS_FILE_VERSION, exportedAt: typeof v.exportedAt === 'string' ? v.exportedAt.slice(0, 40) : '', exercises: [], storage: Object.fromEntries(entries) as Record<string, string> } };
}

/** A stored progress entry as the progress store reads it, or undefined if it cannot. */
function readEntry(id: string, raw: string): Progress | undefined {
  const one = new Map([[progressKey(id), raw]]);
  const storage = { getItem: (k: string) => one.get(k) ?? null } as Storage;
  const r = new ProgressStore(() => storage).get(id);
  return r.saved ? r.progress : undefined;
}

/** True when `a` is further ahead than `b`: solved beats unsolved, then more attempts, then the later attempt. */
function ahead(a: Progress, b: Progress): boolean {
  if (a.solved !== b.solved) return a.solved;
  if (a.attempts !== b.attempts) return a.attempts > b.attempts;
  return (a.updatedAt ?? 0) > (b.updatedAt ?? 0);
}

/**
 * Imports a checked file into `storage` for the exercises in `knownIds`: each exercise takes the
 * file's entries unless this device is further ahead. If a write fails, every write is undone.
 */
export function importProgress(storage: Storage, file: ProgressFile, knownIds: ReadonlySet<string>): ImportResult {
  // Inside an LMS the LMS is the store of record and the gradebook trusts it: a file (which anyone can
  // edit) could forge a grade, so it is not imported there.
  if (inLms()) return { ok: false, message: IMPORT_IN_LMS };
  const ids = new Set(Object.keys(file.storage).map((k) => ENTRY_KEY.exec(k)![2]));
  const writes: [string, string][] = [];
  let keptLocal = 0;
  let unknown = 0;
  for (const id of ids) {
    if (!knownIds.has(id)) {
      unknown++;
      continue;
    }
    const incomingRaw = file.storage[PROGRESS_KEY_PREFIX + id];
    const incoming = incomingRaw === undefined ? undefined : readEntry(id, incomingRaw);
    const localRaw = safeGet(storage, PROGRESS_KEY_PREFIX + id);
    const local = localRaw === null ? undefined : readEntry(id, localRaw);
    if (incoming && local && !ahead(incoming, local)) {
      keptLocal++;
      continue;
    }
    if (incomingRaw !== undefined) writes.push([PROGRESS_KEY_PREFIX + id, incomingRaw]);
    const answers = file.storage[ANSWERS_KEY_PREFIX + id];
    if (answers !== undefined && (incoming || !local)) writes.push([ANSWERS_KEY_PREFIX + id, answers]);
  }
  const before = writes.map(([key]) => [key, safeGet(storage, key)] as const);
  try {
    for (const [key, value] of writes) storage.setItem(key, value);
  } catch (error) {
    for (const [key, value] of before) {
      try {
        if (value === null) storage.removeItem(key);
        else storage.setItem(key, value);
      } catch {
        // Undoing failed too (storage broke mid-way): only entries the file had further ahead were written.
      }
    }
    const full = error instanceof DOMException && error.name === 'QuotaExceededError';
    return { ok: false, message: `The progress could not be saved in this browser (${full ? 'storage is full' : 'storage is disabled or unreadable'}). Nothing was changed.` };
  }
  const imported = new Set(writes.map(([key]) => ENTRY_KEY.exec(key)![2])).size;
  return { ok: true, imported, keptLocal, unknown };
}
