import { describe } from './format.ts';
import { Quaternion as QuaternionImport, type QuaternionLike } from './quaternion.ts';
import { rangeFactor as rangeFactorImport } from './vec3.ts';

// Module-local aliases of the imports used in hot paths. Vitest's module runner (Vite SSR) and
// CommonJS interop reach an imported binding through a getter on an exports object on every use,
// which costs more than the arithmetic here; a local const is read once. Native ES modules and
// bundles (the site build) are unaffected either way.
type Quaternion = QuaternionImport;
const Quaternion = QuaternionImport;
const rangeFactor = rangeFactorImport;

/**
 * Interpolating rotations (slide 58): treat unit quaternions as 4D unit
 * vectors. LERP loses normality, NLERP renormalizes (right path, uneven
 * speed), SLERP follows the great arc at constant angular speed. All take the
 * shortest path by default: "flip 2nd quaternion first, if this makes them
 * closer" (slide 58).
 *
 * @module
 */

/** Options of `slerp` and `nlerp`. */
export interface InterpolationOptions {
  /**
   * Flip `b` to −b when that makes it closer to `a` (4D dot product < 0), so
   * that the path is the shorter of the two (slide 58). Default true. False
   * follows the given signs (Unreal's `FastSlerpFullPath`, slide 73).
   */
  shortestPath?: boolean;
}

function checkT(t: number, where: string): void {
  if (typeof t !== 'number' || t - t !== 0) {
    throw new (typeof t === 'number' ? RangeError : TypeError)(`${where}: t must be a finite number, got ${describe(t)}`);
  }
}

/**
 * Plain 4D linear interpolation (1 − t)·a + t·b, without renormalization: the
 * result is shorter than 1 in between ("loss of normality", slide 58). Any
 * finite t; t = 0 and t = 1 give a and b exactly.
 */
export function lerp(a: QuaternionLike, b: QuaternionLike, t: number): Quaternion {
  checkT(t, 'lerp');
  const s = 1 - t;
  return new Quaternion(s * a.x + t * b.x, s * a.y + t * b.y, s * a.z + t * b.z, s * a.w + t * b.w);
}

/**
 * Normalized linear interpolation (NLERP, slide 58): lerp, then normalize.
 * Same path as slerp, but the angular speed is not constant (faster in the
 * middle); at t = ½ it equals slerp. `RangeError` if the lerp passes through
 * 0 (b = −a with `shortestPath: false`).
 */
export function nlerp(a: QuaternionLike, b: QuaternionLike, t: number, options?: InterpolationOptions): Quaternion {
  checkT(t, 'nlerp');
  const flip = (options === undefined || options.shortestPath !== false) && a.x * b.x + a.y * b.y + a.z * b.z + a.w * b.w < 0;
  const s = 1 - t;
  const u = flip ? -t : t;
  const x = s * a.x + u * b.x, y = s * a.y + u * b.y, z = s * a.z + u * b.z, w = s * a.w + u * b.w;
  const n2 = x * x + y * y + z * z + w * w;
  if (!(n2 > 0)) {
    throw new RangeError('nlerp: the interpolated quaternion is 0 (a and b are opposite), so it has no direction');
  }
  const n = Math.sqrt(n2);
  return new Quaternion(x / n, y / n, z / n, w / n);
}

/**
 * Spherical linear interpolation (SLERP, slide 58) of unit quaternions: the
 * great arc from a (t = 0) to b (t = 1) at constant angular speed; any
 * finite t extrapolates along the same arc. The arc's half-angle comes from
 * atan2(|a − b|, |a + b|), so nearly equal inputs are handled exactly, with
 * no switch to plain lerp, and so are nearly opposite ones on the long way.
 * With `shortestPath` (default) b is flipped when a·b < 0. For b = −a
 * without `shortestPath`, the arc (a full turn) goes through a·k.
 */
export function slerp(a: QuaternionLike, b: QuaternionLike, t: number, options?: InterpolationOptions): Quaternion {
  return slerpInto(new Quaternion(), a, b, t, options === undefined || options.shortestPath !== false);
}

