/**
 * The state of the `double-cover` demo (slides 55–57), as pure functions a unit test can call
 * without a browser. The three.js code in `double-cover.ts` only draws what these return.
 *
 * The model turns about a fixed axis â by α from 0° to 720°. Its quaternion is the one of slide 55,
 * q(α) = (sin(α/2) â, cos(α/2)), taken literally (no reduction of α to [0°, 360°)), so it is the
 * continuous path in quaternion space that the turning model traces: q(0°) = q₀ = 1,
 * q(360°) = −1 = −q₀ (the same rotation, a different quaternion), q(720°) = q₀ again.
 *
 * Dirac's belt: a belt joins a fixed frame (the wall) to the model. Each cross-section of the belt,
 * at a fraction s ∈ [0, 1] of its length, has an orientation; walking along the belt from the wall to
 * the model is a path of rotations from 1 to q(α). While the model turns, the belt follows
 * `s ↦ q(sα)`, i.e. it twists evenly: α/360° full twists. Whether a belt can be straightened with its
 * ends held fixed depends only on where that path ends among the unit quaternions: paths with the
 * same two ends can be deformed into each other (the unit quaternions form a 3-sphere, which has no
 * holes), but a path that ends at −1 can never be deformed into the flat belt, which ends at +1.
 * `beltPath` computes an explicit deformation (`untangle` from 0 to 1): the path stays on the
 * 2-sphere of quaternions w + u â + v b̂ (b̂ ⊥ â) and is always an arc of a circle through its two
 * fixed ends, swung over the sphere until it becomes the shortest arc. At 720° that shortest arc is a
 * single point (the belt is flat); at 360° it is still a half great circle (one full twist remains,
 * only its axis has moved).
 *
 * @module
 */
import { Quaternion, Vec3, degToRad, radToDeg, type QuaternionLike, type Vec3Like } from '../../math';
import { formatAngle } from '../../notation/print';
import { CARDINAL_AXES } from '../axes';
import { readChoice, readNumberIn } from '../link-values';
import type { DemoStateModule, ParsedState } from '../types';

/** The largest angle the slider reaches: two full turns, where q comes back to q₀. */
export const MAX_ALPHA_DEG = 720;

/** What a deep link can set: the turn α, the axis, the −q copy and the belt's swing. */
export interface DoubleCoverState {
  /** The turn α in degrees, 0…720. */
  readonly alphaDeg: number;
  readonly axis: AxisPreset;
  /** Show the second aircraft turned by −q. */
  readonly showCopy: boolean;
  /** How far the belt is swung round the model, 0…1. */
  readonly untangle: number;
}

/** Rotation axes the demo offers (unit vectors; names for the buttons and the description). */
export const AXIS_PRESETS = {
  ...CARDINAL_AXES,
  diagonal: { label: 'diagonal (1, 1, 1)/√3', axis: new Vec3(1, 1, 1).normalize() },
} as const;

/** A key of `AXIS_PRESETS`. */
export type AxisPreset = keyof typeof AXIS_PRESETS;

/** No turn, about +Y, no copy, the belt not swung. */
export function defaultDoubleCoverState(): DoubleCoverState {
  return { alphaDeg: 0, axis: 'y', showCopy: false, untangle: 0 };
}

/** Reads `alpha` (0…720), `axis` (y | x | z | diagonal), `copy` = 1, `untangle` (0…100 %). */
export function parseDoubleCoverState(query: Readonly<Record<string, string>>): ParsedState<DoubleCoverState> {
  const problems: string[] = [];
  const defaults = defaultDoubleCoverState();
  const state: DoubleCoverState = {
    alphaDeg: readNumberIn(query, 'alpha', 0, MAX_ALPHA_DEG, problems) ?? defaults.alphaDeg,
    axis: readChoice(query, 'axis', Object.keys(AXIS_PRESETS) as AxisPreset[], problems) ?? defaults.axis,
    showCopy: query.copy === undefined ? defaults.showCopy : query.copy === '1' || query.copy === 'true',
    untangle: (readNumberIn(query, 'untangle', 0, 100, problems) ?? defaults.untangle * 100) / 100,
  };
  return { state, problems };
}

/** The deep-link contract of the demo: defaults and reader. */
export const doubleCoverState: DemoStateModule<DoubleCoverState> = { defaults: defaultDoubleCoverState, parse: parseDoubleCoverState };

/**
 * q(α) = (sin(α/2) â, cos(α/2)) (slide 55) for the turn by `alphaRad` about the unit `axis`, without
 * reducing α, so q(2π) = −1 and q(4π) = 1.
 */
export function doubleCoverQuaternion(axis: Vec3Like, alphaRad: number): Quaternion {
  return Quaternion.fromAxisAngle(axis, alphaRad);
}

/** How q(α) relates to q₀: equal (+1), opposite (−1), or neither (0). */
export type CoverSign = 1 | -1 | 0;

