/** The gizmos demo (slides 69–71): who it is, what it shows in words, its deep-link keys. */
import { defineMeta } from '../meta-types';

export const meta = defineMeta('gizmos', {
  slide: 69, title: 'Gizmos: rotate, translate, scale', placeholder: [48.7, 54.5, 87],
  tryThis: 'Drag a coloured ring to turn about one axis, or the ball to turn freely; tick “local” and the rings turn with the model.',
  tryThisBy: {
    key: 'mode',
    lines: {
      rotate: 'Drag a coloured ring to turn about one axis, or the ball to turn freely; tick “local” and the rings turn with the model. Watch q and the angles.',
      translate: 'Drag an arrow to move along one axis, or a square to move in a plane: only the position changes; the model does not turn.',
      scale: 'Drag a handle to stretch along one axis, or the centre to scale all three: the matrix columns grow, the quaternion does not change.',
    },
  },
  description: 'A model with the editor gizmos of a 3D tool: rotation rings and a free trackball, translation arrows and planes, scale handles per axis and a uniform one (Red = X, Green = Y, Blue = Z), with readouts of the quaternion, the Euler angles (degrees) and the matrix.',
  keys: { mode: '`rotate` \\| `translate` \\| `scale`', space: '`world` \\| `local`', euler: '`XYZ` \\| `YXZ` \\| `ZYX` \\| `xyz` (the Euler readout)' },
});
