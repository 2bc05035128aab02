/**
 * What each live demo shows, in words: printed in place of the demo (a PDF cannot run WebGL), so a
 * printed lecture still says what the student would see and where to open it.
 */
import type { DemoName } from '../demos/names';

/** One or two sentences per demo, describing the picture and what to try. */
export const DEMO_DESCRIPTIONS: Readonly<Record<DemoName, string>> = {
  'complex-plane':
    'A point z = x + y i in the complex plane and a unit complex number c = cos θ + i sin θ; dragging θ rotates c·z about the origin: multiplying adds the angles and multiplies the magnitudes.',
  'rotate-point':
    'A point p and a rotation q (axis and angle); the demo shows q·p·q̄ as the rotated point, and composes two rotations q₀·q₁ (first q₁, then q₀) to show that the order matters.',
  'gimbal-lock':
    'Three nested gimbal rings driven by Euler angles; when the middle angle reaches its singular value (±90° for sequences of three different axes such as XYZ, 0° or 180° for sequences such as ZXZ) two rings line up, one degree of freedom is lost and the readout says “Gimbal lock”.',
  'double-cover':
    'An object rotated by angle α about a fixed axis, with its quaternion drawn on a circle: at α = 360° the object is back where it started but the quaternion is −q; only at 720° is it q again.',
  'slerp-nlerp':
    'Two key orientations and a slider t: three copies move by LERP (loses unit length), NLERP (re-normalized, uneven speed) and SLERP (constant angular speed), with a plot of the angle travelled against t and a shortest-path toggle.',
  gizmos:
    'A model with the editor gizmos of a 3D tool: rotation rings and a free trackball, translation arrows and planes, scale handles per axis and a uniform one (Red = X, Green = Y, Blue = Z), with readouts of the quaternion, the Euler angles (degrees) and the matrix.',
  playground:
    'One rotation written every way at once: quaternion, axis + angle, rotation vector, Euler angles (any of 24 sequences), 3×3 matrix, roll/pitch/yaw, and how Unity, Unreal and OpenGL would store it; editing any field updates the others.',
};
