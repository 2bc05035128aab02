import { describe } from './format';
import { Quaternion, type QuaternionLike } from './quaternion';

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
 * no switch to plain lerp. With `shortestPath` (default) b is flipped when
 * a·b < 0. For b = −a without `shortestPath`, the arc (a full turn) goes
 * through a quaternion perpendicular to a.
 */
export function slerp(a: QuaternionLike, b: QuaternionLike, t: number, options?: InterpolationOptions): Quaternion {
  return slerpInto(new Quaternion(), a, b, t, options === undefined || options.shortestPath !== false);
}

/** out = slerp(a, b, t) (see `slerp`); `shortestPath` defaults to true. `out` may alias a or b. */
export function slerpInto<T extends Quaternion>(
  out: T,
  a: QuaternionLike,
  b: QuaternionLike,
  t: number,
  shortestPath = true,
): T {
  if (t - t !== 0) checkT(t, 'slerp');
  const ax = a.x, ay = a.y, az = a.z, aw = a.w;
  let bx = b.x, by = b.y, bz = b.z, bw = b.w;
  const dx = ax - bx, dy = ay - by, dz = az - bz, dw = aw - bw;
  const sx = ax + bx, sy = ay + by, sz = az + bz, sw = aw + bw;
  let d2 = dx * dx + dy * dy + dz * dz + dw * dw; // |a − b|²
  let s2 = sx * sx + sy * sy + sz * sz + sw * sw; // |a + b|²
  if (shortestPath && d2 > s2) {
    // −b is closer (a·b < 0): use it; |a − (−b)| = |a + b|.
    bx = -bx; by = -by; bz = -bz; bw = -bw;
    const tmp = d2; d2 = s2; s2 = tmp;
  }
  const dn = Math.sqrt(d2), sn = Math.sqrt(s2);
  if (dn === 0) {
    // a = b exactly: every t gives a.
    out.x = ax; out.y = ay; out.z = az; out.w = aw;
    return out;
  }
  // The arc angle between a and b is phi = 2·atan2(|a − b|, |a + b|), and
  // sin(phi) = 2|a−b||a+b| / (|a−b|² + |a+b|²) without cancellation.
  const phi = 2 * Math.atan2(dn, sn);
  const sinPhi = (2 * dn * sn) / (d2 + s2);
  if (sinPhi < 1e-300) {
    // b = −a (phi = π) without shortest path: every great circle through a joins them; pick the one through
    // p = a·k (perpendicular to a in 4D). The point at t is cos(tπ)·a + sin(tπ)·p.
    const c = Math.cos(t * Math.PI), s = Math.sin(t * Math.PI);
    const px = ay, py = -ax, pz = aw, pw = -az; // a·k = (x i + y j + z k + w)·k
    out.x = c * ax + s * px; out.y = c * ay + s * py; out.z = c * az + s * pz; out.w = c * aw + s * pw;
    return out;
  }
  const ka = Math.sin((1 - t) * phi) / sinPhi;
  const kb = Math.sin(t * phi) / sinPhi;
  out.x = ka * ax + kb * bx;
  out.y = ka * ay + kb * by;
  out.z = ka * az + kb * bz;
  out.w = ka * aw + kb * bw;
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
  if ((options === undefined || options.shortestPath !== false) && dn > sn) {
    const tmp = dn; dn = sn; sn = tmp;
  }
  // The 4D arc is 2·atan2(dn, sn); the rotation angle is twice the 4D arc (slide 55: half angles).
  return 4 * Math.atan2(dn, sn);
}
