import type { AxisAnglePart, ChoicePart, EulerPart, EulerSequenceName, GradeContext, MatrixPart, NumberPart, OrientationPart, QuaternionPart, VectorPart, Verdict } from '../../../../src/exercises/types';

export const CTX: GradeContext = { params: {}, seed: 1 };

export const quaternionPart = (expected: string, extra: Partial<QuaternionPart> = {}): QuaternionPart => ({
  id: 'answer',
  kind: 'quaternion',
  expected,
  equivalence: 'rotation',
  tolerance: {},
  variables: [],
  unit: true,
  misconceptions: [],
  ...extra,
});

export const vectorPart = (expected: string, extra: Partial<VectorPart> = {}): VectorPart => ({
  id: 'answer',
  kind: 'vector',
  expected,
  tolerance: {},
  variables: ['x', 'y', 'z'],
  misconceptions: [],
  ...extra,
});

export const numberPart = (expected: string, extra: Partial<NumberPart> = {}): NumberPart => ({
  id: 'answer',
  kind: 'number',
  expected,
  tolerance: {},
  misconceptions: [],
  ...extra,
});

export const choicePart = (multiple: boolean): ChoicePart => ({
  id: 'answer',
  kind: 'choice',
  multiple,
  misconceptions: [],
  choices: [
    { id: 'a', labelHtml: 'A', correct: true, feedbackHtml: '<p>A is right</p>' },
    { id: 'b', labelHtml: 'B', correct: false, feedbackHtml: '<p>B forgets the symmetry</p>' },
    { id: 'c', labelHtml: 'C', correct: multiple },
  ],
});

export const orientationPart = (expected: string, toleranceDeg = 5): OrientationPart => ({
  id: 'answer',
  kind: 'orientation',
  expected,
  toleranceDeg,
  misconceptions: [],
});

/** The rule names of a verdict's feedback, in order. */
export function rules(v: Verdict): string[] {
  return v.status === 'correct' || v.status === 'incorrect' ? v.feedback.map((f) => f.rule) : [];
}

export const matrixPart = (expected: string, extra: Partial<MatrixPart> = {}): MatrixPart => ({
  id: 'answer',
  kind: 'matrix',
  expected,
  equivalence: 'rotation',
  tolerance: {},
  misconceptions: [],
  ...extra,
});

export const eulerPart = (sequence: EulerSequenceName, expected: string, extra: Partial<EulerPart> = {}): EulerPart => ({
  id: 'answer',
  kind: 'euler',
  sequence,
  expected,
  unit: 'deg',
  tolerance: {},
  misconceptions: [],
  ...extra,
});

export const axisAnglePart = (expected: string, extra: Partial<AxisAnglePart> = {}): AxisAnglePart => ({
  id: 'answer',
  kind: 'axis-angle',
  expected,
  unit: 'deg',
  unitAxis: false,
  tolerance: {},
  misconceptions: [],
  ...extra,
});
