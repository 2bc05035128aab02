/** The slerp-nlerp demo (slide 58): who it is, what it shows in words, its deep-link keys. */
import { defineMeta } from '../meta-types';

export const meta = defineMeta({
  name: 'slerp-nlerp',
  slide: 58,
  title: 'LERP, NLERP and SLERP',
  label: 'LERP, NLERP and SLERP demo',
  description:
    'Two key orientations and a slider t: three copies move by LERP (loses unit length), NLERP (re-normalized, uneven speed) and SLERP (constant angular speed), with a plot of the angle travelled against t and a shortest-path toggle.',
  placeholder: { wide: 59.3, medium: 64.3, narrow: 98.5 },
  keys: [
    { key: 'preset', doc: '`quarter` \\| `wide` \\| `negative` \\| `tilted` (the two keys)' },
    { key: 't', doc: '0…1' },
    { key: 'shortest', doc: '`0` \\| `1` (shortest path, default 1)' },
  ],
});
