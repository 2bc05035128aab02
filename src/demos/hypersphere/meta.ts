/** The hypersphere demo (slides 57–58): who it is, what it shows in words, its deep-link keys. */
import { defineMeta } from '../meta-types';

export const meta = defineMeta('hypersphere', {
  slide: 57, title: 'The hypersphere of unit quaternions', label: 'Hypersphere demo: unit quaternions in stereographic projection', placeholder: [45.4, 49.3, 72.1],
  tryThis: 'Turn α from 0° to 360°: q walks out along the axis line, far away to −1, while −q comes in. One rotation, two points; the model shows it.',
  description: 'The unit quaternions form a 3-sphere in 4D, drawn in 3D by stereographic projection from −1: 1 sits at the centre, the half turns on the unit sphere, −1 at infinity, and the turn by α about â at tan(α/4)·â. The points q and −q, one rotation, land on opposite sides at distances r and 1/r; turning from 0° to 720° runs along the axis line out to infinity (−1 at 360°) and back. Two keys a and b are joined by the SLERP arc and by the straight chord of 4D, whose normalized points (NLERP) lie on the same arc. A model beside it shows the same rotation.',
  keys: { angle: 'the turn α, degrees, 0…720', axis: '`y` \\| `x` \\| `z` \\| `xy` (the axis â; `xy` = (1, 1, 0)/√2)', keys: '`wide` \\| `quarter` \\| `tilted` \\| `none` (the pair a, b)', t: '0…1, along from a to b', model: '`q` \\| `slerp` \\| `nlerp` (what the model shows)', panels: '`both` \\| `turn` \\| `keys`: one idea only, for a slide: `turn` = q and −q of the turn α (no keys, slide 57), `keys` = SLERP and NLERP between a and b (no turn α, q or −q, slide 58)' },
});
