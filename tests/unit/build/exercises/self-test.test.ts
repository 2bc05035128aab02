import { join } from 'node:path';
import { describe, expect, test } from 'vitest';
import { discoverExercises, REPO_ROOT } from '../../../../build/exercises/discover';
import { selfTest } from '../../../../build/exercises/self-test';

describe('a wrong expected answer', () => {
  test('is reported once, first, with the first example, before the per-answer lines', async () => {
    const [entry] = discoverExercises([join(REPO_ROOT, 'tests/fixtures/exercises/wrong-expected')]);
    const { failures } = await selfTest(entry);
    expect(failures[0]).toMatch(/^answer: expected grades its own correct answers wrong: correct\[0\] "\(1 \+ j\)\/sqrt\(2\)" grades not correct/);
    expect(failures.filter((f) => f.includes('expected grades its own correct answers wrong'))).toHaveLength(1);
    expect(failures.slice(1, 3)).toEqual([expect.stringMatching(/^correct\[0\] "\(1 \+ j\)\/sqrt\(2\)" grades not correct/), expect.stringMatching(/^correct\[1\] "\(j \+ 1\)\/sqrt\(2\)" grades not correct/)]);
  });
});
