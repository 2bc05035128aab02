/**
 * A small, safe expression reader for the playground's fields (no `eval`): numbers as people type
 * and paste them, in every field and in engine code.
 *
 * - Numbers `0.7071`, `.5`, `1e-3`, C#/C++ float literals `0.5f`, `90.0f`, `1.0d`; the degree sign
 *   `45°` (= 45·π/180); `+ - * / ^`, parentheses, implicit products `2 j`, `(√2/2)(j + 1)`.
 * - Constants π, `pi`, `PI`, `M_PI`, `Mathf.PI`, `Math.PI`, `np.pi`, `Mathf.Deg2Rad`, `Mathf.Rad2Deg`.
 * - Functions `sqrt`/`√`, `sin`, `cos`, `tan` (radians, as in every language), `radians`, `degrees`,
 *   `deg2rad`, `rad2deg`, `degToRad`, `radToDeg`, `DegreesToRadians`, `RadiansToDegrees`, with the
 *   usual library prefixes (`Math.`, `Mathf.`, `np.`, `math.`, `glm::`, `FMath::`, `THREE.MathUtils.`).
 * - In quaternion mode, the units `i`, `j`, `k` with the Hamilton product (`i j = k`, `j i = −k`,
 *   slide 48), so `(√2/2)(j + 1)` is the 90° left turn as the slides write it.
 *
 * Values are quaternions `[x, y, z, w]` (real numbers have x = y = z = 0). Errors are `ExprError`s
 * with a message that says what could not be read and where.
 */

/** A value: quaternion components x, y, z, w (imaginary part first, real part last). */
export type QuatValue = [number, number, number, number];

/** What could not be read, with the 0-based character position. */
export class ExprError extends Error {
  constructor(
    message: string,
    /** Character index in the input where the problem is. */
    readonly position: number,
  ) {
    super(message);
    this.name = 'ExprError';
  }
}

type Token =
  | { kind: 'num'; value: number; pos: number; text: string }
  | { kind: 'id'; name: string; pos: number }
  | { kind: 'op'; op: string; pos: number }
  | { kind: 'end'; pos: number };

const DEG = Math.PI / 180;

const CONSTANTS: Readonly<Record<string, number>> = {
  pi: Math.PI,
  PI: Math.PI,
  M_PI: Math.PI,
  UE_PI: Math.PI,
  Pi: Math.PI,
  'π': Math.PI,
  tau: 2 * Math.PI,
  Deg2Rad: DEG,
  Rad2Deg: 1 / DEG,
  DEG2RAD: DEG,
  RAD2DEG: 1 / DEG,
  DEG2RAD_F: DEG,
};

const FUNCTIONS: Readonly<Record<string, (v: number) => number>> = {
  sqrt: Math.sqrt,
  Sqrt: Math.sqrt,
  sin: Math.sin,
  Sin: Math.sin,
  cos: Math.cos,
  Cos: Math.cos,
  tan: Math.tan,
  Tan: Math.tan,
  radians: (d) => d * DEG,
  deg2rad: (d) => d * DEG,
  degToRad: (d) => d * DEG,
  DegreesToRadians: (d) => d * DEG,
  degrees: (r) => r / DEG,
  rad2deg: (r) => r / DEG,
  radToDeg: (r) => r / DEG,
  RadiansToDegrees: (r) => r / DEG,
};

/** Library prefixes that may stand before a constant or function name (`Mathf.PI`, `glm::radians`). */
const PREFIXES = /^(?:Math|Mathf|np|numpy|math|glm|std|FMath|THREE\.MathUtils|MathUtils|UE)(?:\.|::)/;

