/**
 * The answer language of the exercises: a safe expression language over quaternions (no eval, no
 * Function). `read(text, variables)` parses and evaluates in one go for the widget and the graders.
 */
import type { Node } from './ast';
import { ExprError } from './errors';
import { evaluate, type Env } from './evaluate';
import { parse } from './parser';
import type { Q } from './quat';

export { ExprError, LIMITS } from './errors';
export { tokenize, type Token } from './tokenizer';
export { parse, parseOrThrow, type ParseOptions, type ParseResult } from './parser';
export { evaluate, evaluateOrThrow, usesDegrees, formatShort, type Env, type EvalResult, type EvaluateOptions } from './evaluate';
export { toLatex } from './latex';
export { FUNCTIONS, CONSTANTS, UNITS, walk, variablesOf, productFactors, ungroup, type Node } from './ast';
export * as quat from './quat';
export type { Q } from './quat';

/** A parsed answer with its value at `env` (or the first error, positioned). */
export type ReadResult =
  | { readonly ok: true; readonly node: Node; readonly value: Q }
  | { readonly ok: false; readonly error: ExprError; readonly node?: Node };

/** Parses `text` (which may use `variables`) and evaluates it with `env`; never throws. */
export function read(text: string, variables: readonly string[] = [], env: Env = {}): ReadResult {
  const parsed = parse(text, { variables });
  if (!parsed.ok) return parsed;
  const value = evaluate(parsed.node, env);
  if (!value.ok) return { ok: false, error: value.error, node: parsed.node };
  return { ok: true, node: parsed.node, value: value.value };
}