/** out = slerp(a, b, t) (see `slerp`); `shortestPath` is true unless `false` is passed. `out` may alias a or b. */
export function slerpInto<T extends Quaternion>(
  out: T,
  a: QuaternionLike,
  b: QuaternionLike,
  t: number,
  shortestPath?: boolean,
): T {
  // The common case (0 ≤ t ≤ 1, a ≠ b, the shorter arc) is kept under the engine's inlining
  // limit; `slerpGeneralInto` handles the rest with the same formulas.
  const ax = a.x, ay = a.y, az = a.z, aw = a.w;
  // −b is the same rotation; use it when it is closer to a (slide 58).
  const sg = shortestPath !== false && ax * b.x + ay * b.y + az * b.z + aw * b.w < 0 ? -1 : 1;
  const bx = sg * b.x, by = sg * b.y, bz = sg * b.z, bw = sg * b.w;
  const dx = bx - ax, dy = by - ay, dz = bz - az, dw = bw - aw;
  const d2 = dx * dx + dy * dy + dz * dz + dw * dw; // |b − a|², at most 2 on the shorter arc
  if (!(d2 > 0 && d2 <= 2 && t >= 0 && t <= 1)) return slerpGeneralInto(out, a, b, t, sg);
  return slerpShortInto(out, ax, ay, az, aw, bx, by, bz, bw, d2, t);
}

/**
 * The shorter arc (|b − a|² ≤ 2) from unit a to unit b. Everything comes from
 * d² = |b − a|², computed from differences (no cancellation, unlike 1 − (a·b)²):
 * cos(phi) = 1 − d²/2 and sin(phi) = √(d²·(1 − d²/4)), so phi = atan2(sin, cos)
 * is exact also for nearly equal inputs (no acos, no switch to lerp).
 */
function slerpShortInto<T extends Quaternion>(
  out: T,
  ax: number, ay: number, az: number, aw: number,
  bx: number, by: number, bz: number, bw: number,
  d2: number, t: number,
): T {
  const sinPhi = Math.sqrt(d2 * (1 - 0.25 * d2));
  const phi = Math.atan2(sinPhi, 1 - 0.5 * d2);
  const k = 1 / sinPhi;
  const ka = Math.sin((1 - t) * phi) * k;
  const kb = Math.sin(t * phi) * k;
  out.x = ka * ax + kb * bx;
  out.y = ka * ay + kb * by;
  out.z = ka * az + kb * bz;
  out.w = ka * aw + kb * bw;
  return out;
}

/** What `slerpInto` leaves out of its common path: a = b exactly, extrapolation, the long way, bad t. */
function slerpGeneralInto<T extends Quaternion>(out: T, a: QuaternionLike, b: QuaternionLike, t: number, sg: number): T {
  checkT(t, 'slerp');
  const ax = a.x, ay = a.y, az = a.z, aw = a.w;
  const bx = sg * b.x, by = sg * b.y, bz = sg * b.z, bw = sg * b.w;
  if (ax === bx && ay === by && az === bz && aw === bw) {
    // a = b exactly: every t gives a.
    out.x = ax; out.y = ay; out.z = az; out.w = aw;
    return out;
  }
  const dx = bx - ax, dy = by - ay, dz = bz - az, dw = bw - aw;
  const d2 = dx * dx + dy * dy + dz * dz + dw * dw;
  if (!(d2 <= 2)) return slerpLongWayInto(out, a, b, t, sg);
  if (!(d2 > 1e-300)) {
    // a and b differ by less than 1e-150 (|b − a|² may even underflow to 0): the arc is straight
    // to far below rounding, so the lerp is exact.
    const s = 1 - t;
    out.x = s * ax + t * bx; out.y = s * ay + t * by; out.z = s * az + t * bz; out.w = s * aw + t * bw;
    return renormalize(out);
  }
  // Extrapolating, the weights grow (3 and −2 at t = −2) and so does rounding: renormalize.
  return renormalize(slerpShortInto(out, ax, ay, az, aw, bx, by, bz, bw, d2, t));
}

