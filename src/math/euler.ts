import { rangeFactor as rangeFactorImport } from './vec3.ts';

// Module-local aliases of the imports used in hot paths. Vitest's module runner (Vite SSR) and
// CommonJS interop reach an imported binding through a getter on an exports object on every use,
// which costs more than the arithmetic here; a local const is read once. Native ES modules and
// bundles (the site build) are unaffected either way.
const rangeFactor = rangeFactorImport;

/**
 * Euler angles: three angles about three axes in a named sequence (slides 62,
 * 69, 72–73). Names follow SciPy's `Rotation.from_euler` (DESIGN.md):
 *
 * - upper case is **intrinsic** (each turn about the axes of the already
 *   turned frame): `'XYZ'` with angles [a, b, c] is Rx(a)·Ry(b)·Rz(c), the
 *   same as three.js `Euler(a, b, c, 'XYZ')`;
 * - lower case is **extrinsic** (each turn about the fixed world axes, first
 *   angle first): `'xyz'` with [a, b, c] is Rz(c)·Ry(b)·Rx(a).
 *
 * 6 Tait–Bryan sequences (three different axes, e.g. `'XYZ'`) and 6 proper
 * Euler sequences (first axis repeated, e.g. `'ZXZ'`), each intrinsic or
 * extrinsic: 24 in all.
 *
 * This file holds the sequence helpers and the numeric cores; the user-facing
 * API is `Quaternion.fromEuler` / `Quaternion.toEuler`.
 *
 * @module
 */

/** Intrinsic Euler sequences (upper case, SciPy): 'XYZ' = Rx·Ry·Rz. */
export type IntrinsicEulerSequence =
  | 'XYZ' | 'XZY' | 'YXZ' | 'YZX' | 'ZXY' | 'ZYX'
  | 'XYX' | 'XZX' | 'YXY' | 'YZY' | 'ZXZ' | 'ZYZ';

/** Extrinsic Euler sequences (lower case, SciPy): 'xyz' = Rz·Ry·Rx (x applied first). */
export type ExtrinsicEulerSequence =
  | 'xyz' | 'xzy' | 'yxz' | 'yzx' | 'zxy' | 'zyx'
  | 'xyx' | 'xzx' | 'yxy' | 'yzy' | 'zxz' | 'zyz';

/** Any of the 24 SciPy-style Euler sequences. */
export type EulerSequence = IntrinsicEulerSequence | ExtrinsicEulerSequence;

/** All 24 sequences: 12 intrinsic (Tait–Bryan then proper), then the same 12 extrinsic. */
export const EULER_SEQUENCES: readonly EulerSequence[] = Object.freeze([
  'XYZ', 'XZY', 'YXZ', 'YZX', 'ZXY', 'ZYX',
  'XYX', 'XZX', 'YXY', 'YZY', 'ZXZ', 'ZYZ',
  'xyz', 'xzy', 'yxz', 'yzx', 'zxy', 'zyx',
  'xyx', 'xzx', 'yxy', 'yzy', 'zxz', 'zyz',
] as const);

/** Three angles in radians, in the order of the sequence's letters. */
export type EulerAngles = [number, number, number];

/** The result of `Quaternion.toEuler`. */
export interface EulerResult {
  /**
   * The angles in radians, in the order of the sequence's letters. First and
   * third in (−π, π]; middle in [−π/2, π/2] (Tait–Bryan) or [0, π] (proper).
   */
  angles: EulerAngles;
  /**
   * True when the middle angle is within `GIMBAL_LOCK_TOLERANCE_RAD` of its
   * singular value (±π/2 for Tait–Bryan, 0 or π for proper Euler): the first
   * and third axes (nearly) coincide, so only their sum or difference is
   * determined (gimbal lock, slide 62). The angles still reproduce the rotation.
   */
  gimbalLock: boolean;
}

/** How close (radians) the middle angle must be to its singular value to report gimbal lock (SciPy uses 1e-7). */
export const GIMBAL_LOCK_TOLERANCE_RAD = 1e-7;

/**
 * Below this ratio of the two half-angle magnitudes the rotation is at the
 * singularity to rounding: the third angle is then set to 0 (SciPy's
 * convention) and the first carries the whole turn. Setting it to 0 moves the
 * quaternion by at most 2× this ratio, i.e. within rounding; `fromEuler` at an
 * exact ±π/2 (or 0, π) middle angle gives ratios up to 2^-52 ≈ 2.2e-16.
 */
const EXACT_LOCK_RATIO = 3e-16;

