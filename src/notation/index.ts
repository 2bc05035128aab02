/**
 * The notation of the lecture, read and printed in one place: a safe expression language over
 * quaternions (no eval, no Function) for exercise answers, the playground's boxes (with the engine
 * dialect: `0.5f`, `Mathf.PI`) and the slide widgets, and the printer of numbers, quaternions,
 * vectors, complex numbers and angles (./print). `read(text, variables)` parses and evaluates in one go.
 */
import type { Node } from './ast';
import { ExprError } from './errors';
import { evaluate, type Env } from './evaluate';
import { parse, type ParseOptions } from './parser';
import type { Q } from './quat';

export { ExprError, LIMITS } from './errors';
export { tokenize, type Token, type TokenizeOptions } from './tokenizer';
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

/** How `read` reads: the engine dialect, or no quaternion units (a real number is expected). */
export type ReadOptions = Omit<ParseOptions, 'variables'>;

/** Parses `text` (which may use `variables`) and evaluates it with `env`; never throws. */
export function read(text: string, variables: readonly string[] = [], env: Env = {}, options: ReadOptions = {}): ReadResult {
  const parsed = parse(text, { ...options, variables });
  if (!parsed.ok) return parsed;
  const value = evaluate(parsed.node, env);
  if (!value.ok) return { ok: false, error: value.error, node: parsed.node };
  return { ok: true, node: parsed.node, value: value.value };
}

/** A real number or the first error, positioned. */
export type RealResult = { readonly ok: true; readonly value: number } | { readonly ok: false; readonly error: ExprError };

/** Reads one real number (`√2/2`, `45°`, `cos(60°)`); i, j and k are refused. Never throws. */
export function readReal(text: string, options: Omit<ReadOptions, 'units'> = {}): RealResult {
  const r = read(text, [], {}, { ...options, units: false });
  if (!r.ok) return r;
  // Units are refused, so only a tuple can carry i, j, k parts here.
  if (r.value.x !== 0 || r.value.y !== 0 || r.value.z !== 0) return { ok: false, error: new ExprError('this field takes one number, not a vector', 1) };
  return { ok: true, value: r.value.w };
}
