/**
 * The state of the `hypersphere` demo (slides 56–58), as pure functions a unit test can call without a
 * browser. The view only draws what these return.
 *
 * The unit quaternions form the 3-sphere S³ of 4D. The demo draws it in 3D by the stereographic
 * projection **from −1** (`stereographic` in src/math): q = (v, w) ↦ v / (1 + w). So 1 is the centre,
 * the half turns (pure unit quaternions) are the unit sphere, rotations with w > 0 fill the unit ball,
 * those with w < 0 lie outside, and −1 is at infinity. The turn by α about â lands on tan(α/4)·â.
 *
 * - **q and −q** (one rotation, slides 56–57) land on opposite sides of the centre at distances r and
 *   1/r (`antipodalInverse`).
 * - **The path** of turning about â from 0° to 720° is q(α) = (sin(α/2) â, cos(α/2)), taken literally
 *   (α not reduced): a great circle through 1 and −1, which the projection draws as the line along â.
 *   The point runs out along +â to infinity at 360° (q = −1 = −q₀) and comes back from −â to the
 *   centre at 720° (q = q₀): a closed loop through the point at infinity.
 * - **Two keys a, b** (slide 58): SLERP follows the great arc of S³ between them, drawn as a circular
 *   arc; the straight chord of R⁴, (1 − t)a + t b, stays straight under the projection (it is a central
 *   projection from −1), and normalizing a chord point (NLERP) slides it along the ray from the centre
 *   onto the same arc. The two share their ends; in between they are different points of the arc,
 *   except at t = ½ where they meet by symmetry.
 *
 * @module
 */
import { CARDINAL_AXES } from '../axes';
import { Quaternion, Vec3, antipodalInverse, degToRad, lerp, nlerp, radToDeg, slerp, stereographic } from '../../math';
import { formatNumber, formatQuaternion, formatVector } from '../../notation/print';
import { readChoice, readNumberIn } from '../link-values';
import type { DemoStateModule, ParsedState } from '../types';
import { quote } from '../../notation/errors';

/** The largest angle the slider reaches: two full turns, where q is back at q₀. */
export const MAX_ANGLE_DEG = 720;

/** The axes offered for the turn (unit vectors; labels for the menu and the description). */
export const TURN_AXES = {
  ...CARDINAL_AXES,
  xy: { label: '(1, 1, 0)/√2', axis: new Vec3(1, 1, 0).normalize() },
} as const;

/** A key of `TURN_AXES`. */
export type TurnAxis = keyof typeof TURN_AXES;

/** Two key orientations a and b (slide 58); all have a·b > 0, so no shortest-path flip is needed. */
export interface KeyPair {
  readonly label: string;
  readonly a: Quaternion;
  readonly b: Quaternion;
}

const turn = (axis: Vec3, deg: number): Quaternion => Quaternion.fromAxisAngle(axis, degToRad(deg));

/** The key pairs on offer; `none` hides the interpolation. */
export const KEY_PAIRS = {
  // 220° about X is 140° about −X; w < 0 puts both keys outside the unit ball, where the picture is large.
  wide: { label: 'a = 220° about X, b = 220° about Z', a: turn(new Vec3(1, 0, 0), 220), b: turn(new Vec3(0, 0, 1), 220) },
  quarter: { label: 'a = 90° about X, b = 90° about Y', a: turn(new Vec3(1, 0, 0), 90), b: turn(new Vec3(0, 1, 0), 90) },
  tilted: { label: 'a = 60° about Y, b = 160° about (1, 0, 1)/√2', a: turn(new Vec3(0, 1, 0), 60), b: turn(new Vec3(1, 0, 1).normalize(), 160) },
} as const satisfies Record<string, KeyPair>;

/** A key pair's name, or `none`. */
export type KeysName = keyof typeof KEY_PAIRS | 'none';
const KEYS_NAMES = [...(Object.keys(KEY_PAIRS) as (keyof typeof KEY_PAIRS)[]), 'none'] as const;

/** What the model beside the projection shows: q of the angle slider, or SLERP / NLERP at t. */
export type ModelShows = 'q' | 'slerp' | 'nlerp';
const MODEL_SHOWS: readonly ModelShows[] = ['q', 'slerp', 'nlerp'];

