import { describe, expect, test, vi } from 'vitest';
import { gradeAnswer } from '../../../src/exercises/custom-grader';
import type { CustomGrader, QuaternionPart, Verdict } from '../../../src/exercises/types';

const part: QuaternionPart = {
  kind: 'quaternion',
  id: 'answer',
  misconceptions: [],
  expected: 'j',
  equivalence: 'rotation',
  tolerance: { abs: 1e-6 },
  variables: [],
  unit: true,
};
const ctx = { params: {}, seed: 1 };
const text = (t: string) => ({ kind: 'text' as const, text: t });

describe('grading with an optional custom grader', () => {
  test('without one, the built-in grader decides', () => {
    expect(gradeAnswer(part, text('-j'), ctx).status).toBe('correct');
    expect(gradeAnswer(part, text('k'), ctx).status).toBe('incorrect');
  });

  test('a custom verdict wins; undefined defers to the built-in grader', () => {
    const strict: CustomGrader = (_p, answer) =>
      answer.kind === 'text' && answer.text.startsWith('-') ? { status: 'incorrect', feedback: [{ rule: 'custom', text: 'no minus' }] } : undefined;
    expect(gradeAnswer(part, text('-j'), ctx, strict)).toEqual({ status: 'incorrect', feedback: [{ rule: 'custom', text: 'no minus' }] });
    expect(gradeAnswer(part, text('j'), ctx, strict).status).toBe('correct');
  });

  test('the custom grader receives the built-in one and may refine its verdict', () => {
    const refine: CustomGrader = (p, a, c, builtin) => {
      const v = builtin(p, a, c);
      return v.status === 'correct' ? { status: 'correct', feedback: [...v.feedback, { rule: 'custom', text: 'well done' }] } : v;
    };
    const v = gradeAnswer(part, text('j'), ctx, refine) as Extract<Verdict, { status: 'correct' }>;
    expect(v.feedback.map((f) => f.rule)).toContain('custom');
  });

  test('a custom grader that throws is logged and the built-in verdict is used', () => {
    const error = vi.spyOn(console, 'error').mockImplementation(() => {});
    const broken: CustomGrader = () => {
      throw new Error('bug');
    };
    expect(gradeAnswer(part, text('j'), ctx, broken).status).toBe('correct');
    expect(error).toHaveBeenCalledWith('custom grader failed; using the built-in grader', expect.any(Error));
    error.mockRestore();
  });
});
