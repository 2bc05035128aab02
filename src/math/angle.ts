/**
 * Angle units. Code works in radians; the interface shows degrees and says so
 * (DESIGN.md).
 *
 * @module
 */

/** Radians in one degree (π/180): multiply degrees by it to get radians. */
export const RAD_PER_DEG = Math.PI / 180;

/** Degrees in one radian (180/π): multiply radians by it to get degrees. */
export const DEG_PER_RAD = 180 / Math.PI;

/** Degrees to radians. */
export function degToRad(angleDeg: number): number {
  return angleDeg * RAD_PER_DEG;
}

/** Radians to degrees. */
export function radToDeg(angleRad: number): number {
  return angleRad * DEG_PER_RAD;
}

/** The angle in radians wrapped into (−π, π] (the range of the first and third Euler angles). */
export function wrapAngle(angleRad: number): number {
  if (angleRad > -Math.PI && angleRad <= Math.PI) return angleRad;
  const twoPi = 2 * Math.PI;
  let a = angleRad % twoPi; // in (−2π, 2π)
  if (a > Math.PI) a -= twoPi;
  else if (a <= -Math.PI) a += twoPi;
  return a;
}
