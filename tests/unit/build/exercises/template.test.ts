import { describe, expect, test } from 'vitest';
import { parseExerciseSource } from '../../../../build/exercises/compile';
import { KINDS } from '../../../../build/exercises/schema';
import { selfTest } from '../../../../build/exercises/self-test';
import { exerciseTemplate, titleFromId } from '../../../../build/exercises/template';

describe('the new-exercise template', () => {
  for (const kind of KINDS) {
    test(`for ${kind} answers parses and passes its own self-test`, async () => {
      const parsed = parseExerciseSource(exerciseTemplate('my-new-one', kind), 'exercises/my-new-one.md', 'my-new-one');
      expect(parsed.exercise.variants[0].parts[0].kind).toBe(kind);
      const result = await selfTest({ id: 'my-new-one', path: '/nowhere', file: 'exercises/my-new-one.md', parsed });
      expect(result.failures).toEqual([]);
    });
  }

  test('is commented for a reader who has not seen the format', () => {
    const text = exerciseTemplate('x', 'quaternion');
    expect(text).toContain('Every field is explained in exercises/README.md');
    expect(text).toContain('#/exercise/x');
  });

  test('titles come from the id', () => {
    expect(titleFromId('left-60-turn')).toBe('Left 60 turn');
  });
});
