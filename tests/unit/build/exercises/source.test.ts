import { describe, expect, test } from 'vitest';
import { SourceLayoutError, splitSource } from '../../../../build/exercises/source';

describe('splitting an exercise file', () => {
  test('front matter, prompt, hints in order, solution', () => {
    const parts = splitSource('---\ntitle: T\n---\nThe question.\n\n## Hint\nOne.\n\n## Hint 2\nTwo.\n\n## Solution\nThe answer.\n');
    expect(parts).toMatchObject({ frontMatter: 'title: T', frontMatterLine: 2, prompt: 'The question.', hints: ['One.', 'Two.'], solution: 'The answer.' });
  });

  test('headings inside code fences belong to the text', () => {
    const parts = splitSource('---\n---\nQ\n```\n## Solution\n```\n## Solution\nS');
    expect(parts.prompt).toBe('Q\n```\n## Solution\n```');
    expect(parts.solution).toBe('S');
  });

  test('Windows line endings and a byte-order mark are fine', () => {
    expect(splitSource('\uFEFF---\r\ntitle: T\r\n---\r\nQ\r\n## Solution\r\nS').solution).toBe('S');
  });

  test('layout problems say what to do', () => {
    expect(() => splitSource('title: T')).toThrow(SourceLayoutError);
    expect(() => splitSource('---\ntitle: T\n')).toThrow('the front matter block is not closed: add a line "---" after the YAML fields');
    expect(() => splitSource('---\n---\nQ\n## Solution\nA\n## Hint\nH')).toThrow('a "## Hint" section comes after "## Solution": put the hints before the solution');
    expect(() => splitSource('---\n---\nQ\n## Solution\nA\n## Solution\nB')).toThrow('the body has two "## Solution" sections');
  });
});
