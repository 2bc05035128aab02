// How much of a Lighthouse run's Total Blocking Time came from long tasks that Lighthouse could not
// attribute to any script ("Unattributable"), for `npm run bench:site`.
//
// Why: in headless Chromium with SwiftShader, the largest of those is the browser's own: about 1 s after
// the navigation the tab's first (about:blank) widget is shut down, and that task waits on the main
// thread for the GPU process to finish the frame it is drawing (SwiftShader, with a full-frame read-back:
// 100–600 ms a frame). No page code runs in it, yet Lighthouse counts it 4× like any task. Shown beside
// the TBT, it tells the page's own blocking from the browser's in each row.

/** Blocking time starts above this task length (Lighthouse's own threshold, in ms). */
export const BLOCKING_THRESHOLD_MS = 50;

/**
 * The blocking time of the long tasks `items` (the `long-tasks` audit's: `url`, `startTime`, `duration`,
 * in ms) whose `url` is "Unattributable", counting as TBT does only what lies after `fcpMs`.
 */
export function unattributedBlockingMs(items, fcpMs) {
  let total = 0;
  for (const item of items ?? []) {
    if (item.url !== 'Unattributable') continue;
    const end = item.startTime + item.duration;
    const counted = end - Math.max(item.startTime, fcpMs);
    if (counted > BLOCKING_THRESHOLD_MS) total += counted - BLOCKING_THRESHOLD_MS;
  }
  return total;
}
