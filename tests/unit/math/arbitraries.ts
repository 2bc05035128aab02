// fast-check generators shared by the math tests: ordinary values plus the hard cases
// (near the identity, near 180°, axis-aligned, tiny and huge scales, near gimbal lock).
import fc from 'fast-check';
import { Quaternion, Vec3 } from '../../../src/math';

/** Property runs per test: thousands of random cases each, enough to reach the rare branches (near-zero angles, antipodes). */
export const RUNS = 3000;

/** A finite double in [min, max]. */
export const real = (min = -10, max = 10): fc.Arbitrary<number> =>
  fc.double({ min, max, noNaN: true, noDefaultInfinity: true });

/** An angle in radians, mostly in [−2π, 2π], with exact multiples of π/2 and tiny angles mixed in. */
export const angle: fc.Arbitrary<number> = fc.oneof(
  { weight: 6, arbitrary: real(-2 * Math.PI, 2 * Math.PI) },
  { weight: 1, arbitrary: fc.integer({ min: -8, max: 8 }).map((k) => (k * Math.PI) / 2) },
  { weight: 1, arbitrary: real(-1e-6, 1e-6) },
  { weight: 1, arbitrary: fc.integer({ min: -4, max: 4 }).chain((k) => real(-1e-7, 1e-7).map((d) => (k * Math.PI) / 2 + d)) },
);

/** A vector with components in [−s, s]. */
export const vec = (s = 10): fc.Arbitrary<Vec3> => fc.tuple(real(-s, s), real(-s, s), real(-s, s)).map(([x, y, z]) => new Vec3(x, y, z));

/** A vector with length at least 1e-3·s (safe to normalize), including axis-aligned ones. */
export const nonZeroVec = (s = 10): fc.Arbitrary<Vec3> =>
  fc.oneof(
    { weight: 5, arbitrary: vec(s).filter((v) => v.length() > 1e-3 * s) },
    {
      weight: 1,
      arbitrary: fc.tuple(fc.integer({ min: 0, max: 2 }), fc.constantFrom(-1, 1), real(0.1, s)).map(([i, sg, l]) =>
        new Vec3(i === 0 ? sg * l : 0, i === 1 ? sg * l : 0, i === 2 ? sg * l : 0),
      ),
    },
  );

/** A unit vector. */
export const unitVec: fc.Arbitrary<Vec3> = nonZeroVec(1).map((v) => v.normalize());

/** A unit quaternion: uniform-ish, near ±identity, near 180° turns, axis-aligned, and both signs. */
export const unitQuat: fc.Arbitrary<Quaternion> = fc
  .oneof(
    { weight: 6, arbitrary: fc.tuple(real(-1, 1), real(-1, 1), real(-1, 1), real(-1, 1)).filter(([x, y, z, w]) => x * x + y * y + z * z + w * w > 1e-4).map(([x, y, z, w]) => new Quaternion(x, y, z, w).normalize()) },
    { weight: 1, arbitrary: fc.tuple(unitVec, real(-1e-6, 1e-6)).map(([a, t]) => Quaternion.fromAxisAngle(a, t)) },
    { weight: 1, arbitrary: fc.tuple(unitVec, real(-1e-6, 1e-6)).map(([a, t]) => Quaternion.fromAxisAngle(a, Math.PI + t)) },
    { weight: 1, arbitrary: fc.tuple(fc.integer({ min: 0, max: 2 }), angle).map(([i, t]) => Quaternion.fromAxisAngle(new Vec3(+(i === 0), +(i === 1), +(i === 2)), t)) },
  )
  .chain((q) => fc.boolean().map((neg) => (neg ? q.neg() : q)));

/** Any non-zero quaternion (not unit), scales from 1e-3 to 1e3. */
export const quat: fc.Arbitrary<Quaternion> = fc
  .tuple(real(-1, 1), real(-1, 1), real(-1, 1), real(-1, 1), real(-3, 3))
  .filter(([x, y, z, w]) => x * x + y * y + z * z + w * w > 1e-4)
  .map(([x, y, z, w, e]) => new Quaternion(x, y, z, w).scale(10 ** e));
