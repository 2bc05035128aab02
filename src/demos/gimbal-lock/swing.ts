/**
 * The clock of "Show a and c at the lock": four phases (a out, a back, c out, c back), each a move of
 * SWING_MS, or under reduced motion a pose shown at once and held for REDUCED_HOLD_MS. Kept apart
 * from the view so its timing is tested without a stage.
 */

/** Each move takes this long. */
export const SWING_MS = 900;
/** Reduced motion holds each pose this long instead of moving to it. */
export const REDUCED_HOLD_MS = 700;
/** a out, a back, c out, c back; phase 4 is the end. */
export const SWING_PHASES = 4;

/** Where the swing stands: time since it started, and the phase last shown (0–3, 4 once done). */
export interface SwingClock {
  readonly elapsed: number;
  readonly phase: number;
}

/** The clock before the first frame: no phase shown yet, so that frame shows phase 0 however late it comes. */
export const SWING_START: SwingClock = { elapsed: 0, phase: -1 };

/** A clock after one frame, and how far out the swung angle stands in its phase (0 at the base, 1 at the full swing). */
export interface SwingFrame extends SwingClock {
  readonly out: number;
}

/**
 * Advances the swing by one frame of `dtMs`. A frame moves it at most one phase past the one shown: after a long gap
 * (software WebGL or a weak phone draws a frame every 250–1000 ms) the next phase starts from its
 * beginning instead of being skipped, so the student sees every pose, and under reduced motion the
 * pose of c is not jumped over when a frame comes late.
 */
export function advanceSwing(clock: SwingClock, dtMs: number, reduced: boolean): SwingFrame {
  const length = reduced ? REDUCED_HOLD_MS : SWING_MS;
  let elapsed = clock.elapsed + dtMs;
  let phase = Math.min(SWING_PHASES, Math.floor(elapsed / length));
  if (phase > clock.phase + 1) {
    phase = clock.phase + 1;
    elapsed = phase * length;
  }
  const u = reduced ? 1 : Math.min(1, (elapsed - phase * length) / length);
  const eased = u < 0.5 ? 2 * u * u : 1 - (2 - 2 * u) ** 2 / 2;
  const out = phase === 0 || phase === 2 ? eased : phase === 1 || phase === 3 ? 1 - eased : 0;
  return { elapsed, phase, out };
}
