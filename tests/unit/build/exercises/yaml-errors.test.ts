// Malformed exercise files as instructors write them by accident (tests/fixtures/exercises/yaml/): each
// must give ONE message, at the line of the file that holds the mistake (counting the `---` line before
// the front matter), in words that name the cause: "indentation", "no colon", "never closed", "quotes".
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { describe, expect, test } from 'vitest';
import { ExerciseFormatError, parseExerciseSource } from '../../../../build/exercises/compile';
import { REPO_ROOT } from '../../../../build/exercises/discover';

const DIR = 'tests/fixtures/exercises/yaml';

/** The messages for one fixture, without the file name in front. */
function messages(name: string): string[] {
  const file = `${DIR}/${name}.md`;
  try {
    parseExerciseSource(readFileSync(join(REPO_ROOT, file), 'utf8'), file, name);
  } catch (error) {
    if (!(error instanceof ExerciseFormatError)) throw error;
    for (const m of error.message.split('\n')) expect(m.startsWith(`${file}: `)).toBe(true);
    return [...error.messages];
  }
  throw new Error(`${file} was accepted`);
}

/** The file's own line number of the first line that matches `pattern`, found by searching the file. */
function lineOf(name: string, pattern: RegExp): number {
  const lines = readFileSync(join(REPO_ROOT, `${DIR}/${name}.md`), 'utf8').split('\n');
  const i = lines.findIndex((l) => pattern.test(l));
  expect(i).toBeGreaterThanOrEqual(0);
  return i + 1;
}

describe('YAML mistakes are reported once, at their own line, with their cause', () => {
  test('"expected:" indented one space more than its siblings (line 10)', () => {
    expect(lineOf('expected-indented-more', /^ {3}expected:/)).toBe(10);
    const m = messages('expected-indented-more');
    expect(m).toHaveLength(1);
    expect(m[0]).toMatch(/^line 10: /);
    expect(m[0]).toContain('indentation');
    expect(m[0]).toContain('"expected:" is indented by 3 spaces');
    expect(m[0]).toContain('"equivalence:" on line 9 has 2 spaces');
    expect(m[0]).not.toMatch(/quote/i);
  });

  test('"expected:" indented one space less than its siblings (line 10)', () => {
    expect(lineOf('expected-indented-less', /^ expected:/)).toBe(10);
    const m = messages('expected-indented-less');
    expect(m).toHaveLength(1);
    expect(m[0]).toMatch(/^line 10: wrong indentation: "expected:" is indented by 1 space, which lines up with no field above it/);
    expect(m[0]).not.toMatch(/quote/i);
  });

  test('a block indented by four spaces, then a sibling by two', () => {
    const m = messages('two-and-four-spaces');
    expect(m).toEqual([
      `line ${lineOf('two-and-four-spaces', /^ {2}misconceptions:/)}: wrong indentation: "misconceptions:" is indented by 2 spaces, which lines up with no field above it ` +
        '("expected:" on line 7 has 4 spaces, "answer:" on line 5 has 0 spaces): fields of one block must start in the same column',
    ]);
  });

  test('tabs as indentation: one message at the first tab, naming the others', () => {
    const m = messages('tab-indent');
    expect(m).toHaveLength(1);
    expect(m[0]).toMatch(/^line 6: wrong indentation: .*tab.*spaces/);
    expect(m[0]).toContain('also on line 7');
  });

  test('a field without its colon, at the top level and inside a block', () => {
    expect(messages('missing-colon')).toEqual(['line 4: "difficulty easy" has no colon after the field name: write "difficulty: easy"']);
    expect(messages('missing-colon-nested')).toEqual([
      'line 7: "expected (sqrt(2)/2)(j + 1)" has no colon after the field name: write "expected: (sqrt(2)/2)(j + 1)"',
    ]);
  });

  test('an unclosed quote is reported where it opens, not at the end of the front matter', () => {
    expect(messages('unclosed-quote')).toEqual([
      'line 2: the quote " opened here is never closed: end the text with " on the same line (or leave the quotes out)',
    ]);
    const line = lineOf('unclosed-quote-feedback', /feedback: '/);
    expect(messages('unclosed-quote-feedback')).toEqual([
      `line ${line}: the quote ' opened here is never closed: end the text with ' on the same line (or leave the quotes out)`,
    ]);
  });

  test('lines inside a quoted value or a block are not taken for fields: the real mistake is found', () => {
    const m = messages('colon-after-quoted-lines');
    expect(m).toHaveLength(1);
    expect(m[0]).toMatch(new RegExp(`^line ${lineOf('colon-after-quoted-lines', /Careful: that/)}: the front matter is not valid YAML: .*must be put in quotes`));
  });

  test('a colon inside unquoted text still gets the hint about quoting', () => {
    const file = 'tests/fixtures/exercises/broken/colon-in-text.md';
    expect(() => parseExerciseSource(readFileSync(join(REPO_ROOT, file), 'utf8'), file, 'colon-in-text')).toThrow(
      /line 9: the front matter is not valid YAML: .*must be put in quotes/,
    );
  });
});

describe('an unquoted YAML list where one answer is expected says to quote it', () => {
  test('wrong: - answer: [1, 2, 3] for a vector part (and no second message that wrong: is empty)', () => {
    expect(messages('unquoted-list-answer')).toEqual([
      'wrong[0].answer: a vector answer is one piece of text, not a YAML list: put it in quotes, and write a vector in round brackets: "(1, 2, 3)" (YAML reads [ … ] without quotes as a list)',
    ]);
  });

  test('wrong: - [1, 2, 3]', () => {
    const m = messages('unquoted-list-wrong-bare');
    expect(m).toHaveLength(1);
    expect(m[0]).toMatch(/^wrong\[0\]: .*not a YAML list: put it in quotes/);
    expect(m[0]).not.toContain('is required');
  });

  test('expected: [-1, 2, -3]', () => {
    expect(messages('unquoted-list-correct')).toEqual([
      'answer.expected is one piece of text in the answer language, not a YAML list: put it in quotes, and write a vector in round brackets: "(-1, 2, -3)" (YAML reads [ … ] without quotes as a list)',
    ]);
  });
});
