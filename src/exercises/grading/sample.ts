/**
 * Evaluation of answers at sample points. A symbolic answer (in the exercise's variables, e.g. the
 * point x, y, z) is compared with the expected one at several points drawn from a PRNG with a fixed
 * seed, so a verdict is the same on every machine and every reload (the idea of STACK's and
 * PrairieLearn's symbolic checks, without a computer algebra system).
 */
import { evaluate, parse, type Env, type EvaluateOptions, type Node, type Q } from '../../notation/index.ts';
import type { ExprError } from '../../notation/index.ts';
import type { GradeContext, Tolerance } from '../types.ts';
import { hashString, mulberry32 } from '../../math/index.ts';

export { mulberry32 };

/** How many random points a symbolic answer is checked at. */
export const SAMPLE_POINTS = 5;

/** Default tolerance: tight enough for quaternion components, where 1 % (PrairieLearn's default) would pass a wrong fourth decimal. */
export const DEFAULT_TOLERANCE: Required<Pick<Tolerance, 'abs'>> = { abs: 1e-6 };

/**
 * The environments an answer is evaluated in: the variant's parameters plus, for each sample point,
 * values of the variables in ±[0.5, 2.5] (away from 0, where different expressions can agree).
 * With no variables there is one environment.
 */
export function samplePoints(variables: readonly string[], ctx: GradeContext, salt = ''): Env[] {
  const params = ctx.params ?? {};
  if (variables.length === 0) return [{ ...params }];
  const random = mulberry32((hashString(salt) ^ Math.imul(ctx.seed | 0, 0x9e3779b1)) >>> 0);
  const points: Env[] = [];
  for (let p = 0; p < SAMPLE_POINTS; p++) {
    const env: Record<string, number> = { ...params };
    for (const v of variables) {
      const magnitude = 0.5 + 2 * random();
      env[v] = random() < 0.5 ? -magnitude : magnitude;
    }
    points.push(env);
  }
  return points;
}

/** The point the live preview shows a symbolic answer at (x = 1, y = 2, z = 3); feedback uses the same one. */
export const PREVIEW_POINT: readonly number[] = [1, 2, 3];

/** The preview's environment: the variant's parameters and the variables at `PREVIEW_POINT`. */
export function previewEnv(variables: readonly string[], params: Readonly<Record<string, number>> = {}): Env {
  const env: Record<string, number> = { ...params };
  variables.forEach((v, i) => (env[v] = PREVIEW_POINT[i % PREVIEW_POINT.length] + Math.floor(i / PREVIEW_POINT.length)));
  return env;
}

/** Values of `node` at every point, or the first error. */
export function valuesAt(node: Node, points: readonly Env[], options: EvaluateOptions = {}): { ok: true; values: Q[] } | { ok: false; error: ExprError } {
  const values: Q[] = [];
  for (const env of points) {
    const r = evaluate(node, env, options);
    if (!r.ok) return r;
    values.push(r.value);
  }
  return { ok: true, values };
}

/** Parses and evaluates an expression written by the instructor (expected answers, misconceptions). */
export function instructorValues(text: string, names: readonly string[], points: readonly Env[]): { ok: true; node: Node; values: Q[] } | { ok: false; message: string } {
  const parsed = parse(text, { variables: names });
  if (!parsed.ok) return { ok: false, message: `"${text}": ${parsed.error.message}` };
  const values = valuesAt(parsed.node, points);
  if (!values.ok) return { ok: false, message: `"${text}": ${values.error.message}` };
  return { ok: true, node: parsed.node, values: values.values };
}

/** The part's tolerance, or the default when the file gives none. */
export function partTolerance(tolerance: Tolerance | undefined): Tolerance {
  return tolerance && (tolerance.abs !== undefined || tolerance.rel !== undefined) ? tolerance : DEFAULT_TOLERANCE;
}

/** True if `actual` is within the tolerance of `expected`: |a − e| ≤ abs OR |a − e| ≤ rel·|e|. */
export function closeTo(actual: number, expected: number, tolerance: Tolerance): boolean {
  const abs = tolerance.abs ?? (tolerance.rel === undefined ? DEFAULT_TOLERANCE.abs : undefined);
  const d = Math.abs(actual - expected);
  if (abs !== undefined && d <= abs) return true;
  if (tolerance.rel !== undefined && d <= tolerance.rel * Math.abs(expected)) return true;
  return false;
}

/** Component-wise `closeTo` of two quaternions (all four components). */
export function closeQ(a: Q, b: Q, tolerance: Tolerance): boolean {
  return closeTo(a.x, b.x, tolerance) && closeTo(a.y, b.y, tolerance) && closeTo(a.z, b.z, tolerance) && closeTo(a.w, b.w, tolerance);
}

/** `closeQ` at every point. */
export function allClose(as: readonly Q[], bs: readonly Q[], tolerance: Tolerance): boolean {
  return as.length === bs.length && as.every((a, i) => closeQ(a, bs[i], tolerance));
}

/** Names an expression may use: the part's variables plus the variant's parameters (for instructor text). */
export function instructorNames(variables: readonly string[], ctx: GradeContext): string[] {
  return [...variables, ...Object.keys(ctx.params ?? {})];
}
