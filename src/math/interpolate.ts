import { describe } from './format';
import { Quaternion, type QuaternionLike } from './quaternion';
import { rangeFactor } from './vec3';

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
  if (shortestPath && ax * bx + ay * by + az * bz + aw * bw < 0) {
    // −b is the same rotation and closer to a (slide 58).
    bx = -bx; by = -by; bz = -bz; bw = -bw;
  }
  const dx = bx - ax, dy = by - ay, dz = bz - az, dw = bw - aw;
  const sx = ax + bx, sy = ay + by, sz = az + bz, sw = aw + bw;
  const d2 = dx * dx + dy * dy + dz * dz + dw * dw; // |b − a|²
  const s2 = sx * sx + sy * sy + sz * sz + sw * sw; // |b + a|²
  if (d2 === 0) {
    // a = b exactly: every t gives a.
    out.x = ax; out.y = ay; out.z = az; out.w = aw;
    return out;
  }
  const dn = Math.sqrt(d2), sn = Math.sqrt(s2);
  // The arc between a and b: phi = 2·atan2(|b − a|, |b + a|), accurate at both ends (no acos).
  const phi = 2 * Math.atan2(dn, sn);
  if (dn <= sn) {
    // phi ≤ π/2 (always so on the shortest path): the classic form, with
    // sin(phi) = 2|b−a||b+a| / (|b−a|² + |b+a|²), free of cancellation for small phi.
    const sinPhi = (2 * dn * sn) / (d2 + s2);
    let ka = Math.sin((1 - t) * phi) / sinPhi;
    let kb = Math.sin(t * phi) / sinPhi;
    if (t < 0 || t > 1) {
      // Extrapolating: the weights grow (e.g. 3 and −2 at t = −2), and so does rounding; renormalize.
      const x = ka * ax + kb * bx, y = ka * ay + kb * by, z = ka * az + kb * bz, w = ka * aw + kb * bw;
      const n = Math.sqrt(x * x + y * y + z * z + w * w);
      ka /= n; kb /= n;
    }
    out.x = ka * ax + kb * bx;
    out.y = ka * ay + kb * by;
    out.z = ka * az + kb * bz;
    out.w = ka * aw + kb * bw;
    return out;
  }
  // phi > π/2 (the long way): sin(phi) may be tiny, so instead walk the circle
  // cos(t·phi)·a + sin(t·phi)·p with p the unit direction of b's part perpendicular to a.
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
