/**
 * Parameters of randomized exercises: how they are declared, drawn per seed, and interpolated into
 * the text of a variant as `{{theta}}` or `{{ cosd(theta/2) | 4 }}` before the Markdown is rendered.
 */
import { hashString, mulberry32, shuffledIndices } from './random.ts';
import { DEG_PER_RAD, RAD_PER_DEG } from '../../src/math/index.ts';
import { formatNumber as printNumber } from '../../src/notation/print.ts';

/** A parameter: one of a list of values, or a range `min..max` in steps of `step` (default 1). */
export type ParamSpec = { readonly values: readonly number[] } | { readonly min: number; readonly max: number; readonly step: number };

/** Every value a parameter can take, in order. */
export function paramValues(spec: ParamSpec): number[] {
  if ('values' in spec) return [...spec.values];
  const out: number[] = [];
  const count = Math.floor((spec.max - spec.min) / spec.step + 1e-9) + 1;
  // Computed from the index (not by repeated addition) so 0.1-steps do not drift.
  for (let i = 0; i < count; i++) out.push(roundForText(spec.min + i * spec.step));
  return out;
}

/** Above this many combinations the draw is independent per seed instead of a shuffled deck. */
const DECK_LIMIT = 100_000;

/**
 * The parameters of variant `seed` (1-based) of exercise `id`. Deterministic per (id, seed).
 * While the number of combinations is small, seeds 1, 2, 3… walk through a shuffled deck of all
 * combinations, so the first seeds cover every value before any repeats (and the self-tests over
 * seeds 1..N exercise every value when N is large enough).
 */
export function drawParams(specs: Readonly<Record<string, ParamSpec>>, id: string, seed: number): Record<string, number> {
  const names = Object.keys(specs);
  if (names.length === 0) return {};
  const lists = names.map((n) => paramValues(specs[n]));
  const total = lists.reduce((acc, l) => acc * l.length, 1);
  const out: Record<string, number> = {};
  if (total <= DECK_LIMIT) {
    const deck = shuffledIndices(total, mulberry32(hashString(`deck:${id}`)));
    let index = deck[(seed - 1) % total];
    // Mixed-radix decoding of the combination index: the last parameter varies fastest.
    for (let p = names.length - 1; p >= 0; p--) {
      out[names[p]] = lists[p][index % lists[p].length];
      index = Math.floor(index / lists[p].length);
    }
  } else {
    const random = mulberry32(hashString(`draw:${id}:${seed}`));
    names.forEach((n, p) => (out[n] = lists[p][Math.floor(random() * lists[p].length)]));
  }
  return out;
}

/** A `{{ … }}` that could not be interpolated; the message says which and why. */
export class InterpolationError extends Error {
  override name = 'InterpolationError';
}

/** Rounds away binary noise (0.30000000000000004 → 0.3) so text shows what a person would write. */
export function roundForText(x: number): number {
  const r = Number(x.toPrecision(12));
  return Object.is(r, -0) ? 0 : r;
}

/** Formats a value for text: 12 significant digits, or exactly `decimals` places when given. */
export function formatNumber(x: number, decimals?: number): string {
  // ASCII minus: the text may be an `expected:` answer or LaTeX, read again by a parser.
  return printNumber(x, decimals === undefined ? { significant: 12, minus: 'ascii' } : { digits: decimals, fixed: true, minus: 'ascii' });
}

// Only these characters make a `{{ … }}` an interpolation; anything else (a backslash, say) is
// left alone so that LaTeX such as `\frac{{a}}{b}` written without parameters is not mangled.
const PLACEHOLDER = /\{\{([\s\w.+\-*/^(),|]*)\}\}/g;

/**
 * Replaces every `{{ expr }}` or `{{ expr | decimals }}` in `text` with its value for `params`.
 * @throws InterpolationError naming the placeholder and the problem (unknown parameter, bad syntax)
 */
export function interpolate(text: string, params: Readonly<Record<string, number>>): string {
  if (!text.includes('{{')) return text;
  return text.replace(PLACEHOLDER, (whole, inner: string) => {
    const bar = inner.lastIndexOf('|');
    const exprText = bar < 0 ? inner : inner.slice(0, bar);
    let decimals: number | undefined;
    if (bar >= 0) {
      const d = inner.slice(bar + 1).trim();
      if (!/^\d{1,2}$/.test(d)) throw new InterpolationError(`in ${whole}: after "|" write a number of decimals (0–20), got "${d}"`);
      decimals = Math.min(20, Number(d));
    }
    let value: number;
    try {
      value = evaluateArithmetic(exprText, params);
    } catch (error) {
      throw new InterpolationError(`in ${whole}: ${(error as Error).message}`);
    }
    return formatNumber(value, decimals);
  });
}

