/**
 * bench:site's Lighthouse rows: medians with the spread of the runs beside them.
 */
import { describe, expect, test } from 'vitest';
// @ts-expect-error plain ES module without types
import { formatLighthouse, summarizeRuns } from '../../../scripts/lighthouse-routes.mjs';

const run = (performance: number, benchmarkIndex: number, tbt: number) => ({ performance, benchmarkIndex, tbt, cls: 0, lcpElement: `<p>${performance}</p>` });

describe('summarizeRuns', () => {
  test('gives the medians, the first run’s LCP element, and the lowest and highest score and benchmark index', () => {
    const row = summarizeRuns([run(82, 1124, 625), run(98, 1559, 85), run(72, 1008, 1075)]);
    expect(row.performance).toBe(82);
    expect(row.tbt).toBe(625);
    expect(row.benchmarkIndex).toBe(1124);
    expect(row.lcpElement).toBe('<p>82</p>');
    expect(row.performanceRange).toEqual([72, 98]);
    expect(row.benchmarkRange).toEqual([1008, 1559]);
  });

  test('leaves out what a run could not measure', () => {
    expect(summarizeRuns([run(90, NaN, 1), run(80, 1200, 2)]).benchmarkRange).toEqual([1200, 1200]);
  });
});

describe('formatLighthouse', () => {
  const row = (runs: ReturnType<typeof run>[]) => ({ route: '#/demo/double-cover', preset: 'mobile', worker: 'active', runs: runs.length, accessibility: 100, 'best-practices': 100, seo: 100, fcp: 1500, lcp: 1800, script: 300, kb: 250, tbtUnattributed: 0, ...summarizeRuns(runs) });

  test('shows the spread of the runs beside the median score and benchmark index', () => {
    const line = formatLighthouse([row([run(82, 1124, 625), run(98, 1559, 85), run(72, 1008, 1075)])]).split('\n')[1];
    expect(line).toMatch(/ 82 +72–98 /);
    expect(line).toMatch(/ 1124 +1008–1559$/);
  });

  test('shows no spread for a single run', () => {
    const line = formatLighthouse([row([run(91, 1400, 200)])]).split('\n')[1];
    expect(line).not.toContain('–');
  });
});
