/**
 * Errors of the answer language. Every error a student can cause is an `ExprError` with a message in
 * plain words and a 1-based character position (the character a student would count to), never a
 * stack trace.
 */

/** A positioned, student-readable error. `position` is 1-based; `end` (exclusive, 1-based) marks a span. */
export class ExprError extends Error {
  readonly position: number;
  readonly end: number;
  constructor(message: string, position: number, end = position + 1) {
    super(message);
    this.name = 'ExprError';
    this.position = position;
    this.end = end;
  }
}

/** Limits that keep any input cheap to read (the fuzz test relies on them). */
export const LIMITS = {
  /** Longest accepted input, in characters. */
  maxLength: 500,
  /** Deepest nesting of parentheses, unary signs, powers and calls. */
  maxDepth: 40,
  /** Largest |exponent| in a power `a^n`. */
  maxExponent: 1000,
} as const;

/** Quotes a piece of the input for a message ("unexpected \")\""). */
export function quote(text: string): string {
  return `"${text}"`;
}
