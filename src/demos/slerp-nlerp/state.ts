/**
 * The state of the `slerp-nlerp` demo (slide 58) as pure functions: where LERP, NLERP and SLERP put
 * the model at t, how far each has turned, how fast, and how long LERP's quaternion is. The three.js
 * code in `slerp-nlerp.ts` only draws what these return.
 *
 * All three methods move along the same great circle of the 4D unit sphere (the plane spanned by the
 * two keys), so they visit the same orientations; they differ in *when*: SLERP turns at a constant
 * angular speed, NLERP is slow at the ends and fast in the middle, and LERP is NLERP's direction with
 * a quaternion shorter than 1 ("loss of normality").
 *
 * @module
 */
import { Quaternion, Vec3, degToRad, lerp, nlerp, radToDeg, slerp, slerpAngle, type QuaternionLike, type Vec3Like } from '../../math';
import { formatNumber } from '../../notation/print';
import { readChoice, readFlag, readNumberIn } from '../link-values';
import type { DemoStateModule, ParsedState } from '../types';

/** The three interpolation methods of slide 58. */
export const METHODS = ['lerp', 'nlerp', 'slerp'] as const;

/** One of `METHODS`. */
export type Method = (typeof METHODS)[number];

/** Display names of the methods. */
export const METHOD_LABELS: Readonly<Record<Method, string>> = { lerp: 'LERP', nlerp: 'NLERP', slerp: 'SLERP' };

/** A pair of key orientations, as quaternions with their signs (the sign matters without shortest path). */
export interface KeyPair {
  readonly a: Quaternion;
  readonly b: Quaternion;
}

const Y = new Vec3(0, 1, 0);

/** The presets. `negative` has a·b < 0, so turning off the shortest path shows the long way round. */
export const PRESETS = {
  quarter: {
    label: '90° left turn',
    pair: { a: Quaternion.identity(), b: Quaternion.fromAxisAngle(Y, degToRad(90)) },
  },
  wide: {
    label: '170° tumble',
    pair: { a: Quaternion.identity(), b: Quaternion.fromAxisAngle(new Vec3(1, 1, 0), degToRad(170)) },
  },
  negative: {
    label: 'Negative dot product (a·b < 0)',
    // 300° about Y: the same rotation as −60° about Y, but stored as the quaternion with w < 0.
    pair: { a: Quaternion.identity(), b: Quaternion.fromAxisAngle(Y, degToRad(300)) },
  },
  tilted: {
    label: 'Bank and climb',
    pair: {
      a: Quaternion.fromEuler([degToRad(-30), degToRad(10), 0], 'YXZ'),
      b: Quaternion.fromEuler([degToRad(80), degToRad(-40), degToRad(60)], 'YXZ'),
    },
  },
} as const;

/** A key of `PRESETS`. */
export type PresetName = keyof typeof PRESETS;

/** What a deep link can set: the pair of keys, the parameter t and the shortest-path switch. */
export interface SlerpNlerpState {
  readonly preset: PresetName;
  /** The interpolation parameter, 0…1. */
  readonly t: number;
  readonly shortest: boolean;
}

/** The 170° tumble at t = 0.35, shortest path on. */
export function defaultSlerpNlerpState(): SlerpNlerpState {
  return { preset: 'wide', t: 0.35, shortest: true };
}

/** Reads `preset` (quarter | wide | negative | tilted), `t` (0…1), `shortest` (0 | 1). */
export function parseSlerpNlerpState(query: Readonly<Record<string, string>>): ParsedState<SlerpNlerpState> {
  const problems: string[] = [];
  const defaults = defaultSlerpNlerpState();
  const state: SlerpNlerpState = {
    preset: readChoice(query, 'preset', Object.keys(PRESETS) as PresetName[], problems) ?? defaults.preset,
    t: readNumberIn(query, 't', 0, 1, problems) ?? defaults.t,
    shortest: readFlag(query, 'shortest', defaults.shortest),
  };
  return { state, problems };
}

/** The deep-link contract of the demo: defaults and reader. */
export const slerpNlerpState: DemoStateModule<SlerpNlerpState> = { defaults: defaultSlerpNlerpState, parse: parseSlerpNlerpState };

/**
 * The second key as the interpolation uses it: −b when `shortestPath` is on and a·b < 0 ("flip the
 * 2nd quaternion first, if this makes them closer", slide 58), otherwise b as given.
 */
export function effectiveB(pair: KeyPair, shortestPath: boolean): Quaternion {
  return shortestPath && pair.a.dot(pair.b) < 0 ? pair.b.neg() : pair.b;
}

/**
 * The quaternion of `method` at `t` (src/math's `lerp`, `nlerp`, `slerp`). LERP gets the same sign
 * choice as the others (its second key is `effectiveB`), so all three start and end alike.
 */
export function interpolate(method: Method, pair: KeyPair, t: number, shortestPath: boolean): Quaternion {
  switch (method) {
    case 'lerp':
      return lerp(pair.a, effectiveB(pair, shortestPath), t);
    case 'nlerp':
      return nlerp(pair.a, pair.b, t, { shortestPath });
    case 'slerp':
      return slerp(pair.a, pair.b, t, { shortestPath });
  }
}

