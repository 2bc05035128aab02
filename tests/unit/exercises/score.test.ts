/** Partial credit: the weighted score of a check, kept as the best score in progress and shown in the list. */
import { describe, expect, test } from 'vitest';
import { ProgressStore } from '../../../src/exercises/progress';
import { exerciseScore, formatScore } from '../../../src/exercises/score';
import type { Verdict } from '../../../src/exercises/types';
import { FakeStorage } from './fake-storage';
import { numberPart, vectorPart } from './grading/helpers';

const right: Verdict = { status: 'correct', feedback: [] };
const wrong: Verdict = { status: 'incorrect', feedback: [] };

describe('exercise score', () => {
  test('is the weighted share of right parts (weight 1 by default)', () => {
    const a = numberPart('1', { id: 'a', weight: 3 });
    const b = vectorPart('(x, y, z)', { id: 'b' });
    expect(exerciseScore([{ part: a, verdict: right }, { part: b, verdict: wrong }])).toBe(0.75);
    expect(exerciseScore([{ part: a, verdict: wrong }, { part: b, verdict: right }])).toBe(0.25);
    expect(formatScore(2 / 3)).toBe('67 %');
  });

  test('explanations do not count; nothing graded has no score', () => {
    const explain = { id: 'e', kind: 'explain' as const, misconceptions: [], modelHtml: '' };
    expect(exerciseScore([{ part: explain, verdict: { status: 'self-assessed' } }])).toBeUndefined();
    expect(exerciseScore([{ part: explain, verdict: { status: 'self-assessed' } }, { part: numberPart('1'), verdict: right }])).toBe(1);
  });
});

describe('best score in progress', () => {
  test('keeps the best partial score across attempts and reloads; solving drops it', () => {
    const storage = new FakeStorage();
    const s = new ProgressStore(() => storage);
    s.recordAttempt('x', false, 1, 0.5);
    s.recordAttempt('x', false, 2, 0.25);
    expect(new ProgressStore(() => storage).get('x').progress).toEqual({ attempts: 2, solved: false, updatedAt: 2, best: 0.5 });
    s.recordAttempt('x', true, 3, 1);
    expect(new ProgressStore(() => storage).get('x').progress).toEqual({ attempts: 3, solved: true, updatedAt: 3 });
  });

  test('older data without a score still reads, and a bad score is ignored, not fatal', () => {
    const storage = new FakeStorage();
    storage.setItem('rotations:exercise:old', JSON.stringify({ attempts: 4, solved: false }));
    storage.setItem('rotations:exercise:odd', JSON.stringify({ attempts: 1, solved: false, best: 'lots' }));
    const s = new ProgressStore(() => storage);
    expect(s.get('old')).toEqual({ progress: { attempts: 4, solved: false }, saved: true });
    expect(s.get('odd')).toEqual({ progress: { attempts: 1, solved: false }, saved: true });
  });
});
