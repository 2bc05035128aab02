/**
 * Partial credit: an exercise's score is the weighted share of its graded parts that are right
 * (each part's `weight:` in the file, 1 by default). Explanations are self-assessed and not counted.
 */
import type { AnswerPart, Verdict } from './types';

/** The score of one check, from 0 to 1, or undefined when nothing was graded. */
export function exerciseScore(results: readonly { readonly part: AnswerPart; readonly verdict: Verdict }[]): number | undefined {
  const graded = results.filter((r) => r.part.kind !== 'explain');
  const total = graded.reduce((sum, r) => sum + (r.part.weight ?? 1), 0);
  if (!(total > 0)) return undefined;
  const right = graded.filter((r) => r.verdict.status === 'correct').reduce((sum, r) => sum + (r.part.weight ?? 1), 0);
  return right / total;
}

/** A score from 0 to 1 as the student reads it: `67 %`. */
export function formatScore(score: number): string {
  return `${Math.round(score * 100)} %`;
}
