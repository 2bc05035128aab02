/**
 * The messages between the page and the service worker (postMessage with a reply port). Types only,
 * shared by src/app/offline*.ts and the worker, so both sides name the same fields.
 */
import type { CourseEntry } from './manifest';

/** Asks which course files the worker's caches still lack. */
export interface CourseStatusRequest {
  type: 'COURSE_STATUS';
}

/** The reply to COURSE_STATUS. */
export interface CourseStatus {
  version: string;
  totalFiles: number;
  /** The whole course's download size (gzipped where the host gzips it). */
  totalBytes: number;
  missing: CourseEntry[];
}

/** Asks the worker to fetch and cache these URLs (absolute, or relative to its scope). */
export interface CacheFilesRequest {
  type: 'CACHE_FILES';
  urls: string[];
}

/** The reply to CACHE_FILES: how many are cached now, and which could not be fetched. */
export interface CacheFilesResult {
  cached: number;
  failed: string[];
}

/** Lets a waiting worker take over (workbox-window's messageSkipWaiting sends it). */
export interface SkipWaitingRequest {
  type: 'SKIP_WAITING';
}

export type WorkerRequest = CourseStatusRequest | CacheFilesRequest | SkipWaitingRequest;
