/**
 * Small formatting and error-message helpers shared by the math types.
 * @module
 */

/** A number with at most `digits` decimals, trailing zeros and the sign of −0 dropped. */
export function fmt(v: number, digits = 4): string {
  if (!Number.isFinite(v)) return String(v);
  const r = Number(v.toFixed(digits));
  return String(r === 0 ? 0 : r);
}

/** A short description of a bad argument for an error message. */
export function describe(v: unknown): string {
  if (v === null) return 'null';
  if (Array.isArray(v)) return `an array of length ${v.length}`;
  if (typeof v === 'object') return 'an object';
  return `${typeof v} ${String(v)}`;
}
