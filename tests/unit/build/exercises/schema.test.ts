import { readdirSync } from 'node:fs';
import { join } from 'node:path';
import { describe, expect, test } from 'vitest';
import { discoverExercises, REPO_ROOT } from '../../../../build/exercises/discover';
import { formatPath, validateFrontMatter } from '../../../../build/exercises/schema';

const BROKEN = join(REPO_ROOT, 'tests/fixtures/exercises/broken');
const F = 'tests/fixtures/exercises/broken';

/** Each broken fixture and the exact messages it must produce (one line per problem). */
const EXPECTED: Record<string, string[]> = {
  'bad-equivalence': [`${F}/bad-equivalence.md: answer.equivalence must be "exact" or "rotation", got "rot"`],
  'unknown-kind': [`${F}/unknown-kind.md: answer.kind must be one of "quaternion", "vector", "number", "choice", "explain", "orientation", "matrix", "euler" or "axis-angle", got "quat"`],
  'typo-field': [`${F}/typo-field.md: answer.tolerence is not a known field (did you mean "tolerance"?)`],
  'no-solution': [`${F}/no-solution.md: the body needs a "## Solution" section: the worked solution shown once the answer is right`],
  'no-front-matter': [`${F}/no-front-matter.md: the file must start with a front matter block: a line "---", the YAML fields, and another "---"`],
  'colon-in-text': [
    `${F}/colon-in-text.md: line 9: the front matter is not valid YAML: Nested mappings are not allowed in compact mappings (text that contains ": " must be put in quotes, or written on the next lines after "feedback: |")`,
  ],
  'bad-expected': [`${F}/bad-expected.md: answer.expected "(1 + j" cannot be read: the bracket "(" at character 1 is never closed`],
  'id-mismatch': [`${F}/id-mismatch.md: id is "left-90" but the file is named "id-mismatch.md": they must be the same (the id is the file name)`],
  'missing-title': [
    `${F}/missing-title.md: title is required`,
    `${F}/missing-title.md: slide must be a slide of the deck (40–74), got 99`,
    `${F}/missing-title.md: difficulty is required`,
  ],
  'two-correct-choices': [
    `${F}/two-correct-choices.md: answer.choices: a single choice needs exactly one "correct: true" (found 2); for several right choices write "multiple: true"`,
  ],
  'unknown-placeholder': [
    `${F}/unknown-placeholder.md: the prompt: in {{phi}}: unknown parameter "phi" (the parameters are theta; for LaTeX braces write "{ {" instead of "{{") (seed 1, theta = 60)`,
  ],
  'flow-list-placeholder': [
    `${F}/flow-list-placeholder.md: line 9: a value that starts with "{{" must be put in quotes, like "{{theta}}" (in YAML an opening brace starts a mapping)`,
  ],
  'bad-math': [
    `${F}/bad-math.md: the prompt: cannot render formula $\\frac{1}{2$: KaTeX parse error: Unexpected end of input in a macro argument, expected '}' at end of input: \\frac{1}{2`,
  ],
  'unclosed-dollar': [
    `${F}/unclosed-dollar.md: line 10: a formula opened with "$" is never closed: add the closing "$" (or write \\$ for a dollar sign)`,
  ],
  'unknown-choice-id': [`${F}/unknown-choice-id.md: correct[0]: "lerp" is not a choice id (the choices are slerp, nlerp)`],
  'no-wrong-answers': [`${F}/no-wrong-answers.md: wrong: list at least one wrong answer (the self-test grades it and expects "not correct" with its feedback)`],
  'duplicate-part-id': [`${F}/duplicate-part-id.md: parts[1].id "a" is used by another part`],
  'label-with-math': [
    `${F}/label-with-math.md: parts[0].label is plain text (it also names the answer field for screen readers): write formulas with Unicode (α/2, q₀, √2) or put them in the prompt`,
  ],
  Left_Turn: [
    `${F}/Left_Turn.md: the file name "Left_Turn.md" is not a valid id: rename the file with lower-case letters, digits and dashes (like left-90.md); the id is used in the address #/exercise/<id>`,
  ],
  'variants-without-params': [`${F}/variants-without-params.md: variants is 5 but the exercise has no params: without parameters every variant would be the same`],
};

describe('broken exercise files are rejected with messages that name the file, the field and what was expected', () => {
  const found = discoverExercises([BROKEN]);

  test('every fixture in tests/fixtures/exercises/broken has its expected messages listed here', () => {
    const files = readdirSync(BROKEN).filter((f) => f.endsWith('.md')).map((f) => f.replace(/\.md$/, ''));
    expect(files.sort()).toEqual(Object.keys(EXPECTED).sort());
  });

  for (const [id, messages] of Object.entries(EXPECTED)) {
    test(`${id}.md`, () => {
      const entry = found.find((e) => e.id === id)!;
      expect(entry.parsed).toBeUndefined();
      expect(entry.error?.split('\n')).toEqual(messages);
    });
  }
});

describe('the front matter schema', () => {
  const minimal = { title: 'T', difficulty: 'easy', answer: { kind: 'quaternion', expected: 'j' } };

  test('accepts a minimal exercise and reads YAML numbers as answers', () => {
    const r = validateFrontMatter({ ...minimal, answer: { kind: 'number', expected: -1 } });
    expect(r.ok && r.value.answer?.kind === 'number' && r.value.answer.expected).toBe('-1');
  });

  test('needs exactly one of answer and parts', () => {
    const { answer: _answer, ...none } = minimal;
    expect(validateFrontMatter(none)).toEqual({ ok: false, messages: ['needs exactly one of "answer:" (one part) or "parts:" (a list of parts)'] });
  });

  test('a misconception needs exactly one of equals and pattern, and a valid pattern', () => {
    const r = validateFrontMatter({
      ...minimal,
      answer: { ...minimal.answer, misconceptions: [{ feedback: 'x' }, { pattern: '(', feedback: 'y' }] },
    });
    expect(r).toEqual({
      ok: false,
      messages: [
        'answer.misconceptions[0] needs exactly one of "equals:" (an answer) or "pattern:" (a regular expression)',
        'answer.misconceptions[1].pattern is not a valid regular expression: "("',
      ],
    });
  });

  test('parameters may not take names of the answer language, and need a list or a range', () => {
    const r = validateFrontMatter({ ...minimal, params: { j: [1], theta: 'x', n: { min: 5, max: 1 } } });
    expect(r.ok ? [] : r.messages).toEqual([
      'params.j is not allowed: "j" already means something in the answer language, pick another name',
      'params.theta must be a list of numbers ([30, 45, 60]) or a range ({ min: 10, max: 80, step: 10 }), got "x"',
      'params.n max must not be less than min',
    ]);
  });

  test('an unknown demo is named with the list of demos', () => {
    const r = validateFrontMatter({ ...minimal, demo: 'teapot?x=1' });
    expect(r.ok ? '' : r.messages[0]).toMatch(/^demo must name a demo \(one of "complex-plane", .*\), got "teapot"$/);
  });

  test('a wrong-answer entry with a misspelt field is reported at that field', () => {
    const r = validateFrontMatter({ ...minimal, wrong: [{ answer: 'k', feedbak: 'x' }] });
    expect(r.ok ? [] : r.messages).toEqual(['wrong[0].feedbak is not a known field (did you mean "feedback"?)']);
  });

  test('paths are written as in the file', () => {
    expect(formatPath(['parts', 1, 'choices', 0, 'label'])).toBe('parts[1].choices[0].label');
    expect(formatPath(['answer', 'equivalence'])).toBe('answer.equivalence');
  });
});
