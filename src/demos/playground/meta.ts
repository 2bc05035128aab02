/** The representations playground (slides 63, 68): who it is, what it shows in words, its deep-link keys. */
import { defineMeta } from '../meta-types';

export const meta = defineMeta('playground', {
  slide: 63, title: 'Representations playground', label: 'Representations playground', placeholder: [161.5, 193.7, 232],
  tryThis: 'Change one field, or drag the model: every other way of writing the same rotation follows at once. Try −q: only the numbers change.',
  description: 'One rotation written every way at once: quaternion, axis + angle, rotation vector, Euler angles (any of 24 sequences), 3×3 matrix, roll/pitch/yaw, and how Unity, Unreal and OpenGL would store it; editing any field updates the others.',
  keys: { q: '`x,y,z,w` (normalized; not the zero quaternion)', seq: 'one of the 24 Euler sequences (`XYZ`, `zxz`, …)', digits: 'decimals shown: 2, 3, 4, 5, 6 or 8' },
  keysNote: 'On its own page the address follows the state (`history.replaceState`).',
});
