/** The gimbal-lock demo (slide 62): who it is, what it shows in words, its deep-link keys. */
import { defineMeta } from '../meta-types';

export const meta = defineMeta('gimbal-lock', {
  slide: 62, title: 'Gimbal lock', placeholder: [42.1, 52.9, 79.6],
  tryThis: 'Press “Go to gimbal lock”, then move the first and the last angle: both turn the aircraft about the same line, so one way of turning is lost.',
  description: 'Three nested gimbal rings driven by Euler angles; when the middle angle reaches its singular value (±90° for sequences of three different axes such as XYZ, 0° or 180° for sequences such as ZXZ) two rings line up, one degree of freedom is lost and the readout says “Gimbal lock”.',
  keys: { seq: 'one of the 12 intrinsic sequences (`XYZ`, `YXZ`, `ZYX`, `ZXZ`, …; any case)', a: 'first angle, −180…180', b: 'middle angle, −90…90 (Tait–Bryan) or 0…180 (proper Euler)', c: 'last angle, −180…180' },
  keysNote: 'E.g. `#/demo/gimbal-lock?seq=ZXZ&a=10&b=0&c=20` is locked; `#/demo/gimbal-lock?b=90`.',
});
