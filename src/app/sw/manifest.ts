/**
 * What the build tells the service worker (build/offline-precache.ts writes it into sw.js), and the
 * names of the worker's caches. Plain data and string functions: the worker, the page and the build
 * share them, so none of DOM, WebWorker or Node is used here.
 */

/** One file of the precache list, as workbox-build writes it (revision null for a hashed name). */
export interface ShellEntry {
  url: string;
  revision: string | null;
}

/** One file of the whole course, with what it costs to download (gzipped where the host gzips it). */
export interface CourseEntry {
  url: string;
  bytes: number;
}

/** The build's lists, as sw.js's first line assigns them to `self.__ROTATIONS_OFFLINE`. */
export interface OfflineManifest {
  /** Changes with every build that changes a file: names this build's course cache. */
  version: string;
  /** Precached at install: what the first paint needs (workbox-precaching). */
  shell: ShellEntry[];
  /** Every file a student may need offline, the shell's included; fetched by use or on request. */
  course: CourseEntry[];
}

/** The prefix of every cache this site makes (workbox's and ours). */
export const CACHE_PREFIX = 'rotations';

/**
 * The cache of one build's course files, for the worker at `scope`. The scope makes two deployments
 * on one origin (two SCORM packages in one Moodle) keep separate copies; the version lets an old
 * worker keep serving its open tabs from its own files while a new one waits.
 */
export function courseCacheName(scope: string, version: string): string {
  return `${CACHE_PREFIX}-course-${version}-${scope}`;
}

/** The scope and version a course cache name was made for, or undefined for any other name. */
export function parseCourseCacheName(name: string): { scope: string; version: string } | undefined {
  const match = /^rotations-course-([0-9a-z]+)-(.+)$/.exec(name);
  return match ? { version: match[1], scope: match[2] } : undefined;
}

/**
 * The course caches that the worker of `scope` at `version` may delete: its own scope's, of other
 * versions. The scope is compared whole, never as a prefix or substring: the worker at `/` must not
 * delete the one at `/a/`'s (workbox's cleanupOutdatedCaches matches the scope as a substring).
 */
export function outdatedCourseCaches(names: readonly string[], scope: string, version: string): string[] {
  return names.filter((name) => {
    const parsed = parseCourseCacheName(name);
    return parsed !== undefined && parsed.scope === scope && parsed.version !== version;
  });
}

/**
 * Which of this scope's course caches of other builds to delete now. All of them once at most one tab
 * of the site is open and this build's course is complete; until then the newest other one stays (a
 * tab still running it finds its files there, and this build copies the files that did not change
 * instead of downloading them again), so at most two builds are kept. `names` is in creation order,
 * as `caches.keys()` gives it.
 */
export function courseCachesToDelete(names: readonly string[], scope: string, version: string, now: { tabs: number; complete: boolean }): string[] {
  const outdated = outdatedCourseCaches(names, scope, version);
  return now.tabs <= 1 && now.complete ? outdated : outdated.slice(0, -1);
}

/** A cache of the hand-written worker before Workbox (`rotations-<12 hex>`, one per origin). */
export function isLegacyCacheName(name: string): boolean {
  return /^rotations-[0-9a-f]{12}$/.test(name);
}

/** Where the build writes hashed files (Vite's assets folder): their content never changes under a name. */
export const HASHED_FOLDER = 'assets/';

/** True when `href` names a hashed file of the site at `scope`. */
export function isHashedAsset(href: string, scope: string): boolean {
  return href.startsWith(scope + HASHED_FOLDER);
}
