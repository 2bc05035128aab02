/** The slerp-nlerp demo (slide 58): who it is, what it shows in words, its deep-link keys. */
import { defineMeta } from '../meta-types';

export const meta = defineMeta('slerp-nlerp', {
  slide: 58, title: 'LERP, NLERP and SLERP', placeholder: [62, 65, 104.9],
  tryThis: 'Drag t slowly: the LERP copy shrinks halfway, NLERP and SLERP stay whole, and the plot shows only SLERP turning at an even speed.',
  description: 'Two key orientations and a slider t: three copies move by LERP (loses unit length), NLERP (re-normalized, uneven speed) and SLERP (constant angular speed), with a plot of the angle travelled against t and a shortest-path toggle.',
  keys: { preset: '`quarter` \\| `wide` \\| `negative` \\| `tilted` (the two keys)', t: '0…1', shortest: '`0` \\| `1` (shortest path, default 1)' },
});
