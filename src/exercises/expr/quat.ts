/**
 * The small quaternion arithmetic the answer language needs (q = x i + y j + z k + w, Hamilton
 * product, DESIGN.md). Kept here rather than imported from src/math so that the expression engine is
 * self-contained and its overflow handling is local; values are plain immutable records.
 */

/** A quaternion value x i + y j + z k + w. Real numbers have x = y = z = 0. */
export interface Q {
  readonly x: number;
  readonly y: number;
  readonly z: number;
  readonly w: number;
}

export const q = (x: number, y: number, z: number, w: number): Q => ({ x, y, z, w });
export const real = (w: number): Q => ({ x: 0, y: 0, z: 0, w });
export const ZERO = real(0);
export const ONE = real(1);

export const isReal = (a: Q): boolean => a.x === 0 && a.y === 0 && a.z === 0;
export const add = (a: Q, b: Q): Q => q(a.x + b.x, a.y + b.y, a.z + b.z, a.w + b.w);
export const sub = (a: Q, b: Q): Q => q(a.x - b.x, a.y - b.y, a.z - b.z, a.w - b.w);
export const neg = (a: Q): Q => q(-a.x, -a.y, -a.z, -a.w);
export const scale = (a: Q, s: number): Q => q(a.x * s, a.y * s, a.z * s, a.w * s);
export const conj = (a: Q): Q => q(-a.x, -a.y, -a.z, a.w);
export const dot = (a: Q, b: Q): number => a.x * b.x + a.y * b.y + a.z * b.z + a.w * b.w;
export const norm = (a: Q): number => Math.hypot(a.x, a.y, a.z, a.w);

/** Hamilton product a·b (i j = k, j i = −k): rotates by b first, then by a (slide 54). */
export function mul(a: Q, b: Q): Q {
  return q(
    a.w * b.x + a.x * b.w + a.y * b.z - a.z * b.y,
    a.w * b.y - a.x * b.z + a.y * b.w + a.z * b.x,
    a.w * b.z + a.x * b.y - a.y * b.x + a.z * b.w,
    a.w * b.w - a.x * b.x - a.y * b.y - a.z * b.z,
  );
}

/** q⁻¹ = q̄ / |q|² (slide 48); undefined for 0. */
export function inv(a: Q): Q | undefined {
  const n2 = dot(a, a);
  if (n2 === 0) return undefined;
  return scale(conj(a), 1 / n2);
}

/** q / |q|; undefined for 0. */
export function normalize(a: Q): Q | undefined {
  const n = norm(a);
  if (n === 0) return undefined;
  return scale(a, 1 / n);
}

/** exp(q) = e^w (cos|v| + v̂ sin|v|). */
export function exp(a: Q): Q {
  const v = Math.hypot(a.x, a.y, a.z);
  const ew = Math.exp(a.w);
  const s = v === 0 ? 1 : Math.sin(v) / v;
  return q(ew * s * a.x, ew * s * a.y, ew * s * a.z, ew * Math.cos(v));
}

/** log(q) = ln|q| + v̂ acos(w/|q|); undefined for 0 and for negative reals (no unique axis). */
export function log(a: Q): Q | undefined {
  const n = norm(a);
  if (n === 0) return undefined;
  const v = Math.hypot(a.x, a.y, a.z);
  if (v === 0) return a.w > 0 ? real(Math.log(n)) : undefined;
  const angle = Math.acos(Math.max(-1, Math.min(1, a.w / n)));
  const s = angle / v;
  return q(a.x * s, a.y * s, a.z * s, Math.log(n));
}

/** The rotation by `angleRad` about a unit axis: (sin(α/2) â, cos(α/2)) (slide 55). */
export function fromAxisAngle(axis: { x: number; y: number; z: number }, angleRad: number): Q {
  const s = Math.sin(angleRad / 2);
  return q(axis.x * s, axis.y * s, axis.z * s, Math.cos(angleRad / 2));
}

/** Angle (radians, in [0, π]) and unit axis of the rotation of a non-zero quaternion. */
export function toAxisAngle(a: Q): { axis: { x: number; y: number; z: number }; angle: number } {
  const u = normalize(a) ?? ONE;
  const v = Math.hypot(u.x, u.y, u.z);
  // 2·atan2(|v|, w) is accurate near 0 and π alike; take w ≥ 0 so the angle is in [0, π].
  const sign = u.w < 0 ? -1 : 1;
  const angle = 2 * Math.atan2(v, Math.abs(u.w));
  if (v < 1e-15) return { axis: { x: 0, y: 1, z: 0 }, angle: 0 };
  return { axis: { x: (sign * u.x) / v, y: (sign * u.y) / v, z: (sign * u.z) / v }, angle };
}

/** The angle between the rotations of two non-zero quaternions, in radians (q and −q are the same). */
export function rotationAngleBetween(a: Q, b: Q): number {
  const ua = normalize(a);
  const ub = normalize(b);
  if (!ua || !ub) return Math.PI;
  const d = Math.min(1, Math.abs(dot(ua, ub)));
  // 2·atan2(|a − b|, |a + b|) (with b flipped to the near side) is accurate for tiny angles, unlike acos.
  const s = dot(ua, ub) < 0 ? -1 : 1;
  const diff = norm(sub(ua, scale(ub, s)));
  const sum = norm(add(ua, scale(ub, s)));
  return d >= 1 && diff === 0 ? 0 : 4 * Math.atan2(diff, sum);
}

/** True if all components are finite numbers. */
export const isFinite = (a: Q): boolean => Number.isFinite(a.x) && Number.isFinite(a.y) && Number.isFinite(a.z) && Number.isFinite(a.w);
