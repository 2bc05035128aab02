/** The complex-plane demo (slides 41–43): who it is, what it shows in words, its deep-link keys. */
import { defineMeta } from '../meta-types';

export const meta = defineMeta('complex-plane', {
  slide: 43, title: 'Complex plane: multiplying rotates', placeholder: [45.5, 52.2, 75.4], draws: 'svg',
  tryThis: 'Drag the angle of c: z·c turns about 0 by exactly that angle. Move |c| away from 1 and z also stretches or shrinks.',
  description: 'A point z = x + y i in the complex plane and a unit complex number c = cos θ + i sin θ; dragging θ rotates c·z about the origin: multiplying adds the angles and multiplies the magnitudes.',
  keys: { z: '`re,im` (each in ±2, e.g. `z=1,0.5`)', angle: 'of c, degrees', mag: '\\|c\\|, 0.5…1.5', conj: '`1` to show z̄' },
  keysNote: 'The closing question is shown on the demo\'s page (slide 43 asks it itself). `#/demo/complex-plane?angle=30&mag=1`: 12 steps walk the circle.',
});
