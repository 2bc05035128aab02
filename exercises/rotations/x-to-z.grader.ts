/**
 * Custom grader for x-to-z.md: any rotation that turns +X onto +Z is right, and there are
 * infinitely many, so instead of comparing with one expected value this grader applies the
 * student's rotation to +X (q·i·q̄, slide 53) and looks where it lands.
 */
import { quat, read } from '../../src/notation';
import { formatNumber } from '../../src/notation/print';
import type { CustomGrader, Verdict } from '../../src/exercises/types';

const TOLERANCE = 1e-6;
/** Three decimals at most, no trailing zeros, a real minus sign: (0, 0, −1), (0.707, 0, 0.707). */
const show = (v: number) => formatNumber(v, { digits: 3 });
const wrong = (text: string): Verdict => ({ status: 'incorrect', feedback: [{ rule: 'x-to-z', text }] });

const grader: CustomGrader = (part, answer, ctx, builtin) => {
  if (part.kind !== 'quaternion' || answer.kind !== 'text') return undefined;
  const parsed = read(answer.text);
  // Unreadable input: the built-in grader says what and where, and counts no attempt.
  if (!parsed.ok) return builtin(part, answer, ctx);
  const q = parsed.value;
  const length = quat.norm(q);
  if (length < 1e-9) return wrong('Your answer is 0, which is not a rotation.');
  if (Math.abs(length - 1) > TOLERANCE)
    return wrong(`|q| = ${show(length)}, but a rotation needs length 1 (slide 53): divide by the norm, e.g. normalize(…).`);
  const x = quat.mul(quat.mul(q, quat.q(1, 0, 0, 0)), quat.conj(q));
  const off = Math.hypot(x.x, x.y, x.z - 1);
  if (off <= TOLERANCE) return { status: 'correct', feedback: [] };
  const where = `(${show(x.x)}, ${show(x.y)}, ${show(x.z)})`;
  const hint = Math.hypot(x.x, x.y, x.z + 1) < 1e-3 ? ': that is −Z, so turn the other way' : '';
  return wrong(`Your rotation takes +X to ${where}, not to +Z = (0, 0, 1)${hint}.`);
};

export default grader;
