/** The rotate-point demo (slides 53–54): who it is, what it shows in words, its deep-link keys. */
import { defineMeta } from '../meta-types';

export const meta = defineMeta('rotate-point', {
  slide: 53, title: 'Rotating a point: q·p·q̄', label: 'Rotating a point with a quaternion demo', placeholder: [45.8, 52.6, 78.4],
  tryThis: 'Move the angle of q and watch p swing about the axis on a circle; at 0° and at 360° q·p·q̄ is p again.',
  description: 'A point p and a rotation q (axis and angle); the demo shows q·p·q̄ as the rotated point, and composes two rotations q₀·q₁ (first q₁, then q₀) to show that the order matters.',
  keys: { p: '`x,y,z` (each in ±1.5)', axis: '`X` \\| `Y` \\| `Z` or `x,y,z`', angle: 'of q, −180…180', axis1: 'of q₁ (giving it turns composition on)', angle1: 'of q₁ (giving it turns composition on)', compose: '`1` to compose q₀·q₁' },
  keysNote: 'E.g. `<rotation-demo name="rotate-point" compose="1"></rotation-demo>`.',
});