/** Parsed form of a sequence, precomputed for all 24. */
interface SequenceInfo {
  /** Axes (0 = x, 1 = y, 2 = z) of q = e_p(α)·e_q(β)·e_r(γ) where (α, β, γ) are `angles[a0], angles[1], angles[a2]`. */
  readonly p: number;
  readonly q: number;
  readonly r: number;
  /** True for proper Euler (first axis = third axis). */
  readonly proper: boolean;
  /** True for intrinsic (upper case). */
  readonly intrinsic: boolean;
  /** Parity ε of (p, q, r) (Tait–Bryan) or (p, q, third axis) (proper): +1 even, −1 odd. */
  readonly parity: number;
  /** The axis not used by a proper sequence (unused for Tait–Bryan). */
  readonly m: number;
}

/** Parity of the permutation (a, b, third axis) of (0, 1, 2): +1 for (0,1,2), (1,2,0), (2,0,1), else −1. */
function parity(a: number, b: number): number {
  return (b - a + 3) % 3 === 1 ? 1 : -1;
}

/**
 * The 24 parsed sequences in a flat array indexed by `27·extrinsic + 9·a + 3·b + c` (a, b, c the
 * axis indices of the three letters); `undefined` for the 30 impossible combinations. Decoding
 * three char codes and one array load is much cheaper than a keyed lookup in a 24-key object
 * (which V8 keeps as a hash table).
 */
const TABLE: ReadonlyArray<SequenceInfo | undefined> = (() => {
  const table: Array<SequenceInfo | undefined> = new Array(54).fill(undefined);
  for (const seq of EULER_SEQUENCES) {
    const intrinsic = seq === seq.toUpperCase();
    const [a, b, c] = [0, 1, 2].map((n) => (seq.charCodeAt(n) | 32) - 120);
    // Extrinsic 'abc' with [α, β, γ] is Rc(γ)·Rb(β)·Ra(α): intrinsic 'CBA' with the angles reversed.
    const [p, q, r] = intrinsic ? [a, b, c] : [c, b, a];
    const proper = p === r;
    const m = 3 - p - q;
    table[(intrinsic ? 0 : 27) + 9 * a + 3 * b + c] = Object.freeze({ p, q, r, proper, intrinsic, parity: parity(p, q), m });
  }
  return table;
})();

// A program usually converts with one sequence over and over: remember the last one parsed.
let lastSeq: unknown = undefined;
let lastInfo: SequenceInfo | undefined = undefined;

/** The parsed sequence, or undefined when `seq` is not one of the 24. */
function lookup(seq: unknown): SequenceInfo | undefined {
  if (seq === lastSeq) return lastInfo;
  const s = decode(seq);
  if (s !== undefined) {
    lastSeq = seq;
    lastInfo = s;
  }
  return s;
}

function decode(seq: unknown): SequenceInfo | undefined {
  if (typeof seq !== 'string' || seq.length !== 3) return undefined;
  const c0 = seq.charCodeAt(0), c1 = seq.charCodeAt(1), c2 = seq.charCodeAt(2);
  const lower = c0 >= 120;
  // All upper case (X Y Z = 88..90) or all lower case (x y z = 120..122).
  const base = lower ? 120 : 88;
  const a = c0 - base, b = c1 - base, c = c2 - base;
  if (!(a >= 0 && a <= 2 && b >= 0 && b <= 2 && c >= 0 && c <= 2)) return undefined;
  return TABLE[(lower ? 27 : 0) + 9 * a + 3 * b + c];
}

function info(seq: string): SequenceInfo {
  const s = lookup(seq);
  if (s === undefined) {
    throw new RangeError(
      `Unknown Euler sequence ${JSON.stringify(seq)}: expected three axis letters such as 'XYZ' (intrinsic, upper case) ` +
        `or 'zxz' (extrinsic, lower case), no letter twice in a row and not mixing cases`,
    );
  }
  return s;
}

/** True when `seq` is one of the 24 sequences in `EULER_SEQUENCES`. */
export function isEulerSequence(seq: unknown): seq is EulerSequence {
  return lookup(seq) !== undefined;
}

/** True for a proper Euler sequence (first axis repeated as third, e.g. 'ZXZ'); false for Tait–Bryan ('XYZ'). */
export function isProperEuler(seq: EulerSequence): boolean {
  return info(seq).proper;
}

/** True for an intrinsic (upper-case) sequence. */
export function isIntrinsic(seq: EulerSequence): boolean {
  return info(seq).intrinsic;
}

/**
 * The singular value of the middle angle for `seq` (where gimbal lock
 * happens): π/2 for Tait–Bryan (also −π/2), 0 for proper Euler (also π).
 */
