/** The rotate-point demo (slides 53–54): who it is, what it shows in words, its deep-link keys. */
import { defineMeta } from '../meta-types';

export const meta = defineMeta({
  name: 'rotate-point',
  slide: 53,
  title: 'Rotating a point: q·p·q̄',
  label: 'Rotating a point with a quaternion demo',
  description:
    'A point p and a rotation q (axis and angle); the demo shows q·p·q̄ as the rotated point, and composes two rotations q₀·q₁ (first q₁, then q₀) to show that the order matters.',
  placeholder: { wide: 43.1, medium: 61.4, narrow: 70.2 },
  keys: [
    { key: 'p', doc: '`x,y,z` (each in ±1.5)' },
    { key: 'axis', doc: '`X` \\| `Y` \\| `Z` or `x,y,z`' },
    { key: 'angle', doc: 'of q, −180…180' },
    { key: 'axis1', doc: 'of q₁ (giving it turns composition on)' },
    { key: 'angle1', doc: 'of q₁ (giving it turns composition on)' },
    { key: 'compose', doc: '`1` to compose q₀·q₁' },
  ],
  keysNote: 'E.g. `<rotation-demo name="rotate-point" compose="1"></rotation-demo>`.',
});