function renormalize<T extends Quaternion>(q: T): T {
  const n = Math.sqrt(q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w);
  q.x /= n; q.y /= n; q.z /= n; q.w /= n;
  return q;
}

/**
 * The long way (phi > π/2, only without the shortest path): sin(phi) may be tiny, so instead walk
 * the circle cos(t·phi)·a + sin(t·phi)·p with p the unit direction of b's part perpendicular to a.
 * Kept apart from `slerpInto` so that its common path stays small enough to inline.
 */
function slerpLongWayInto<T extends Quaternion>(out: T, a: QuaternionLike, b: QuaternionLike, t: number, sg: number): T {
  const ax = a.x, ay = a.y, az = a.z, aw = a.w;
  const bx = sg * b.x, by = sg * b.y, bz = sg * b.z, bw = sg * b.w;
  const dx = bx - ax, dy = by - ay, dz = bz - az, dw = bw - aw;
  const sx = ax + bx, sy = ay + by, sz = az + bz, sw = aw + bw;
  const d2 = dx * dx + dy * dy + dz * dz + dw * dw; // |b − a|²
  const s2 = sx * sx + sy * sy + sz * sz + sw * sw; // |b + a|², computed directly: it may be tiny
  const phi = 2 * Math.atan2(Math.sqrt(d2), Math.sqrt(s2));
  const c = (s2 - d2) / (s2 + d2); // cos(phi) = a·b for unit a, b
  let px = bx - c * ax, py = by - c * ay, pz = bz - c * az, pw = bw - c * aw;
  // Second Gram–Schmidt pass: for nearly opposite a and b, p is tiny and the first pass leaves a
  // relatively large component along a ("twice is enough").
  const pa = px * ax + py * ay + pz * az + pw * aw;
  px -= pa * ax; py -= pa * ay; pz -= pa * az; pw -= pa * aw;
  const f = rangeFactor(px, py, pz, pw); // p may be tiny enough for its squares to underflow
  px *= f; py *= f; pz *= f; pw *= f;
  let pn = Math.sqrt(px * px + py * py + pz * pz + pw * pw);
  if (!(pn > 1e-300)) {
    // b = −a: every great circle through a joins them; take the one through a·k (perpendicular to a).
    px = ay; py = -ax; pz = aw; pw = -az;
    pn = Math.sqrt(px * px + py * py + pz * pz + pw * pw);
  }
  const ct = Math.cos(t * phi), st = Math.sin(t * phi) / pn;
  out.x = ct * ax + st * px;
  out.y = ct * ay + st * py;
  out.z = ct * az + st * pz;
  out.w = ct * aw + st * pw;
  return out;
}

/**
 * The rotation angle in radians that slerp sweeps from a (t = 0) to b
 * (t = 1): in [0, π] with `shortestPath` (default; equals `a.angleTo(b)`), in
 * [0, 2π] without. Slerp at t has turned by t times this angle from a.
 */
export function slerpAngle(a: QuaternionLike, b: QuaternionLike, options?: InterpolationOptions): number {
  const dx = a.x - b.x, dy = a.y - b.y, dz = a.z - b.z, dw = a.w - b.w;
  const sx = a.x + b.x, sy = a.y + b.y, sz = a.z + b.z, sw = a.w + b.w;
  let dn = Math.sqrt(dx * dx + dy * dy + dz * dz + dw * dw);
  let sn = Math.sqrt(sx * sx + sy * sy + sz * sz + sw * sw);
  if ((options === undefined || options.shortestPath !== false) && a.x * b.x + a.y * b.y + a.z * b.z + a.w * b.w < 0) {
    const tmp = dn; dn = sn; sn = tmp; // −b is closer: |a − (−b)| = |a + b|
  }
  // The 4D arc is 2·atan2(dn, sn); the rotation angle is twice the 4D arc (slide 55: half angles).
  return 4 * Math.atan2(dn, sn);
}