export function gimbalLockMiddleAngle(seq: EulerSequence): number {
  return info(seq).proper ? 0 : Math.PI / 2;
}

/** Writable quaternion components, the shape the numeric cores read and write. */
export interface QuatOut {
  x: number;
  y: number;
  z: number;
  w: number;
}

/**
 * out = the quaternion of the Euler angles `angles` (radians, in the order of
 * the letters) in `seq`, in closed form: the product of three axis–angle
 * quaternions (slides 54–55), expanded. Returns `out`. Internal core of
 * `Quaternion.fromEuler`; `RangeError` for an unknown sequence or a
 * non-finite angle, `TypeError` unless three angles.
 */
export function eulerToQuatInto<T extends QuatOut>(out: T, angles: ArrayLike<number>, seq: EulerSequence): T {
  const s = lookup(seq);
  if (s === undefined || angles == null || angles.length !== 3) return badEulerInput(angles, seq);
  // The angles are read by the helpers rather than passed as numbers (a call that is not inlined
  // would box each number); each helper is small enough for the engine to inline.
  return s.proper ? properEulerInto(out, angles, s) : taitBryanInto(out, angles, s);
}

/** Tait–Bryan: (ca + sa e_p)(cb + sb e_q)(cc + sc e_r) with e_p e_q = ε e_r, expanded. */
function taitBryanInto<T extends QuatOut>(out: T, angles: ArrayLike<number>, s: SequenceInfo): T {
  const a0 = angles[0], a1 = angles[1], a2 = angles[2];
  // Intrinsic form q = e_p(α) e_q(β) e_r(γ); an extrinsic sequence lists the same angles reversed.
  const ha = 0.5 * (s.intrinsic ? a0 : a2), hb = 0.5 * a1, hc = 0.5 * (s.intrinsic ? a2 : a0);
  const ca = Math.cos(ha), sa = Math.sin(ha);
  const cb = Math.cos(hb), sb = Math.sin(hb);
  const cc = Math.cos(hc), sc = Math.sin(hc);
  const e = s.parity;
  const cacb = ca * cb, sasb = sa * sb, casb = ca * sb, sacb = sa * cb;
  const vp = sacb * cc + e * casb * sc;
  const vq = casb * cc - e * sacb * sc;
  const vr = cacb * sc + e * sasb * cc;
  const w = cacb * cc - e * sasb * sc;
  // w involves all six sines and cosines: it is NaN exactly when an angle is not finite (or not a number).
  if (w - w !== 0) return badEulerInput(angles, 'XYZ');
  return placeInto(out, s, vp, vq, vr, w);
}

/**
 * Proper Euler: (ca + sa e_p)(cb + sb e_q)(cc + sc e_p) = cb·cos Σ + cb·sin Σ e_p + sb·cos Δ e_q + ε sb·sin Δ e_m,
 * with Σ = (α + γ)/2, Δ = (α − γ)/2 and e_m the third axis: 4 trigonometric calls instead of 6.
 */
function properEulerInto<T extends QuatOut>(out: T, angles: ArrayLike<number>, s: SequenceInfo): T {
  const a0 = angles[0], a1 = angles[1], a2 = angles[2];
  const alpha = s.intrinsic ? a0 : a2, gamma = s.intrinsic ? a2 : a0;
  const hb = 0.5 * a1, sum = 0.5 * (alpha + gamma), dif = 0.5 * (alpha - gamma);
  const cb = Math.cos(hb), sb = Math.sin(hb);
  const vp = cb * Math.sin(sum);
  const vq = sb * Math.cos(dif);
  const vm = s.parity * sb * Math.sin(dif);
  const w = cb * Math.cos(sum);
  // w is NaN exactly when an angle is not finite (cos of ±∞ or of NaN is NaN; so is ∞ − ∞).
  if (w - w !== 0 || vq - vq !== 0) return badEulerInput(angles, 'XYZ');
  return placeInto(out, s, vp, vq, vm, w);
}

/** Writes the vector parts found along the sequence's axes p, q and the third axis into x, y, z, and w. */
function placeInto<T extends QuatOut>(out: T, s: SequenceInfo, vp: number, vq: number, vThird: number, w: number): T {
  const p = s.p, q = s.q;
  out.w = w;
  out.x = p === 0 ? vp : q === 0 ? vq : vThird;
  out.y = p === 1 ? vp : q === 1 ? vq : vThird;
  out.z = p === 2 ? vp : q === 2 ? vq : vThird;
  return out;
}

