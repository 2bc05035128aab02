/** The hypersphere demo (slides 57–58): who it is, what it shows in words, its deep-link keys. */
import { defineMeta } from '../meta-types';

export const meta = defineMeta({
  name: 'hypersphere',
  slide: 57,
  title: 'The hypersphere of unit quaternions',
  label: 'Hypersphere demo: unit quaternions in stereographic projection',
  description:
    'The unit quaternions form a 3-sphere in 4D, drawn in 3D by stereographic projection from −1: 1 sits at the centre, the half turns on the unit sphere, −1 at infinity, and the turn by α about â at tan(α/4)·â. The points q and −q, one rotation, land on opposite sides at distances r and 1/r; turning from 0° to 720° runs along the axis line out to infinity (−1 at 360°) and back. Two keys a and b are joined by the SLERP arc and by the straight chord of 4D, whose normalized points (NLERP) lie on the same arc. A model beside it shows the same rotation.',
  placeholder: { wide: 46.8, medium: 52.5, narrow: 79.5 },
  keys: [
    { key: 'angle', doc: 'the turn α, degrees, 0…720' },
    { key: 'axis', doc: '`y` \\| `x` \\| `z` \\| `xy` (the axis â; `xy` = (1, 1, 0)/√2)' },
    { key: 'keys', doc: '`wide` \\| `quarter` \\| `tilted` \\| `none` (the pair a, b)' },
    { key: 't', doc: '0…1, along from a to b' },
    { key: 'model', doc: '`q` \\| `slerp` \\| `nlerp` (what the model shows)' },
  ],
});