/**
 * +1 if q equals q₀ component by component within `eps`, −1 if q = −q₀, otherwise 0. Only in the
 * first two cases is the model back where it started; the sign says which of the two quaternions of
 * that rotation (slide 57) the turning has reached.
 */
export function coverSign(q: QuaternionLike, q0: QuaternionLike, eps = 1e-9): CoverSign {
  const same = Quaternion.from(q).equals(q0, eps);
  if (same) return 1;
  const opposite = Quaternion.from(q).equals(Quaternion.from(q0).neg(), eps);
  return opposite ? -1 : 0;
}

/** Everything the readout and the description say about the current α. */
export interface CoverReadout {
  readonly alphaDeg: number;
  readonly q: Quaternion;
  /** The relation of q to q₀ = 1 (see `coverSign`). */
  readonly sign: CoverSign;
  /** True when the model shows the starting orientation (α a multiple of 360°). */
  readonly modelBack: boolean;
  /** The status line, e.g. "q = −q₀: the model is back, the quaternion is not". */
  readonly status: string;
}

/** Within this many degrees of 0°, 360° or 720° the readout snaps its wording (the slider steps by 1°). */
const SNAP_DEG = 1e-6;

/** The readout for the turn by `alphaDeg` degrees about `axis` (q₀ = q(0°) = 1). */
export function coverReadout(axis: Vec3Like, alphaDeg: number): CoverReadout {
  if (!Number.isFinite(alphaDeg)) throw new RangeError(`coverReadout: α must be a finite number of degrees, got ${alphaDeg}`);
  const q = doubleCoverQuaternion(axis, degToRad(alphaDeg));
  const turns = alphaDeg / 360;
  const modelBack = Math.abs(turns - Math.round(turns)) * 360 < SNAP_DEG;
  const sign = modelBack ? (Math.round(turns) % 2 === 0 ? 1 : -1) : coverSign(q, Quaternion.identity());
  let status: string;
  if (modelBack && sign === -1) status = 'q = −q₀: the model is back where it started, but the quaternion is the opposite one';
  else if (modelBack && alphaDeg > 0) status = 'q = q₀: after two full turns the quaternion is back too';
  else if (modelBack) status = 'q = q₀: the starting orientation';
  else status = `q ≠ ±q₀: the model is turned by ${formatAngle(degToRad(alphaDeg % 360), { digits: 1 })} from the start`;
  return { alphaDeg, q, sign, modelBack, status };
}

/** One sample of the four component curves. */
export interface ComponentSample {
  readonly alphaDeg: number;
  readonly x: number;
  readonly y: number;
  readonly z: number;
  readonly w: number;
}

/** The four components of q(α) at `count` + 1 evenly spaced α from 0° to `MAX_ALPHA_DEG`, for the plot. */
export function componentCurves(axis: Vec3Like, count = 144): ComponentSample[] {
  if (!Number.isInteger(count) || count < 1) throw new RangeError(`componentCurves: count must be a positive integer, got ${count}`);
  const out: ComponentSample[] = [];
  for (let i = 0; i <= count; i++) {
    const alphaDeg = (MAX_ALPHA_DEG * i) / count;
    const q = doubleCoverQuaternion(axis, degToRad(alphaDeg));
    out.push({ alphaDeg, x: q.x, y: q.y, z: q.z, w: q.w });
  }
  return out;
}

/** A unit vector perpendicular to `axis` (the belt's width direction, and the direction b̂ it swings through). */
export function perpendicular(axis: Vec3Like): Vec3 {
  const a = Vec3.from(axis).normalize();
  // Cross with the coordinate axis least aligned with a, so the result is never tiny.
  const ax = Math.abs(a.x), ay = Math.abs(a.y), az = Math.abs(a.z);
  const helper = ax <= ay && ax <= az ? new Vec3(1, 0, 0) : ay <= az ? new Vec3(0, 1, 0) : new Vec3(0, 0, 1);
  return a.cross(helper).normalize();
}

/** Coordinates (w, u, v) of w + u â + v b̂ on the 2-sphere the belt path lives on. */
type P3 = [number, number, number];

const dot3 = (a: P3, b: P3): number => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
const add3 = (a: P3, b: P3, k = 1): P3 => [a[0] + k * b[0], a[1] + k * b[1], a[2] + k * b[2]];
const scale3 = (a: P3, k: number): P3 => [a[0] * k, a[1] * k, a[2] * k];
const len3 = (a: P3): number => Math.sqrt(dot3(a, a));

/**
 * The belt as `segments` + 1 orientations from the wall (s = 0, always 1) to the model (s = 1,
 * always q(α)), deformed by `untangle` ∈ [0, 1] (see the module comment).
 *
 * untangle = 0: the twisted belt s ↦ q(sα). Otherwise the path is the arc, through the two fixed
 * ends N = 1 and Q = q(α), of the circle cut from the sphere {w + u â + v b̂} by a plane that
 * contains the chord NQ and has been turned about it by `untangle`·180° towards b̂. At untangle = 1
 * it is the arc on the other side of the chord: the shortest arc when α > 360°, so the belt has
 * (720° − α) of twist the other way, and none at 720°.
 */