/**
 * Which of the demo's two ideas it shows: `both` (its own page), `turn` (q and −q of one turn α, slide
 * 57: no keys, the model shows q) or `keys` (the interpolation between a and b, slide 58: no turn α,
 * no q and −q, the model shows SLERP or NLERP).
 */
export type Panels = 'both' | 'turn' | 'keys';
export const PANELS: readonly Panels[] = ['both', 'turn', 'keys'];

/** What a deep link can set. */
export interface HypersphereState {
  /** The turn α in degrees, 0…720. */
  readonly angleDeg: number;
  readonly axis: TurnAxis;
  readonly keys: KeysName;
  /** How far from a to b, 0…1. */
  readonly t: number;
  readonly model: ModelShows;
  readonly panels: Panels;
}

/** 120° to the left (about +Y), the wide keys at t = 0.25, the model showing q. */
export function defaultHypersphereState(): HypersphereState {
  return { angleDeg: 120, axis: 'y', keys: 'wide', t: 0.25, model: 'q', panels: 'both' };
}

/** Reads `angle` (0…720), `axis`, `keys`, `t` (0…1), `model` and `panels`; never throws. */
export function parseHypersphereState(query: Readonly<Record<string, string>>): ParsedState<HypersphereState> {
  const problems: string[] = [];
  const d = defaultHypersphereState();
  const panels = readChoice(query, 'panels', PANELS, problems) ?? d.panels;
  let keys = readChoice(query, 'keys', KEYS_NAMES, problems) ?? d.keys;
  let model = readChoice(query, 'model', MODEL_SHOWS, problems) ?? d.model;
  // One idea at a time: the turn alone has no keys; the keys alone need two and show SLERP or NLERP.
  if (panels === 'turn') {
    keys = 'none';
    model = 'q';
  } else if (panels === 'keys') {
    if (keys === 'none') {
      problems.push('panels="keys" needs two keys (keys="none" has none), so it shows the wide pair');
      keys = d.keys;
    }
    if (model === 'q') model = 'slerp';
  }
  if (model !== 'q' && keys === 'none') {
    problems.push(`model=${quote(model)} needs two keys (keys="none" has none), so the model shows q`);
    model = 'q';
  }
  const state: HypersphereState = {
    angleDeg: readNumberIn(query, 'angle', 0, MAX_ANGLE_DEG, problems) ?? d.angleDeg,
    axis: readChoice(query, 'axis', Object.keys(TURN_AXES) as TurnAxis[], problems) ?? d.axis,
    keys,
    t: readNumberIn(query, 't', 0, 1, problems) ?? d.t,
    model,
    panels,
  };
  return { state, problems };
}

/** The deep-link contract of the demo: defaults and reader. */
export const hypersphereState: DemoStateModule<HypersphereState> = { defaults: defaultHypersphereState, parse: parseHypersphereState };

/** q(α) = (sin(α/2) â, cos(α/2)) for `angleDeg` about `axis`, α not reduced: q(360°) = −1, q(720°) = 1. */
export function rotationAt(axis: TurnAxis, angleDeg: number): Quaternion {
  return Quaternion.fromAxisAngle(TURN_AXES[axis].axis, degToRad(angleDeg));
}

/** Where a point sits in the projection. */
export type Place = 'centre' | 'inside' | 'sphere' | 'outside' | 'infinity';

/** Within this many degrees of a multiple of 180° the readout snaps (the slider steps by 1°). */
const SNAP_DEG = 1e-6;
const near = (deg: number, target: number): boolean => Math.abs(deg - target) < SNAP_DEG;

/** Everything the readouts and the description say about the turn. */
export interface PoseReadout {
  readonly angleDeg: number;
  readonly q: Quaternion;
  readonly minus: Quaternion;
  /** Where q lands (null at infinity, i.e. q = −1). */
  readonly p: Vec3 | null;
  /** Where −q lands (null at infinity, i.e. −q = −1). */
  readonly pMinus: Vec3 | null;
  readonly place: Place;
  readonly placeMinus: Place;
  /** +1 when q = q₀ = 1, −1 when q = −q₀, 0 otherwise. */
  readonly sign: 1 | -1 | 0;
  /** One line, e.g. "q = −q₀ = −1: …". */
  readonly status: string;
}

function placeOf(p: Vec3 | null): Place {
  if (p === null) return 'infinity';
  const r = p.length();
  if (r < 1e-12) return 'centre';
  if (Math.abs(r - 1) < 1e-9) return 'sphere';
  return r < 1 ? 'inside' : 'outside';
}

