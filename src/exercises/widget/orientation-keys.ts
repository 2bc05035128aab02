/**
 * The keys of the orientation answer (the model the student turns onto its ghost): each turns about a
 * fixed **world** axis, as the buttons beside the view say, whatever the camera sees: ← is a turn to
 * the left about up (+Y, counter-clockwise seen from above, DESIGN.md), → to the right; ↑ lifts the
 * front (+Z, the nose, towards +Y: a negative turn about +X), ↓ lowers it; Page Up / Page Down turn
 * about +Z (the axis towards the viewer), counter-clockwise / clockwise. Pure: no DOM.
 */
import { quat as Qm, type Q } from '../../notation';

/**
 * One press, in degrees: twice the usual 5° tolerance, so any turn about one axis comes within it
 * by keys alone; Shift: three times that, so 120° to the left is four presses.
 */
export const KEY_STEP_DEG = 10;
export const KEY_BIG_STEP_DEG = 30;

const X = { x: 1, y: 0, z: 0 };
const Y = { x: 0, y: 1, z: 0 };
const Z = { x: 0, y: 0, z: 1 };

/** What each key turns about, and which way (+1: a positive angle about the axis). */
const KEY_TURNS: Readonly<Record<string, readonly [axis: typeof X, sign: 1 | -1]>> = {
  ArrowLeft: [Y, 1],
  ArrowRight: [Y, -1],
  ArrowUp: [X, -1],
  ArrowDown: [X, 1],
  PageUp: [Z, 1],
  PageDown: [Z, -1],
};

/** The world-space turn one key press asks for (apply as `delta · q`), or null for any other key. */
export function orientationKeyTurn(key: string, shift: boolean): Q | null {
  const turn = KEY_TURNS[key];
  if (!turn) return null;
  const [axis, sign] = turn;
  const deg = sign * (shift ? KEY_BIG_STEP_DEG : KEY_STEP_DEG);
  return Qm.fromAxisAngle(axis, (deg * Math.PI) / 180);
}

/** The keys in words, for the view's accessible name and the help line. */
export const ORIENTATION_KEYS_HELP = `← → turn left and right about up (Y), ↑ ↓ tip the nose up and down (about X), Page Up / Page Down roll about Z; ${KEY_STEP_DEG}° a press, ${KEY_BIG_STEP_DEG}° with Shift`;