function tokenize(src: string): Token[] {
  const tokens: Token[] = [];
  let i = 0;
  while (i < src.length) {
    const ch = src[i]!;
    if (/\s/.test(ch)) {
      i++;
      continue;
    }
    const num = /^(?:\d+(?:\.\d*)?|\.\d+)(?:[eE][+-]?\d+)?/.exec(src.slice(i));
    if (num) {
      let text = num[0];
      let end = i + text.length;
      // C# / C++ literal suffixes: 0.5f, 90.0F, 1.0d (not when a longer name follows, e.g. "2deg").
      if (/[fFdD]/.test(src[end] ?? '') && !/[A-Za-z0-9_]/.test(src[end + 1] ?? '')) end++;
      text = src.slice(i, end);
      tokens.push({ kind: 'num', value: Number(num[0]), pos: i, text });
      i = end;
      continue;
    }
    const id = /^(?:[A-Za-z_][A-Za-z0-9_]*(?:(?:\.|::)[A-Za-z_][A-Za-z0-9_]*)*|π)/.exec(src.slice(i));
    if (id) {
      tokens.push({ kind: 'id', name: id[0], pos: i });
      i += id[0].length;
      continue;
    }
    const map: Record<string, string> = { '−': '-', '–': '-', '×': '*', '·': '*', '⋅': '*', '÷': '/', '√': '√', '°': '°' };
    const op = map[ch] ?? ch;
    if ('+-*/^()√°,'.includes(op)) {
      tokens.push({ kind: 'op', op, pos: i });
      i++;
      continue;
    }
    throw new ExprError(`unexpected character "${ch}" at position ${i + 1}`, i);
  }
  tokens.push({ kind: 'end', pos: src.length });
  return tokens;
}

const real = (v: number): QuatValue => [0, 0, 0, v];
const isReal = (q: QuatValue): boolean => q[0] === 0 && q[1] === 0 && q[2] === 0;

function mul(a: QuatValue, b: QuatValue): QuatValue {
  const [ax, ay, az, aw] = a;
  const [bx, by, bz, bw] = b;
  return [
    aw * bx + ax * bw + ay * bz - az * by,
    aw * by - ax * bz + ay * bw + az * bx,
    aw * bz + ax * by - ay * bx + az * bw,
    aw * bw - ax * bx - ay * by - az * bz,
  ];
}

/** Options of `evaluate`. */
export interface EvalOptions {
  /** Allow the quaternion units i, j, k (default false: a real number is expected). */
  readonly quaternion?: boolean;
}

/**
 * Evaluates `src` to a quaternion value (a real number when `quaternion` is false).
 * Throws `ExprError` with a readable message for anything it cannot read.
 */
