import { afterEach, describe, expect, test, vi } from 'vitest';
import { fitDisplayMath } from '../../../src/lecture/fit-math';

/**
 * A page of display formulas that logs each size read and style write in order, the way a browser
 * pays for them: a read after a write lays the page out again.
 */
function fakePage(widths: readonly { available: number; needed: number; px: number }[]) {
  const log: string[] = [];
  const displays = widths.map(({ available, needed, px }, i) => {
    let fontSize = '12.3%'; // left from an earlier fit: it must be cleared before measuring
    const text = { textContent: 'x', parentElement: { closest: () => null, px } };
    const display = {
      style: {
        get fontSize() {
          return fontSize;
        },
        set fontSize(value: string) {
          log.push(`write ${i}`);
          fontSize = value;
        },
      },
      text,
    };
    const box = {
      get clientWidth() {
        log.push(`read ${i}`);
        return available;
      },
      get scrollWidth() {
        log.push(`read ${i}`);
        return needed;
      },
      querySelector: () => display,
    };
    return { box, display, get fontSize() {
      return fontSize;
    } };
  });
  vi.stubGlobal('NodeFilter', { SHOW_TEXT: 4 });
  vi.stubGlobal('document', {
    createTreeWalker: (root: { text: unknown }) => {
      let done = false;
      return { nextNode: () => (done ? null : ((done = true), root.text)) };
    },
  });
  vi.stubGlobal('getComputedStyle', (el: { px: number }) => ({ fontSize: `${el.px}px` }));
  const root = { querySelectorAll: () => displays.map((d) => d.box) } as unknown as ParentNode;
  return { root, log, displays };
}

afterEach(() => vi.unstubAllGlobals());

describe('fitDisplayMath', () => {
  test('reads every size before it writes any (one layout, not one per formula)', () => {
    const { root, log } = fakePage([
      { available: 300, needed: 400, px: 20 },
      { available: 300, needed: 200, px: 20 },
      { available: 300, needed: 600, px: 20 },
    ]);
    fitDisplayMath(root);
    const reads = log.flatMap((entry, i) => (entry.startsWith('read') ? [i] : []));
    const writes = log.flatMap((entry, i) => (entry.startsWith('write') ? [i] : []));
    // The clearing writes come first, then all reads, then the fitted sizes.
    const clears = writes.filter((i) => i < reads[0]!);
    expect(clears).toHaveLength(3);
    const after = writes.filter((i) => i > reads[0]!);
    expect(Math.min(...after)).toBeGreaterThan(Math.max(...reads));
  });

  test('scales the too-wide formulas only, within the floor for their smallest text', () => {
    const { root, displays } = fakePage([
      { available: 300, needed: 400, px: 20 },
      { available: 300, needed: 200, px: 20 },
      { available: 300, needed: 600, px: 14 },
    ]);
    fitDisplayMath(root);
    expect(displays.map((d) => d.fontSize)).toEqual(['75.0%', '', `${((12 / 14) * 100).toFixed(1)}%`]);
  });
});
