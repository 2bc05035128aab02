/** The double-cover demo (slides 55–57): who it is, what it shows in words, its deep-link keys. */
import { defineMeta } from '../meta-types';

export const meta = defineMeta('double-cover', {
  slide: 56, title: 'Double cover: q and −q', placeholder: [51.3, 51.5, 75.5],
  tryThis: 'Play to 360°: the model is back, yet q became −q and the belt is twisted. At 720° press “Try to untangle”: now the belt comes free.',
  description: 'An object rotated by angle α about a fixed axis, with its quaternion drawn on a circle: at α = 360° the object is back where it started but the quaternion is −q; only at 720° is it q again.',
  keys: { alpha: 'the turn, degrees, 0…720', axis: '`y` \\| `x` \\| `z` \\| `diagonal`', copy: '`1` to show the copy turned by −q', untangle: 'the belt swing, per cent, 0…100' },
});