/** Throws the error that says what is wrong with the input of `fromEuler` (kept apart so the hot path stays small). */
function badEulerInput(angles: ArrayLike<number>, seq: string): never {
  info(seq); // throws for an unknown sequence
  if (angles == null || angles.length !== 3) {
    throw new TypeError(`Quaternion.fromEuler: expected three angles [a, b, c] in radians, got ${describeAngles(angles)}`);
  }
  throw new RangeError(`Quaternion.fromEuler: angles must be finite numbers (radians), got [${angles[0]}, ${angles[1]}, ${angles[2]}]`);
}

function describeAngles(v: unknown): string {
  if (v == null) return String(v);
  if (Array.isArray(v)) return `an array of length ${v.length}`;
  return typeof v;
}

function wrapPi(a: number): number {
  // Into (−π, π]; inputs are within (−3π, 3π).
  if (a > Math.PI) return a - 2 * Math.PI;
  if (a <= -Math.PI) return a + 2 * Math.PI;
  return a;
}

/**
 * The Euler angles of the rotation q (any non-zero scale) in `seq`, directly
 * from the quaternion (Bernardes & Viollet 2022, "Quaternion to Euler angles
 * conversion: a direct, general and computationally efficient method", the
 * algorithm SciPy uses): the middle angle from `atan2` of two `hypot`s, never
 * `acos`/`asin`, so it is exact near gimbal lock too. `RangeError` for a zero
 * or non-finite quaternion.
 */
export function quatToEuler(q: Readonly<QuatOut>, seq: EulerSequence): EulerResult {
  const s = info(seq);
  // The algorithm is stated for extrinsic sequences (i, j, k); an intrinsic
  // 'PQR' is the extrinsic 'rqp' with the angles reversed.
  // In both cases the extrinsic letters are (r, q, p) of the intrinsic form q = e_p·e_q·e_r.
  const i = s.r;
  const j = s.q;
  const k = s.p;
  const reversed = s.intrinsic;
  // Only the direction of q matters: rescale tiny or huge quaternions exactly first.
  const f = rangeFactor(q.x, q.y, q.z, q.w);
  const qx = q.x * f, qy = q.y * f, qz = q.z * f, qw = q.w * f;
  const qi = i === 0 ? qx : i === 1 ? qy : qz;
  const qj = j === 0 ? qx : j === 1 ? qy : qz;
  let a: number, b: number, c: number, d: number, sign: number;
  if (s.proper) {
    const m = 3 - i - j;
    sign = parity(i, j);
    const qm = m === 0 ? qx : m === 1 ? qy : qz;
    a = qw; b = qi; c = qj; d = sign * qm;
  } else {
    sign = parity(i, j);
    const qk = k === 0 ? qx : k === 1 ? qy : qz;
    // Rotating the frame by 45° about j turns a Tait–Bryan sequence into a proper one (paper, §3).
    a = qw - qj; b = qi + sign * qk; c = qj + qw; d = sign * qk - qi;
  }
  const hab = Math.sqrt(a * a + b * b);
  const hcd = Math.sqrt(c * c + d * d);
  if (!(hab + hcd > 0 && hab + hcd < Infinity)) {
    throw new RangeError(`Quaternion.toEuler: the quaternion must be finite and non-zero, got (${q.x}, ${q.y}, ${q.z}, ${q.w})`);
  }
  const mid = 2 * Math.atan2(hcd, hab); // in [0, π]
  const halfSum = Math.atan2(b, a);
  const halfDiff = Math.atan2(d, c);
  const thirdSign = s.proper ? 1 : sign;
  let e0: number, e2: number;
  if (hcd <= EXACT_LOCK_RATIO * hab) {
    // Middle (raw) angle 0: only the half sum is determined. Put it all on the user's first angle.
    if (reversed) { e0 = 0; e2 = thirdSign * 2 * halfSum; } else { e0 = 2 * halfSum; e2 = 0; }
  } else if (hab <= EXACT_LOCK_RATIO * hcd) {
    // Middle (raw) angle π: only the half difference is determined.
    if (reversed) { e0 = 0; e2 = thirdSign * 2 * halfDiff; } else { e0 = -2 * halfDiff; e2 = 0; }
  } else {
    e0 = halfSum - halfDiff;
    e2 = thirdSign * (halfSum + halfDiff);
  }
  const gimbalLock = mid <= GIMBAL_LOCK_TOLERANCE_RAD || Math.PI - mid <= GIMBAL_LOCK_TOLERANCE_RAD;
  const e1 = s.proper ? mid : mid - Math.PI / 2;
  e0 = wrapPi(e0);
  e2 = wrapPi(e2);
  return { angles: reversed ? [e2, e1, e0] : [e0, e1, e2], gimbalLock };
}