export function beltPath(axis: Vec3Like, alphaRad: number, untangle: number, segments = 48): Quaternion[] {
  if (!Number.isFinite(alphaRad)) throw new RangeError(`beltPath: α must be finite, got ${alphaRad}`);
  if (!(untangle >= 0 && untangle <= 1)) throw new RangeError(`beltPath: untangle must be in [0, 1], got ${untangle}`);
  if (!Number.isInteger(segments) || segments < 1) throw new RangeError(`beltPath: segments must be a positive integer, got ${segments}`);
  const a = Vec3.from(axis).normalize();
  const b = perpendicular(a);
  const toQuaternion = (p: P3): Quaternion =>
    new Quaternion(p[1] * a.x + p[2] * b.x, p[1] * a.y + p[2] * b.y, p[1] * a.z + p[2] * b.z, p[0]).normalize();
  const half = alphaRad / 2;
  const path: Quaternion[] = [];
  if (untangle === 0 || Math.abs(half) < 1e-12) {
    for (let i = 0; i <= segments; i++) path.push(doubleCoverQuaternion(a, (alphaRad * i) / segments));
    return path;
  }
  const N: P3 = [1, 0, 0];
  const Q: P3 = [Math.cos(half), Math.sin(half), 0];
  const midArc: P3 = [Math.cos(half / 2), Math.sin(half / 2), 0]; // the twisted path's middle, q(α/2)
  const M = scale3(add3(N, Q), 0.5); // middle of the chord
  const chord = add3(Q, N, -1);
  const h = len3(chord) / 2;
  // Chord direction; when Q = N (α = 720°) the chord has no direction: use the path's tangent at Q, −â.
  const c: P3 = h > 1e-12 ? scale3(chord, 1 / (2 * h)) : [0, Math.sign(-Math.sin(half / 2)) || -1, 0];
  // The twisted path bulges from the chord towards its middle point, in the (w, u) plane.
  let d0 = add3(midArc, M, -1);
  d0 = add3(d0, c, -dot3(d0, c));
  d0 = scale3(d0, 1 / len3(d0));
  const psi = untangle * Math.PI;
  const d: P3 = add3(scale3(d0, Math.cos(psi)), [0, 0, 1], Math.sin(psi)); // still ⊥ c: c has no v part
  const md = dot3(M, d);
  const centre = add3(M, d, -md); // the point of the plane {M + λc + μd} nearest the origin
  const r = Math.sqrt(Math.max(0, 1 - dot3(centre, centre)));
  const phiQ = Math.atan2(h, md); // N and Q sit at −phiQ and +phiQ, measured from the bulge direction d
  for (let i = 0; i <= segments; i++) {
    if (i === 0) {
      path.push(Quaternion.identity());
      continue;
    }
    if (i === segments) {
      path.push(doubleCoverQuaternion(a, alphaRad));
      continue;
    }
    const phi = phiQ * ((2 * i) / segments - 1);
    const p = add3(add3(centre, c, r * Math.sin(phi)), d, r * Math.cos(phi));
    path.push(toQuaternion(p));
  }
  return path;
}

/**
 * The total turning of a belt path in degrees: the sum of the angles between neighbouring
 * cross-sections (each step's rotation angle, `angleTo`). 360° per full twist for the twisted belt;
 * 0° for a flat one.
 */
export function beltTurningDeg(path: readonly Quaternion[]): number {
  let total = 0;
  for (let i = 1; i < path.length; i++) total += path[i - 1].angleTo(path[i]);
  return radToDeg(total);
}

/**
 * The belt's centre line for a path of orientations: the belt runs along its own local direction
 * `along` (rotated by each cross-section's orientation), as a real belt does, and a linear
 * correction makes it end exactly at `end` (from `start`). Returns one point per orientation.
 */
export function beltCentreLine(path: readonly Quaternion[], along: Vec3Like, start: Vec3Like, end: Vec3Like): Vec3[] {
  if (path.length < 2) throw new RangeError('beltCentreLine: the path needs at least two orientations');
  const n = path.length - 1;
  const length = Vec3.from(end).sub(start).length();
  const dir = Vec3.from(along).normalize();
  const raw: Vec3[] = [Vec3.from(start)];
  for (let i = 1; i <= n; i++) {
    // Midpoint rule: the step from i−1 to i follows the average of the two cross-sections' directions.
    const t = path[i - 1].rotate(dir).add(path[i].rotate(dir)).scale(length / (2 * n));
    raw.push(raw[i - 1].add(t));
  }
  const miss = Vec3.from(end).sub(raw[n]);
  return raw.map((p, i) => p.add(miss.scale(i / n)));
}
