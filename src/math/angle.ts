/**
 * Angle units. Code works in radians; the interface shows degrees and says so
 * (DESIGN.md).
 *
 * @module
 */

/** Degrees to radians. */
export function degToRad(angleDeg: number): number {
  return angleDeg * (Math.PI / 180);
}

/** Radians to degrees. */
export function radToDeg(angleRad: number): number {
  return angleRad * (180 / Math.PI);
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