/** The readout for the turn by `angleDeg` about `axis`. */
export function poseReadout(axis: TurnAxis, angleDeg: number): PoseReadout {
  if (!Number.isFinite(angleDeg)) throw new RangeError(`poseReadout: the angle must be a finite number of degrees, got ${angleDeg}`);
  const q = rotationAt(axis, angleDeg);
  const minus = q.neg();
  const a = TURN_AXES[axis].axis;
  // Exactly on the turns where q = ±1 the tiny sin(π) of floating point must not decide: snap.
  const atPlusOne = near(angleDeg, 0) || near(angleDeg, 720);
  const atMinusOne = near(angleDeg, 360);
  const p = atMinusOne ? null : atPlusOne ? Vec3.zero() : a.scale(Math.tan(degToRad(angleDeg) / 4));
  const pMinus = atPlusOne ? null : atMinusOne ? Vec3.zero() : antipodalInverse(p!);
  const sign = atPlusOne ? 1 : atMinusOne ? -1 : 0;
  let status: string;
  if (atMinusOne) status = 'q = −q₀ = −1: the model is back where it started, but q is the other quaternion of that rotation, at infinity';
  else if (near(angleDeg, 720)) status = 'q = q₀ = 1 again: after two full turns q is back at the centre';
  else if (atPlusOne) status = 'q = q₀ = 1: no turn yet, q is at the centre and −q = −1 at infinity';
  else if (near(angleDeg, 180) || near(angleDeg, 540)) status = 'q is a half turn, on the unit sphere; −q is the opposite point of the sphere';
  else status = `q ≠ ±q₀: the model is turned by ${formatNumber(angleDeg % 360, { digits: 1 })}° from the start`;
  return { angleDeg, q, minus, p, pMinus, place: placeOf(p), placeMinus: placeOf(pMinus), sign, status };
}

/**
 * The projected loop of turning about `axis` from 0° to 720°, as the pieces within `radius` of the
 * centre: out along +â (0° up to the angle where tan(α/4) = radius) and back from −â (to 720°). The
 * rest, around 360°, is beyond the drawing, through the point at infinity.
 */
export function pathRuns(axis: TurnAxis, radius: number, samples = 24): Vec3[][] {
  if (!(radius > 0)) throw new RangeError(`pathRuns: radius must be positive, got ${radius}`);
  const edgeDeg = radToDeg(4 * Math.atan(radius));
  const run = (fromDeg: number, toDeg: number): Vec3[] => {
    const out: Vec3[] = [];
    for (let i = 0; i <= samples; i++) {
      const deg = fromDeg + ((toDeg - fromDeg) * i) / samples;
      out.push(near(deg, 0) || near(deg, 720) ? Vec3.zero() : stereographic(rotationAt(axis, deg)));
    }
    return out;
  };
  return [run(0, edgeDeg), run(MAX_ANGLE_DEG - edgeDeg, MAX_ANGLE_DEG)];
}

/** SLERP and NLERP between two keys at t, and the chord point of R⁴ that NLERP normalizes. */
export interface InterpolationReadout {
  readonly t: number;
  readonly slerp: Quaternion;
  readonly nlerp: Quaternion;
  /** (1 − t)a + t b, not normalized: a point inside S³. */
  readonly chord: Quaternion;
  readonly pSlerp: Vec3;
  readonly pNlerp: Vec3;
  readonly pChord: Vec3;
  /** The rotation angle from a of each, degrees. */
  readonly slerpTurnDeg: number;
  readonly nlerpTurnDeg: number;
  /** From a to b, degrees (twice the 4D angle Ω between them). */
  readonly totalDeg: number;
  /** The rotation angle between SLERP(t) and NLERP(t), degrees: 0 at t = 0, ½ and 1. */
  readonly gapDeg: number;
}

/** The interpolation readout for `pair` at `t`. */
export function interpolationAt(pair: KeyPair, t: number): InterpolationReadout {
  const s = slerp(pair.a, pair.b, t);
  const n = nlerp(pair.a, pair.b, t);
  const c = lerp(pair.a, pair.b, t);
  return {
    t,
    slerp: s,
    nlerp: n,
    chord: c,
    pSlerp: stereographic(s),
    pNlerp: stereographic(n),
    pChord: stereographic(c),
    slerpTurnDeg: radToDeg(pair.a.angleTo(s)),
    nlerpTurnDeg: radToDeg(pair.a.angleTo(n)),
    totalDeg: radToDeg(pair.a.angleTo(pair.b)),
    gapDeg: radToDeg(s.angleTo(n)),
  };
}

