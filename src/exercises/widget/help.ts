/**
 * The help line under each answer field, per kind of answer, as plain data (no DOM): the words and
 * the example forms they name. Every example is a form the grader reads (a unit test types each
 * one), and check-exercises refuses an example whose value is the answer of a part of the same
 * exercise. The convention line (Y up, left is positive) is only shown where an answer is a rotation,
 * a point or an orientation; plain algebra (complex numbers, the product table) does not need it.
 */
import { evaluate, parse } from '../../notation/index.ts';
import type { AnswerPart, Params } from '../types.ts';

/** The help of one part: what to type, with example forms. */
export interface PartHelp {
  readonly text: string;
  /** The example answers named in `text`, each in the answer language. */
  readonly examples: readonly string[];
}

/** The branch of log the answer language uses, stated where log is offered. */
export const LOG_BRANCH =
  'log(q) is the principal logarithm, ln|q| + (v/|v|)·atan2(|v|, w) for q = v + w, with the angle in [0, π]';

const LABELLED = 'x: …, y: …, z: …, w: … (in any order, with or without brackets)';

/** True if the part's expected value is a complex number a + b i (no j or k part), typed as a quaternion. */
export function isComplexPart(part: AnswerPart, params: Params = {}): boolean {
  if (part.kind !== 'quaternion' || part.unit || part.variables.length > 0) return false;
  const parsed = parse(part.expected, { variables: Object.keys(params) });
  if (!parsed.ok) return false;
  const value = evaluate(parsed.node, params);
  // A real and an imaginary part: a lone −i belongs to the quaternion units, not to complex numbers.
  return value.ok && value.value.y === 0 && value.value.z === 0 && value.value.x !== 0 && value.value.w !== 0;
}

/** The help of a text-answer part, or undefined for parts with their own controls. */
export function partHelp(part: AnswerPart, params: Params = {}): PartHelp | undefined {
  switch (part.kind) {
    case 'quaternion': {
      if (isComplexPart(part, params)) {
        return { text: 'A complex number a + b i, e.g. 2 - 0.5 i or (1 - 2 i)/4 (i is the imaginary unit).', examples: ['2 - 0.5 i', '(1 - 2 i)/4'] };
      }
      const vars = part.variables.length ? ` You can use ${part.variables.join(', ')}.` : '';
      if (!part.unit) {
        return {
          text: `A quaternion in quaternion algebra, e.g. 2 - 3 i + k or (1 + i)(1 - k), or its components labelled ${LABELLED}.${vars}`,
          examples: ['2 - 3 i + k', '(1 + i)(1 - k)', 'x: 1, y: 0, z: -2, w: 3'],
        };
      }
      return {
        text: `A unit quaternion in quaternion algebra, e.g. (3 + 4 i)/5, cos(10°) + sin(10°) k or e^(i pi/10), or its components labelled ${LABELLED}, e.g. w: 0.6, x: 0, y: 0, z: 0.8.${vars} ${LOG_BRANCH}.`,
        examples: ['(3 + 4 i)/5', 'cos(10°) + sin(10°) k', 'e^(i pi/10)', 'w: 0.6, x: 0, y: 0, z: 0.8'],
      };
    }
    case 'vector': {
      const restates = (part.forbid ?? []).length > 0;
      const vars = part.variables.length
        ? ` You can use ${part.variables.join(', ')}${restates ? '' : ', and type the product itself, e.g. q*(x i + y j + z k)*conj(q) with your q'}.`
        : '';
      return { text: `A vector (a, b, c) or a i + b j + c k, e.g. (1, -2, 0.5) or 2 i - k.${vars}`, examples: ['(1, -2, 0.5)', '2 i - k'] };
    }
    case 'number':
      return part.unit === 'deg'
        ? { text: 'A number or an expression, in degrees (12.5 or 12.5°).', examples: ['12.5', '12.5°'] }
        : part.unit === 'rad'
          ? { text: 'A number or an expression, in radians (pi/5); type 36° if you mean degrees.', examples: ['pi/5', '36°'] }
          : { text: 'A number or an expression, e.g. 1/3 or sqrt(3)/5.', examples: ['1/3', 'sqrt(3)/5'] };
    default:
      return undefined;
  }
}

/**
 * True if the exercise needs the convention line: some part is a rotation, a point, an angle or an
 * orientation. Exercises of plain algebra only (non-unit quaternions, complex numbers) do not.
 */
export function needsConvention(parts: readonly AnswerPart[]): boolean {
  return parts.some((p) => (p.kind === 'quaternion' ? p.unit || p.variables.length > 0 : p.kind !== 'explain'));
}