/**
 * The 4D angle in radians between two non-zero quaternions seen as vectors, in [0, π], from
 * 2·atan2(|â − b̂|, |â + b̂|) of the normalized vectors (exact near 0 and π, unlike acos).
 */
export function angle4(a: QuaternionLike, b: QuaternionLike): number {
  const u = Quaternion.from(a).normalize(), v = Quaternion.from(b).normalize();
  return 2 * Math.atan2(u.sub(v).norm(), u.add(v).norm());
}

/**
 * The rotation angle travelled from key a to the orientation of `method` at t, in radians: twice
 * the 4D angle from a along the path (slide 55: quaternions hold half angles). Unlike `angleTo`, it
 * keeps growing past 180° on the long way round (shortest path off), up to `slerpAngle`.
 * For t in [0, 1]: SLERP gives t·`totalAngle`; NLERP and LERP (same direction) do not.
 */
export function angleTravelled(method: Method, pair: KeyPair, t: number, shortestPath: boolean): number {
  return 2 * angle4(pair.a, interpolate(method, pair, t, shortestPath));
}

/** The rotation angle in radians from key a to key b along the interpolation (π at most with shortest path). */
export function totalAngle(pair: KeyPair, shortestPath: boolean): number {
  return slerpAngle(pair.a, pair.b, { shortestPath });
}

/**
 * The angular speed dθ/dt of `method` at t in radians per unit of t (central difference with step
 * 1e-4, one-sided at the ends). SLERP's is the constant `totalAngle`; NLERP's is lower at the ends
 * and higher in the middle.
 */
export function angularSpeed(method: Method, pair: KeyPair, t: number, shortestPath: boolean): number {
  const h = 1e-4;
  const t0 = Math.max(0, t - h), t1 = Math.min(1, t + h);
  if (t1 === t0) return 0;
  // The angle between two nearby orientations, not the difference of travelled angles: it stays
  // accurate where the path is tangent to the sphere around a.
  const q0 = interpolate(method, pair, t0, shortestPath).normalize();
  const q1 = interpolate(method, pair, t1, shortestPath).normalize();
  return (2 * angle4(q0, q1)) / (t1 - t0);
}

/** |q| of LERP at t: 1 at the keys, below 1 in between for distinct keys (loss of normality, slide 58). */
export function lerpNorm(pair: KeyPair, t: number, shortestPath: boolean): number {
  return interpolate('lerp', pair, t, shortestPath).norm();
}

/** One sample of the plots. */
export interface PlotSample {
  readonly t: number;
  /** Rotation angle travelled from key a in degrees, per method. */
  readonly angleDeg: Readonly<Record<Method, number>>;
  /** |q| of LERP. */
  readonly lerpNorm: number;
}

/** The plot data at `count` + 1 evenly spaced t in [0, 1]. */
export function plotSamples(pair: KeyPair, shortestPath: boolean, count = 60): PlotSample[] {
  if (!Number.isInteger(count) || count < 1) throw new RangeError(`plotSamples: count must be a positive integer, got ${count}`);
  const out: PlotSample[] = [];
  for (let i = 0; i <= count; i++) {
    const t = i / count;
    out.push({
      t,
      angleDeg: {
        lerp: radToDeg(angleTravelled('lerp', pair, t, shortestPath)),
        nlerp: radToDeg(angleTravelled('nlerp', pair, t, shortestPath)),
        slerp: radToDeg(angleTravelled('slerp', pair, t, shortestPath)),
      },
      lerpNorm: lerpNorm(pair, t, shortestPath),
    });
  }
  return out;
}

/** The model's nose in its own frame: the shared aircraft (shared/model.ts) points its nose along +Z. */
export const NOSE = new Vec3(0, 0, 1);

/**
 * Where the nose points for `method` at `count` + 1 evenly spaced t from 0 to `tEnd`, as unit vectors
 * (the trace on the sphere). LERP's direction is normalized first: the trace is the orientation's,
 * the shrinking is shown separately.
 */
export function noseTrace(method: Method, pair: KeyPair, shortestPath: boolean, tEnd = 1, count = 48, nose: Vec3Like = NOSE): Vec3[] {
  if (!Number.isInteger(count) || count < 1) throw new RangeError(`noseTrace: count must be a positive integer, got ${count}`);
  const out: Vec3[] = [];
  for (let i = 0; i <= count; i++) {
    const q = interpolate(method, pair, (tEnd * i) / count, shortestPath).normalize();
    out.push(q.rotate(nose));
  }
  return out;
}

/** The words of the shortest-path readout, e.g. "a·b = −0.5: flipped b to −b (60°)". */
export function pathSummary(pair: KeyPair, shortestPath: boolean): string {
  const d = pair.a.dot(pair.b);
  const total = Math.round(radToDeg(totalAngle(pair, shortestPath)) * 10) / 10;
  const dot = formatNumber(d, { digits: 3 });
  if (d >= 0) return `a·b = ${dot} ≥ 0: already the short way, ${total}°`;
  if (shortestPath) return `a·b = ${dot} < 0: b is flipped to −b, the short way, ${total}°`;
  return `a·b = ${dot} < 0 and no flip: the long way round, ${total}°`;
}