/** The projected SLERP arc from a to b (`segments` + 1 points). */
export function arcPoints(pair: KeyPair, segments = 48): Vec3[] {
  return Array.from({ length: segments + 1 }, (_, i) => stereographic(slerp(pair.a, pair.b, i / segments)));
}

/** The projected chord of R⁴ from a to b (`segments` + 1 points; it is a straight segment). */
export function chordPoints(pair: KeyPair, segments = 8): Vec3[] {
  return Array.from({ length: segments + 1 }, (_, i) => stereographic(lerp(pair.a, pair.b, i / segments)));
}

/** The quaternion the model shows. */
export function modelQuaternion(state: Pick<HypersphereState, 'axis' | 'angleDeg' | 'keys' | 't' | 'model'>): Quaternion {
  if (state.model === 'q' || state.keys === 'none') return rotationAt(state.axis, state.angleDeg);
  const r = interpolationAt(KEY_PAIRS[state.keys], state.t);
  return state.model === 'slerp' ? r.slerp : r.nlerp;
}

const q4 = (q: Quaternion): string => formatQuaternion(q, { digits: 4 });
const v3 = (p: Vec3): string => formatVector(p, { digits: 3 });
const deg1 = (v: number): string => `${formatNumber(v, { digits: 1 })}°`;

function whereText(p: Vec3 | null, place: Place): string {
  switch (place) {
    case 'infinity':
      return 'at infinity (it is −1, the pole of the projection)';
    case 'centre':
      return 'at the centre';
    case 'sphere':
      return `on the unit sphere, at ${v3(p!)}`;
    case 'inside':
      return `inside the unit ball, at ${v3(p!)}, ${formatNumber(p!.length(), { digits: 3 })} from the centre`;
    default:
      return `outside the unit ball, at ${v3(p!)}, ${formatNumber(p!.length(), { digits: 3 })} from the centre`;
  }
}

/** The text description of the figure for `state` (screen readers and print): it states the current values. */
export function describeHypersphere(state: HypersphereState): string {
  const r = poseReadout(state.axis, state.angleDeg);
  const parts = [
    'Unit quaternions are points of a 3-sphere in 4D, drawn here by stereographic projection from −1: 1 is the centre, the half turns form the faint unit sphere, −1 is at infinity, and the turn by α about â lands on tan(α/4)·â. The coloured lines through the centre are the turns about X, Y and Z.',
    `The turn is α = ${deg1(state.angleDeg)} about ${TURN_AXES[state.axis].label}: q = ${q4(r.q)} is ${whereText(r.p, r.place)}; −q = ${q4(r.minus)}, the same rotation, is ${whereText(r.pMinus, r.placeMinus)}.`,
    `${r.status}.`,
    'Turning from 0° to 720° moves q along the axis line: out along +â to infinity at 360°, where q = −1, and back in from the other side to 1 at 720°.',
  ];
  // The keys alone (slide 58): the turn α, q and −q are not drawn.
  if (state.panels === 'keys') parts.splice(1);
  if (state.keys !== 'none') {
    const pair = KEY_PAIRS[state.keys];
    const i = interpolationAt(pair, state.t);
    parts.push(
      `Keys: ${pair.label}, ${deg1(i.totalDeg)} apart. At t = ${formatNumber(state.t, { digits: 2 })}, SLERP (on the arc) is ${q4(i.slerp)}, turned ${deg1(i.slerpTurnDeg)} from a; NLERP (the straight 4D chord's point, normalized onto the same arc) is ${q4(i.nlerp)}, turned ${deg1(i.nlerpTurnDeg)} from a; they are ${deg1(i.gapDeg)} apart.`,
      'Both start at a and end at b; in between they are different points of the same arc, NLERP behind SLERP before t = 0.5 and ahead after it, and they meet only at t = 0.5.',
    );
  }
  const shown = modelQuaternion(state);
  parts.push(`The model shows ${state.model === 'q' || state.keys === 'none' ? 'q' : state.model === 'slerp' ? 'SLERP at t' : 'NLERP at t'}: ${q4(shown)}.`);
  return parts.join(' ');
}
