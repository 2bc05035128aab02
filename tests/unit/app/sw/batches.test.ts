import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { formatBytes, planBatches } from '../../../../src/app/sw/batches';

const files = (...sizes: number[]) => sizes.map((bytes, i) => ({ url: `f${i}`, bytes }));

describe('planBatches', () => {
  it('cuts at the file limit and the byte limit, in order', () => {
    const plan = planBatches(files(10, 10, 10, 10, 10), { files: 2, bytes: 1000 });
    expect(plan.map((b) => b.map((e) => e.url))).toEqual([['f0', 'f1'], ['f2', 'f3'], ['f4']]);
    const bySize = planBatches(files(400, 400, 400, 100), { files: 10, bytes: 1000 });
    expect(bySize.map((b) => b.map((e) => e.url))).toEqual([['f0', 'f1'], ['f2', 'f3']]);
  });

  it('puts a file larger than the byte limit alone, and plans nothing for nothing', () => {
    expect(planBatches(files(10, 5000, 10), { files: 10, bytes: 1000 }).map((b) => b.length)).toEqual([1, 1, 1]);
    expect(planBatches([])).toEqual([]);
  });

  it('keeps every file once and every batch within its limits', () => {
    fc.assert(
      fc.property(fc.array(fc.integer({ min: 0, max: 5000 })), fc.integer({ min: 1, max: 8 }), fc.integer({ min: 1, max: 4000 }), (sizes, maxFiles, maxBytes) => {
        const plan = planBatches(files(...sizes), { files: maxFiles, bytes: maxBytes });
        expect(plan.flat().map((e) => e.url)).toEqual(files(...sizes).map((e) => e.url));
        for (const batch of plan) {
          expect(batch.length).toBeGreaterThan(0);
          expect(batch.length).toBeLessThanOrEqual(maxFiles);
          if (batch.length > 1) expect(batch.reduce((s, e) => s + e.bytes, 0)).toBeLessThanOrEqual(maxBytes);
        }
      }),
    );
  });
});

describe('formatBytes', () => {
  it('gives MB with one decimal and KB whole', () => {
    expect(formatBytes(1_154_321)).toBe('1.2 MB');
    expect(formatBytes(240_400)).toBe('240 KB');
    expect(formatBytes(12)).toBe('1 KB');
  });
});
