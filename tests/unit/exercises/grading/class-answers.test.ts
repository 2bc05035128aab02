/**
 * The class's answers (class-answers.data.ts) graded through the shipped exercise files and their
 * custom graders, as the widget grades them. Each must get the fair verdict: `correct`, `wrong`
 * (an attempt), `close` (no attempt, asks for more digits) or `ask` (no attempt, asks for another form).
 */
import { describe, expect, test } from 'vitest';
import { discoverExercises, exerciseDirs } from '../../../../build/exercises/discover';
import { gradeAnswer } from '../../../../src/exercises/custom-grader';
import { loadGrader } from '../../../../build/exercises/self-test';
import { answerFromString, gradeUnsafe } from '../../../../src/exercises/grading';
import type { CustomGrader, Verdict } from '../../../../src/exercises/types';
import { CLASS_ANSWERS, type FairVerdict } from './class-answers.data';

const shipped = discoverExercises(exerciseDirs({}));

/** The verdict as a fair grader's category. */
function category(v: Verdict): FairVerdict | 'self-assessed' {
  if (v.status === 'correct') return 'correct';
  if (v.status === 'incorrect') return 'wrong';
  if (v.status === 'unreadable') return /^close\b/i.test(v.lead ?? v.message) ? 'close' : 'ask';
  return 'self-assessed';
}

describe('a class of students, graded fairly', () => {
  for (const [id, answers] of Object.entries(CLASS_ANSWERS)) {
    describe(id, () => {
      const entry = shipped.find((e) => e.id === id)!;
      let grader: CustomGrader | undefined;
      test('exists', async () => {
        expect(entry?.parsed).toBeDefined();
        if (entry.graderPath) grader = await loadGrader(entry.graderPath);
      });
      test.each(answers.map((a) => [a.input, a.verdict] as const))('%s → %s', (input, verdict) => {
        const variant = entry.parsed!.exercise.variants[0];
        const part = variant.parts[0];
        const ctx = { params: variant.params, seed: variant.seed };
        const v = gradeAnswer(part, answerFromString(part, input), ctx, grader, gradeUnsafe);
        expect(category(v), JSON.stringify(v)).toBe(verdict);
      });
    });
  }
});