const FUNCTIONS: Readonly<Record<string, (...args: number[]) => number>> = {
  sqrt: Math.sqrt,
  abs: Math.abs,
  round: Math.round,
  floor: Math.floor,
  ceil: Math.ceil,
  min: Math.min,
  max: Math.max,
  sin: Math.sin,
  cos: Math.cos,
  tan: Math.tan,
  asin: Math.asin,
  acos: Math.acos,
  atan: Math.atan,
  atan2: Math.atan2,
  sind: (d) => Math.sin(d * RAD_PER_DEG),
  cosd: (d) => Math.cos(d * RAD_PER_DEG),
  tand: (d) => Math.tan(d * RAD_PER_DEG),
  asind: (x) => Math.asin(x) * DEG_PER_RAD,
  acosd: (x) => Math.acos(x) * DEG_PER_RAD,
  atand: (x) => Math.atan(x) * DEG_PER_RAD,
};
const CONSTANTS: Readonly<Record<string, number>> = { pi: Math.PI, e: Math.E };

/** Names usable inside `{{ … }}` besides the parameters (documented in exercises/README.md). */
export const INTERPOLATION_FUNCTIONS: readonly string[] = Object.keys(FUNCTIONS);

/**
 * Evaluates plain arithmetic on the parameters: numbers, names, `+ - * / ^`, parentheses and the
 * functions above (trigonometry in radians; `sind`/`cosd`/`tand`/`asind`/… in degrees).
 * A small recursive-descent parser: no eval, no Function.
 */
export function evaluateArithmetic(source: string, params: Readonly<Record<string, number>>): number {
  const tokens = source.match(/\d+(?:\.\d*)?(?:e[+-]?\d+)?|\.\d+(?:e[+-]?\d+)?|[A-Za-z_]\w*|[-+*/^(),]|\S/gi) ?? [];
  let at = 0;
  const peek = (): string | undefined => tokens[at];
  const expect = (t: string) => {
    if (tokens[at] !== t) throw new Error(tokens[at] === undefined ? `expected "${t}" at the end` : `expected "${t}", got "${tokens[at]}"`);
    at++;
  };
  const expr = (): number => {
    let v = term();
    while (peek() === '+' || peek() === '-') v = tokens[at++] === '+' ? v + term() : v - term();
    return v;
  };
  const term = (): number => {
    let v = unary();
    while (peek() === '*' || peek() === '/') v = tokens[at++] === '*' ? v * unary() : v / unary();
    return v;
  };
  const unary = (): number => {
    if (peek() === '-') return at++, -unary();
    if (peek() === '+') return at++, unary();
    return power();
  };
  const power = (): number => {
    const base = atom();
    if (peek() === '^') return at++, base ** unary();
    return base;
  };
  const atom = (): number => {
    const t = tokens[at++];
    if (t === undefined) throw new Error('the expression ended early');
    if (t === '(') {
      const v = expr();
      expect(')');
      return v;
    }
    if (/^[\d.]/.test(t)) return Number(t);
    if (/^[A-Za-z_]/.test(t)) {
      if (peek() === '(') {
        const fn = FUNCTIONS[t];
        if (!fn) throw new Error(`unknown function "${t}" (known: ${INTERPOLATION_FUNCTIONS.join(', ')})`);
        at++;
        const args = [expr()];
        while (peek() === ',') at++, args.push(expr());
        expect(')');
        return fn(...args);
      }
      if (Object.hasOwn(params, t)) return params[t];
      if (Object.hasOwn(CONSTANTS, t)) return CONSTANTS[t];
      const known = Object.keys(params);
      throw new Error(
        `unknown parameter "${t}" (${known.length ? `the parameters are ${known.join(', ')}` : 'this exercise has no params'}; ` +
          `for LaTeX braces write "{ {" instead of "{{")`,
      );
    }
    throw new Error(`unexpected "${t}"`);
  };
  if (tokens.length === 0) throw new Error('empty placeholder');
  const value = expr();
  if (at < tokens.length) throw new Error(`unexpected "${tokens[at]}"`);
  if (!Number.isFinite(value)) throw new Error(`the value is not a finite number (${value})`);
  return value;
}
