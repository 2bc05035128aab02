/** The double-cover demo (slides 55–57): who it is, what it shows in words, its deep-link keys. */
import { defineMeta } from '../meta-types';

export const meta = defineMeta({
  name: 'double-cover',
  slide: 56,
  title: 'Double cover: q and −q',
  label: 'Double cover demo: q and −q',
  description:
    'An object rotated by angle α about a fixed axis, with its quaternion drawn on a circle: at α = 360° the object is back where it started but the quaternion is −q; only at 720° is it q again.',
  placeholder: { wide: 52.5, medium: 55.7, narrow: 74 },
  keys: [
    { key: 'alpha', doc: 'the turn, degrees, 0…720' },
    { key: 'axis', doc: '`y` \\| `x` \\| `z` \\| `diagonal`' },
    { key: 'copy', doc: '`1` to show the copy turned by −q' },
    { key: 'untangle', doc: 'the belt swing, per cent, 0…100' },
  ],
});
