import { describe } from './format.ts';
import { Quaternion, type QuaternionLike } from './quaternion.ts';
import { Vec3, length3, type Vec3Like } from './vec3.ts';

/**
 * Seeing the unit quaternions, the 3-sphere S³ in 4D, in 3D (slides 56–58): the stereographic
 * projection **from −1** onto the hyperplane w = 0 of the pure quaternions,
 *
 *   q = (v, w) ↦ p = v / (1 + w),
 *
 * the point where the line from the pole −1 through q meets w = 0. So 1 (no rotation) lands on the
 * origin, the unit 2-sphere of pure quaternions (the half turns) stays where it is, the rotations with
 * w > 0 fill the unit ball and those with w < 0 lie outside it, and −1 goes to infinity. The rotation
 * by α about the unit axis â, q = (sin(α/2) â, cos(α/2)), lands on tan(α/4)·â: the axis is the
 * direction, the angle sets the distance. q and −q land on "antipodal-inverse" points,
 * p(−q) = −p(q)/|p(q)|² (opposite directions, distances r and 1/r).
 *
 * Every great circle of S³ lands on a circle or, when it passes through −1, a straight line (the
 * great circles through 1 and −1 are the lines through the origin: the paths of turning about a
 * fixed axis). For a point of R⁴ off the sphere the same formula is the central projection from −1,
 * under which a straight chord of R⁴ stays straight.
 *
 * @module
 */

/** |q|² within this of 1 counts as a unit quaternion (rounding of a normalized one is ~1e-16). */
const UNIT_TOLERANCE = 1e-12;

/**
 * The projection from −1 onto w = 0: v / (1 + w) (see the module comment). For a unit quaternion it
 * is the stereographic projection of S³; for any other point of R⁴ it is the central projection from
 * −1. For a unit q with w < 0 the denominator is taken as |v|² / (1 − w), the same number as 1 + w on
 * S³ but carried by the small v near −1 instead of by the rounding of w, so −q of a q near 1 lands at
 * the right huge distance. `RangeError` for −1 itself (it projects to infinity) and non-finite input.
 */
export function stereographic(q: QuaternionLike): Vec3 {
  const { x, y, z, w } = q;
  if (!(Number.isFinite(x) && Number.isFinite(y) && Number.isFinite(z) && Number.isFinite(w))) {
    throw new RangeError(`stereographic: the quaternion must be finite, got (${describe(x)}, ${describe(y)}, ${describe(z)}, ${describe(w)})`);
  }
  const v2 = x * x + y * y + z * z;
  const unit = Math.abs(v2 + w * w - 1) <= UNIT_TOLERANCE;
  const den = w >= 0 || !unit ? 1 + w : v2 / (1 - w);
  if (den === 0) throw new RangeError('stereographic: −1 is the pole of the projection; it projects to infinity');
  return new Vec3(x / den, y / den, z / den);
}

/**
 * The unit quaternion that projects to `p` (the inverse of `stereographic` on S³):
 * q = (2p, 1 − |p|²) / (1 + |p|²); the origin gives 1, the unit sphere the pure unit quaternions.
 * Far points are computed from 1/|p|, so huge `p` gives a quaternion near −1, never NaN.
 */
export function inverseStereographic(p: Vec3Like): Quaternion {
  const r = length3(p.x, p.y, p.z);
  if (!Number.isFinite(r)) throw new RangeError(`inverseStereographic: the point must be finite, got (${p.x}, ${p.y}, ${p.z})`);
  if (r <= 1) {
    const s = 1 / (1 + r * r);
    return new Quaternion(2 * p.x * s, 2 * p.y * s, 2 * p.z * s, (1 - r * r) * s);
  }
  const u = 1 / r; // |p| > 1: work with u = 1/|p| < 1
  const k = (2 * u) / (1 + u * u);
  return new Quaternion(p.x * u * k, p.y * u * k, p.z * u * k, (u * u - 1) / (u * u + 1));
}

/**
 * Where −q lands, given where q lands: −p/|p|² (the other direction, at the inverse distance).
 * `RangeError` for the origin (the projection of 1, whose partner −1 is at infinity).
 */
export function antipodalInverse(p: Vec3Like): Vec3 {
  const r = length3(p.x, p.y, p.z);
  if (!(r > 0) || !Number.isFinite(r)) throw new RangeError(`antipodalInverse: the point must be finite and not the origin, got (${p.x}, ${p.y}, ${p.z})`);
  const u = 1 / r;
  return new Vec3(-p.x * u * u, -p.y * u * u, -p.z * u * u);
}