export function evaluate(src: string, options: EvalOptions = {}): QuatValue {
  if (src.trim() === '') throw new ExprError('it is empty', 0);
  const tokens = tokenize(src);
  let at = 0;
  const peek = (): Token => tokens[at]!;
  const next = (): Token => tokens[at++]!;
  const isOp = (t: Token, op: string): boolean => t.kind === 'op' && t.op === op;
  const describeToken = (t: Token): string =>
    t.kind === 'end' ? 'the end' : t.kind === 'num' ? `"${t.text}"` : t.kind === 'id' ? `"${t.name}"` : `"${t.op}"`;

  function expression(): QuatValue {
    let value = term();
    for (;;) {
      const t = peek();
      if (isOp(t, '+') || isOp(t, '-')) {
        next();
        const rhs = term();
        value = t.kind === 'op' && t.op === '+' ? value.map((v, n) => v + rhs[n]!) as QuatValue : value.map((v, n) => v - rhs[n]!) as QuatValue;
      } else return value;
    }
  }

  function startsPrimary(t: Token): boolean {
    return t.kind === 'num' || t.kind === 'id' || isOp(t, '(') || isOp(t, '√');
  }

  function term(): QuatValue {
    let value = unary();
    for (;;) {
      const t = peek();
      if (isOp(t, '*')) {
        next();
        value = mul(value, unary());
      } else if (isOp(t, '/')) {
        next();
        const d = unary();
        value = divide(value, d, t.pos);
      } else if (startsPrimary(t)) {
        value = mul(value, power()); // implicit product: "2 j", "(√2/2)(j + 1)", "i j"
      } else return value;
    }
  }

  function divide(a: QuatValue, b: QuatValue, pos: number): QuatValue {
    const n2 = b[0] * b[0] + b[1] * b[1] + b[2] * b[2] + b[3] * b[3];
    if (n2 === 0) throw new ExprError(`division by zero at position ${pos + 1}`, pos);
    // a / b = a · b⁻¹ with b⁻¹ = b̄ / |b|² (slide 48).
    return mul(a, [-b[0] / n2, -b[1] / n2, -b[2] / n2, b[3] / n2]);
  }

  function unary(): QuatValue {
    const t = peek();
    if (isOp(t, '-')) {
      next();
      return unary().map((v) => -v) as QuatValue;
    }
    if (isOp(t, '+')) {
      next();
      return unary();
    }
    return power();
  }

  function power(): QuatValue {
    const base = postfix();
    const t = peek();
    if (isOp(t, '^')) {
      next();
      const exponent = unary();
      if (!isReal(base) || !isReal(exponent)) throw new ExprError(`"^" works on real numbers only (position ${t.pos + 1})`, t.pos);
      return real(Math.pow(base[3], exponent[3]));
    }
    return base;
  }

  function postfix(): QuatValue {
    let value = primary();
    while (isOp(peek(), '°')) {
      next();
      value = value.map((v) => v * DEG) as QuatValue;
    }
    return value;
  }

  function realArgument(name: string, pos: number): number {
    const t = peek();
    if (!isOp(t, '(')) {
      // √2 without parentheses
      if (name === '√') {
        const v = postfix();
        if (!isReal(v)) throw new ExprError('√ takes a real number', pos);
        return v[3];
      }
      throw new ExprError(`"${name}" needs parentheses, e.g. ${name}(2)`, t.pos);
    }
    next();
    const v = expression();
    const close = next();
    if (!isOp(close, ')')) throw new ExprError(`expected ")" after the argument of ${name}, found ${describeToken(close)}`, close.pos);
    if (!isReal(v)) throw new ExprError(`${name} takes a real number, not a quaternion`, pos);
    return v[3];
  }

  function primary(): QuatValue {
    const t = next();
    if (t.kind === 'num') return real(t.value);
    if (isOp(t, '(')) {
      const v = expression();
      const close = next();
      if (!isOp(close, ')')) throw new ExprError(`expected ")" at position ${close.pos + 1}, found ${describeToken(close)}`, close.pos);
      return v;
    }
    if (isOp(t, '√')) {
      const v = realArgument('√', t.pos);
      if (v < 0) throw new ExprError('the square root of a negative number is not real', t.pos);
      return real(Math.sqrt(v));
    }
    if (t.kind === 'id') {
      const bare = t.name.replace(PREFIXES, '');
      if (bare === 'i' || bare === 'j' || bare === 'k') {
        if (!options.quaternion) throw new ExprError(`"${bare}" is a quaternion unit; this field takes a real number`, t.pos);
        return bare === 'i' ? [1, 0, 0, 0] : bare === 'j' ? [0, 1, 0, 0] : [0, 0, 1, 0];
      }
      if (Object.prototype.hasOwnProperty.call(CONSTANTS, bare)) return real(CONSTANTS[bare]!);
      if (Object.prototype.hasOwnProperty.call(FUNCTIONS, bare)) {
        const v = realArgument(bare, t.pos);
        const r = FUNCTIONS[bare]!(v);
        if (!Number.isFinite(r)) throw new ExprError(`${bare}(${v}) is not a finite number`, t.pos);
        return real(r);
      }
      throw new ExprError(`unknown name "${t.name}" at position ${t.pos + 1}`, t.pos);
    }
    throw new ExprError(
      t.kind === 'end' ? 'it ends too early: a number is missing' : `unexpected ${describeToken(t)} at position ${t.pos + 1}`,
      t.pos,
    );
  }

  const value = expression();
  const rest = peek();
  if (rest.kind !== 'end') {
    const hint = isOp(rest, ',') ? ' (use a point, not a comma, for decimals; one number per box)' : '';
    throw new ExprError(`unexpected ${describeToken(rest)} at position ${rest.pos + 1}${hint}`, rest.pos);
  }
  if (!value.every((v) => Number.isFinite(v))) throw new ExprError('the result is not a finite number', 0);
  return value;
}

/** Evaluates a real-valued expression; throws `ExprError` (with the message to show) otherwise. */
export function evaluateReal(src: string): number {
  return evaluate(src)[3];
}
