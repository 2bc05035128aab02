// @vitest-environment happy-dom
import { afterEach, describe, expect, test, vi } from 'vitest';
import { Quaternion } from '../../../../src/math';
import { GUIDE_HIDDEN, GUIDE_STORAGE_KEY, createGuide, guideHidden, isQuarterTurnAboutY } from '../../../../src/demos/playground/guide';

const noop = { focusAxisAngle: () => {}, showEngines: () => {} };

describe('the playground guide', () => {
  afterEach(() => {
    localStorage.clear();
    vi.restoreAllMocks();
  });

  test('90° about Y, either sign, ticks steps 1 and 2; other turns do not', () => {
    const q = Quaternion.fromAxisAngle({ x: 0, y: 1, z: 0 }, Math.PI / 2);
    expect(isQuarterTurnAboutY(q)).toBe(true);
    expect(isQuarterTurnAboutY(q.neg())).toBe(true);
    expect(isQuarterTurnAboutY(Quaternion.fromAxisAngle({ x: 1, y: 0, z: 0 }, Math.PI / 2))).toBe(false);
    const guide = createGuide({ show: true, ...noop });
    const steps = () => [...guide.element.querySelectorAll('li')];
    expect(steps()[0]!.getAttribute('aria-current')).toBe('step');
    guide.update(Quaternion.identity());
    expect(steps()[0]!.classList.contains('is-done')).toBe(false);
    guide.update(q);
    expect(steps().map((li) => li.classList.contains('is-done'))).toEqual([true, true, false]);
    expect(steps()[2]!.getAttribute('aria-current')).toBe('step');
  });

  test('hiding is remembered; only the exact stored value hides it', () => {
    const guide = createGuide({ show: true, ...noop });
    expect(guide.element.hidden).toBe(false);
    guide.element.querySelector<HTMLButtonElement>('.pg-guide-hide')!.click();
    expect(guide.element.hidden).toBe(true);
    expect(localStorage.getItem(GUIDE_STORAGE_KEY)).toBe(GUIDE_HIDDEN);
    expect(createGuide({ show: true, ...noop }).element.hidden).toBe(true);
    localStorage.setItem(GUIDE_STORAGE_KEY, '{"broken');
    expect(createGuide({ show: true, ...noop }).element.hidden).toBe(false);
    expect(createGuide({ show: false, ...noop }).element.hidden).toBe(true);
  });

  test('a storage that throws shows the guide, and hiding it still works for the visit', () => {
    const throwing = { getItem: () => { throw new Error('denied'); } } as unknown as Storage;
    expect(guideHidden(throwing)).toBe(false);
    vi.spyOn(Storage.prototype, 'getItem').mockImplementation(() => { throw new Error('denied'); });
    vi.spyOn(Storage.prototype, 'setItem').mockImplementation(() => { throw new Error('denied'); });
    const guide = createGuide({ show: true, ...noop });
    expect(guide.element.hidden).toBe(false);
    guide.element.querySelector<HTMLButtonElement>('.pg-guide-hide')!.click();
    expect(guide.element.hidden).toBe(true);
  });
});
