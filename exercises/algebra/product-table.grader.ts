/**
 * Custom grader for product-table.md: the built-in quaternion grader would accept `j*i` typed as
 * the answer to "j · i" (it evaluates to −k, which is right). This grader first insists that the
 * answer is written as one signed unit (±1, ±i, ±j, ±k), then lets the built-in grader decide, so
 * the file's misconceptions and the engine's general rules still give their feedback.
 */
import type { CustomGrader } from '../../src/exercises/types';

const SIGNED_UNIT = /^[+-]?(?:1|1?[ijk])$/;

const grader: CustomGrader = (part, answer, ctx, builtin) => {
  if (answer.kind !== 'text') return undefined;
  const compact = answer.text.replace(/\s+/g, '').replace(/\*/g, '');
  // Unreadable input is the built-in grader's business (it says where the problem is).
  if (compact !== '' && !SIGNED_UNIT.test(compact)) {
    const verdict = builtin(part, answer, ctx);
    if (verdict.status === 'unreadable') return verdict;
    return {
      status: 'incorrect',
      feedback: [{ rule: 'product-table', text: 'Write the result as one signed unit (1, −1, i, −i, j, −j, k or −k), not as a product or a sum.' }],
    };
  }
  return undefined;
};

export default grader;
