/**
 * The coordinate axes as turn-axis choices (unit vectors, with the labels the menus and the
 * descriptions use), for demos that offer them; a demo adds its own oblique axis after these.
 */
import { Vec3 } from '../math';

export const CARDINAL_AXES = {
  y: { label: 'Y (up)', axis: new Vec3(0, 1, 0) },
  x: { label: 'X', axis: new Vec3(1, 0, 0) },
  z: { label: 'Z', axis: new Vec3(0, 0, 1) },
} as const;
