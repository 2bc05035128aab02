/** The complex-plane demo (slides 41–43): who it is, what it shows in words, its deep-link keys. */
import { defineMeta } from '../meta-types';

export const meta = defineMeta({
  name: 'complex-plane',
  slide: 43,
  title: 'Complex plane: multiplying rotates',
  label: 'Complex plane demo: multiplying rotates',
  description:
    'A point z = x + y i in the complex plane and a unit complex number c = cos θ + i sin θ; dragging θ rotates c·z about the origin: multiplying adds the angles and multiplies the magnitudes.',
  placeholder: { wide: 41.7, medium: 63, narrow: 67.3 },
  keys: [
    { key: 'z', doc: '`re,im` (each in ±2, e.g. `z=1,0.5`)' },
    { key: 'angle', doc: 'of c, degrees' },
    { key: 'mag', doc: '\\|c\\|, 0.5…1.5' },
    { key: 'conj', doc: '`1` to show z̄' },
  ],
  keysNote: 'The closing question is shown on the demo\'s page (slide 43 asks it itself). `#/demo/complex-plane?angle=30&mag=1`: 12 steps walk the circle.',
});
