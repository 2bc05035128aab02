/**
 * Reading answers that are several values at once (a matrix's nine entries, three Euler angles, an
 * axis and an angle): the text is cut at its top-level separators, each piece is read in the answer
 * language, and every error keeps its position in the whole text, so the preview can mark it.
 */
import { evaluate, formatAngle, parse, usesDegrees, type Env, type Node, type Q } from '../../notation/index.ts';

/** A piece of the student's text and where it starts (0-based offset into the whole text). */
export interface Piece {
  readonly text: string;
  readonly start: number;
}

/** A positioned problem (1-based character position, as the expression errors use). */
export interface PieceError {
  readonly message: string;
  readonly position: number;
}

export type PieceResult<T> = { readonly ok: true; readonly value: T } | { readonly ok: false; readonly error: PieceError };

const OPEN = '([{';
const CLOSE = ')]}';

/** The piece without its surrounding white space, offsets kept. */
export function trimPiece(piece: Piece): Piece {
  const lead = piece.text.length - piece.text.trimStart().length;
  return { text: piece.text.trim(), start: piece.start + lead };
}

/**
 * Cuts `piece` at every character of `separators` that is outside brackets. Empty pieces are kept
 * (so "1,,2" can be reported as a missing entry).
 */
export function splitTopLevel(piece: Piece, separators: string): Piece[] {
  const out: Piece[] = [];
  let depth = 0;
  let from = 0;
  for (let i = 0; i < piece.text.length; i++) {
    const c = piece.text[i];
    if (OPEN.includes(c)) depth++;
    else if (CLOSE.includes(c)) depth = Math.max(0, depth - 1);
    else if (depth === 0 && separators.includes(c)) {
      out.push(trimPiece({ text: piece.text.slice(from, i), start: piece.start + from }));
      from = i + 1;
    }
  }
  out.push(trimPiece({ text: piece.text.slice(from), start: piece.start + from }));
  return out;
}

/** If the whole piece is one bracketed group `[ … ]` or `( … )`, its inside; else undefined. */
export function insideBrackets(piece: Piece): Piece | undefined {
  const t = piece.text;
  const open = OPEN.indexOf(t[0]);
  if (open < 0 || t[t.length - 1] !== CLOSE[open]) return undefined;
  let depth = 0;
  for (let i = 0; i < t.length; i++) {
    if (OPEN.includes(t[i])) depth++;
    else if (CLOSE.includes(t[i])) depth--;
    // The first bracket closes before the end: `(1)(2)` is not one group.
    if (depth === 0 && i < t.length - 1) return undefined;
  }
  return trimPiece({ text: t.slice(1, -1), start: piece.start + 1 });
}

/** A piece read as a quaternion expression (its value and syntax tree). */
export function readExpression(piece: Piece, names: readonly string[], env: Env, what: string): PieceResult<{ node: Node; value: Q }> {
  if (piece.text === '') return { ok: false, error: { message: `${what} is missing`, position: piece.start + 1 } };
  const parsed = parse(piece.text, { variables: names });
  if (!parsed.ok) return { ok: false, error: { message: `${what}: ${parsed.error.message}`, position: piece.start + parsed.error.position } };
  const value = evaluate(parsed.node, env);
  if (!value.ok) return { ok: false, error: { message: `${what}: ${value.error.message}`, position: piece.start + value.error.position } };
  return { ok: true, value: { node: parsed.node, value: value.value } };
}

/** A real number as typed: its value and its syntax tree (whose decimals carry its precision). */
export interface ReadNumber {
  readonly value: number;
  readonly node: Node;
}

/** A piece read as one real number. */
export function readReal(piece: Piece, names: readonly string[], env: Env, what: string): PieceResult<ReadNumber> {
  const r = readExpression(piece, names, env, what);
  if (!r.ok) return r;
  const v = r.value.value;
  if (Math.hypot(v.x, v.y, v.z) > 1e-12) return { ok: false, error: { message: `${what} must be a single number, but it has i, j or k parts`, position: piece.start + 1 } };
  return { ok: true, value: { value: v.w, node: r.value.node } };
}

/** How an angle was written: with ° or deg, with rad, or as a bare number (read in the part's unit). */
export type AngleUnitTyped = 'deg' | 'rad' | 'bare';

/** An angle in radians, with how it was written and its bare number (for "radians read as degrees"). */
export interface ReadAngle {
  readonly rad: number;
  readonly typed: AngleUnitTyped;
  /** The number as typed, before any unit was applied. */
  readonly number: number;
  /** The expression typed (without a `rad` suffix), and the factor from its value to radians. */
  readonly node: Node;
  readonly toRad: number;
}

const RAD_SUFFIX = /\s*rad(?:ians?)?\s*$/i;

/**
 * A piece read as an angle: `45°` and `45 deg` are degrees, `0.5 rad` radians, a bare number is in
 * `unit`. Expressions work (`90° - 30°`, `pi/3 rad`, `acos(1/3)` in radians).
 */
export function readAngle(piece: Piece, unit: 'deg' | 'rad', names: readonly string[], env: Env, what: string): PieceResult<ReadAngle> {
  const radMatch = RAD_SUFFIX.exec(piece.text);
  const body = radMatch ? { text: piece.text.slice(0, radMatch.index), start: piece.start } : piece;
  const r = readExpression(body, names, env, what);
  if (!r.ok) return r;
  const v = r.value.value;
  if (Math.hypot(v.x, v.y, v.z) > 1e-12) return { ok: false, error: { message: `${what} must be a single angle, but it has i, j or k parts`, position: piece.start + 1 } };
  const node = r.value.node;
  if (radMatch) return { ok: true, value: { rad: v.w, typed: 'rad', number: v.w, node, toRad: 1 } };
  // An angle written with ° evaluates to radians already (the answer language converts it).
  if (usesDegrees(node)) return { ok: true, value: { rad: v.w, typed: 'deg', number: (v.w * 180) / Math.PI, node, toRad: 1 } };
  const toRad = unit === 'deg' ? Math.PI / 180 : 1;
  return { ok: true, value: { rad: v.w * toRad, typed: 'bare', number: v.w, node, toRad } };
}

/** Formats an angle in radians as degrees for feedback (`120°`, `22.5°`). */
export function degrees(rad: number): string {
  return formatAngle(rad, { digits: 2, minus: 'ascii' });
}
