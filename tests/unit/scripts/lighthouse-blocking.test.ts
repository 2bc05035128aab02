/**
 * The share of a Lighthouse run's blocking time in tasks no script of the page ran in.
 */
import { describe, expect, test } from 'vitest';
// @ts-expect-error plain ES module without types
import { unattributedBlockingMs } from '../../../scripts/lighthouse-blocking.mjs';

describe('unattributedBlockingMs', () => {
  test('counts only unattributable tasks, only after first contentful paint, above 50 ms', () => {
    const items = [
      { url: 'Unattributable', startTime: 1304, duration: 1023 }, // from 1428: 899 - 50
      { url: 'http://127.0.0.1/assets/registry.js', startTime: 2806, duration: 293 }, // the page's own
      { url: 'Unattributable', startTime: 2000, duration: 60 }, // 10 above the threshold
      { url: 'Unattributable', startTime: 600, duration: 200 }, // ended before FCP
      { url: 'Unattributable', startTime: 1400, duration: 70 }, // 42 after FCP: not blocking
    ];
    expect(unattributedBlockingMs(items, 1428)).toBe(849 + 10);
  });

  test('is 0 without long tasks', () => {
    expect(unattributedBlockingMs(undefined, 1000)).toBe(0);
    expect(unattributedBlockingMs([], 1000)).toBe(0);
  });
});
