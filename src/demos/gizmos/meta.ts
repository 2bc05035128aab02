/** The gizmos demo (slides 69–71): who it is, what it shows in words, its deep-link keys. */
import { defineMeta } from '../meta-types';

export const meta = defineMeta('gizmos', {
  slide: 69, title: 'Gizmos: rotate, translate, scale', placeholder: [46.6, 57.8, 81.2],
  description: 'A model with the editor gizmos of a 3D tool: rotation rings and a free trackball, translation arrows and planes, scale handles per axis and a uniform one (Red = X, Green = Y, Blue = Z), with readouts of the quaternion, the Euler angles (degrees) and the matrix.',
  keys: { mode: '`rotate` \\| `translate` \\| `scale`', space: '`world` \\| `local`', euler: '`XYZ` \\| `YXZ` \\| `ZYX` \\| `xyz` (the Euler readout)' },
});
