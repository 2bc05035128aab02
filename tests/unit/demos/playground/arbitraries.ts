// fast-check generators for the playground tests: random rotations, with the hard cases mixed in
// (near the identity, half turns, axis-aligned quarter turns, both signs of q).
import fc from 'fast-check';
import { Quaternion } from '../../../../src/math';

/** Runs per property: enough random rotations to hit every branch of the conversions. */
export const RUNS = 400;

const unit = fc.double({ min: -1, max: 1, noNaN: true, noDefaultInfinity: true });

/** A unit quaternion. */
export const rotation: fc.Arbitrary<Quaternion> = fc
  .oneof(
    { weight: 8, arbitrary: fc.tuple(unit, unit, unit, unit).filter(([x, y, z, w]) => x * x + y * y + z * z + w * w > 1e-3).map(([x, y, z, w]) => new Quaternion(x, y, z, w).normalize()) },
    { weight: 1, arbitrary: fc.tuple(fc.integer({ min: 0, max: 2 }), fc.integer({ min: -4, max: 4 })).map(([i, k]) => Quaternion.fromAxisAngle({ x: +(i === 0), y: +(i === 1), z: +(i === 2) }, (k * Math.PI) / 2)) },
    { weight: 1, arbitrary: fc.tuple(unit, unit, unit).filter(([x, y, z]) => x * x + y * y + z * z > 1e-3).map(([x, y, z]) => Quaternion.fromAxisAngle({ x, y, z }, Math.PI)) },
  )
  .chain((q) => fc.boolean().map((neg) => (neg ? q.neg() : q)));
