/**
 * Planning the download of the whole course in small batches, so the page stays responsive and the
 * progress moves in steps a student can see. Pure: the page's offline control runs the plan.
 */
import type { CourseEntry } from './manifest';

/** The most files and bytes one batch asks the worker for (a few files, a few hundred KB). */
export interface BatchLimits {
  files: number;
  bytes: number;
}

export const DEFAULT_BATCH_LIMITS: BatchLimits = { files: 6, bytes: 200_000 };

/**
 * Splits `missing` into batches in their order, each within `limits`; a file larger than the byte
 * limit goes alone in its batch (it cannot be split). Every file is in exactly one batch.
 */
export function planBatches(missing: readonly CourseEntry[], limits: BatchLimits = DEFAULT_BATCH_LIMITS): CourseEntry[][] {
  if (limits.files < 1) throw new Error('a batch holds at least one file');
  const batches: CourseEntry[][] = [];
  let batch: CourseEntry[] = [];
  let bytes = 0;
  for (const entry of missing) {
    if (batch.length > 0 && (batch.length >= limits.files || bytes + entry.bytes > limits.bytes)) {
      batches.push(batch);
      batch = [];
      bytes = 0;
    }
    batch.push(entry);
    bytes += entry.bytes;
  }
  if (batch.length > 0) batches.push(batch);
  return batches;
}

/** Bytes as a student reads them: "1.6 MB", "240 KB" (decimal units, as download sizes are given). */
export function formatBytes(bytes: number): string {
  if (bytes >= 1_000_000) return `${(bytes / 1_000_000).toFixed(1)} MB`;
  return `${Math.max(1, Math.round(bytes / 1000))} KB`;
}
