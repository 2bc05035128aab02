import type { Exercise } from '../../../../src/exercises/types';

/** A small exercise in the shape the format's plugin produces, for widget tests without a build. */
export const LEFT_90: Exercise = {
  id: 'left-90-fixture',
  title: 'A quarter turn to the left',
  slide: 59,
  tags: ['quaternions'],
  difficulty: 'easy',
  minutes: 4,
  file: 'tests/fixture.md',
  variants: [
    {
      seed: 1,
      params: {},
      promptHtml: '<p>Which quaternion encodes a turn of 90° <strong>to the left</strong>?</p>',
      hintsHtml: ['<p>First hint.</p>', '<p>Second hint.</p>'],
      solutionHtml: '<p>The solution: (1 + j)/√2.</p>',
      verifyDemo: '#/demo/rotate-point?q=1',
      parts: [
        {
          id: 'answer',
          kind: 'quaternion',
          expected: 'sqrt(2)/2 (1 + j)',
          equivalence: 'rotation',
          tolerance: {},
          variables: [],
          unit: true,
          misconceptions: [{ equals: 'sqrt(2)/2 (1 + k)', feedbackHtml: '<p>That is about <em>Z</em>.</p>' }],
        },
      ],
    },
  ],
};

export const TWO_PARTS: Exercise = {
  ...LEFT_90,
  id: 'two-parts-fixture',
  title: 'Two parts',
  variants: [
    {
      seed: 3,
      params: { theta: 60 },
      promptHtml: '<p>Prompt.</p><p class="exercise-convention">Convention from the file.</p>',
      hintsHtml: [],
      solutionHtml: '<p>Solution.</p>',
      parts: [
        {
          id: 'which',
          label: '(a)',
          kind: 'choice',
          multiple: false,
          misconceptions: [],
          choices: [
            { id: 'nlerp', labelHtml: 'NLERP is enough', correct: true, feedbackHtml: '<p>Symmetry.</p>' },
            { id: 'slerp', labelHtml: 'SLERP is needed', correct: false, feedbackHtml: '<p>Not at the midpoint.</p>' },
          ],
        },
        { id: 'why', label: '(b)', kind: 'explain', modelHtml: '<p>Model answer text.</p>', misconceptions: [] },
        { id: 'angle', label: '(c)', kind: 'number', expected: 'theta/2', unit: 'deg', tolerance: { abs: 0.01 }, misconceptions: [] },
      ],
    },
  ],
};
