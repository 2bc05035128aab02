/**
 * Reads a quaternion that a student types in the slides' algebraic notation, `x i + y j + z k + w`
 * (slide 47 writes `a i + b j + c k + d`): terms in any order, coefficients optional (`i` = `1 i`),
 * an optional `*` or `·` between coefficient and unit, repeated units summed. Pure: no DOM, no math module.
 */

/** The four components, imaginary parts first, real part last (DESIGN.md). */
export interface QuaternionParts {
  readonly x: number;
  readonly y: number;
  readonly z: number;
  readonly w: number;
}

/** What went wrong and where (0-based character index), for a message next to the field. */
export interface QuaternionInputError {
  readonly message: string;
  readonly at: number;
}

/** Either the parsed quaternion or the reason it could not be read. */
export type QuaternionInputResult = { ok: true; value: QuaternionParts } | { ok: false; error: QuaternionInputError };

const NUMBER = /^(?:\d+(?:\.\d*)?|\.\d+)(?:[eE][+-]?\d+)?/;

/**
 * Parses e.g. `2i - j + 0.5k + 1`, `-k`, `0.7071 j + 0.7071`, `3`. Unicode minus (−) and the
 * multiplication signs `*`, `·`, `×` between coefficient and unit are accepted.
 */
export function parseQuaternion(text: string): QuaternionInputResult {
  const src = text.replace(/\u2212/g, '-');
  const parts = { x: 0, y: 0, z: 0, w: 0 };
  let i = 0;
  let terms = 0;
  const fail = (message: string, at: number): QuaternionInputResult => ({ ok: false, error: { message, at } });
  const skipSpace = () => {
    while (i < src.length && /\s/.test(src[i])) i++;
  };
  skipSpace();
  if (i >= src.length) return fail('type a quaternion, e.g. 0.5 i + 0.5 j + 0.5 k + 0.5', 0);
  while (i < src.length) {
    let sign = 1;
    let sawSign = false;
    const termStart = i;
    while (i < src.length && (src[i] === '+' || src[i] === '-')) {
      if (src[i] === '-') sign = -sign;
      sawSign = true;
      i++;
      skipSpace();
    }
    if (terms > 0 && !sawSign) return fail(`expected + or − before "${src.slice(i, i + 8)}"`, i);
    if (i >= src.length) return fail('the expression ends with a sign: a term is missing after it', termStart);
    let coefficient: number | undefined;
    const num = NUMBER.exec(src.slice(i));
    if (num) {
      coefficient = Number(num[0]);
      i += num[0].length;
      skipSpace();
      if (src[i] === '*' || src[i] === '·' || src[i] === '×') {
        i++;
        skipSpace();
        if (!/[ijk]/.test(src[i] ?? '')) return fail('a multiplication sign must be followed by i, j or k', i);
      }
    }
    const unit = src[i];
    if (unit === 'i' || unit === 'j' || unit === 'k') {
      i++;
      if (/[a-zA-Z0-9_]/.test(src[i] ?? '')) return fail(`"${unit}${src[i]}" is not a term: write i, j or k alone, e.g. 2 j`, i - 1);
      const key = unit === 'i' ? 'x' : unit === 'j' ? 'y' : 'z';
      parts[key] += sign * (coefficient ?? 1);
    } else if (coefficient !== undefined) {
      if (i < src.length && !/[\s+-]/.test(src[i])) {
        return fail(`cannot read "${src[i]}": terms are numbers and the units i, j, k (e.g. 2i - j + 0.5k + 1)`, i);
      }
      parts.w += sign * coefficient;
    } else {
      const shown = src.slice(i, i + 1);
      return fail(`cannot read "${shown}": terms are numbers and the units i, j, k (e.g. 2i - j + 0.5k + 1)`, i);
    }
    terms++;
    skipSpace();
  }
  for (const [key, value] of Object.entries(parts)) {
    if (!Number.isFinite(value)) return fail(`the ${key} component is too large to compute with`, 0);
  }
  return { ok: true, value: parts };
}
