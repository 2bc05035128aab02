/**
 * The clock of "Show a and c at the lock": four moves or held poses, in order, none skipped however
 * late a frame comes.
 */
import { describe, expect, test } from 'vitest';
import fc from 'fast-check';
import { advanceSwing, REDUCED_HOLD_MS, SWING_MS, SWING_PHASES, SWING_START, type SwingClock } from '../../../../src/demos/gimbal-lock/swing';

/** Plays the swing with these frame gaps (repeated) until it ends; the phase and `out` of every frame. */
function play(gaps: readonly number[], reduced: boolean): { phase: number; out: number }[] {
  const frames: { phase: number; out: number }[] = [];
  let clock: SwingClock = SWING_START;
  for (let i = 0; frames.length < 10_000; i++) {
    const frame = advanceSwing(clock, gaps[i % gaps.length]!, reduced);
    frames.push({ phase: frame.phase, out: frame.out });
    if (frame.phase >= SWING_PHASES) break;
    clock = frame;
  }
  return frames;
}

describe('advanceSwing', () => {
  test('at 60 fps a move eases out and back over SWING_MS', () => {
    expect(advanceSwing({ elapsed: 0, phase: 0 }, SWING_MS / 2, false)).toEqual({ elapsed: SWING_MS / 2, phase: 0, out: 0.5 });
    expect(advanceSwing({ elapsed: SWING_MS / 2, phase: 0 }, SWING_MS / 4, false).out).toBeCloseTo(1 - 0.25 ** 2 * 2, 12);
    // Phase 1 (a back) starts at the full swing and returns.
    expect(advanceSwing({ elapsed: SWING_MS - 1, phase: 0 }, 1, false)).toEqual({ elapsed: SWING_MS, phase: 1, out: 1 });
  });

  test('the first frame shows phase 0 (a out) even when it comes late', () => {
    expect(advanceSwing(SWING_START, 950, true)).toMatchObject({ phase: 0, out: 1 });
    expect(advanceSwing(SWING_START, 16, false).phase).toBe(0);
  });

  test('reduced motion shows each pose at once: a out, a back, c out, c back, each held REDUCED_HOLD_MS', () => {
    const frames = play([16], true);
    const phases = frames.map((f) => f.phase);
    for (let phase = 0; phase < SWING_PHASES; phase++) {
      const held = phases.filter((p) => p === phase).length * 16;
      expect(held).toBeGreaterThanOrEqual(REDUCED_HOLD_MS - 16);
      expect(held).toBeLessThanOrEqual(REDUCED_HOLD_MS + 16);
    }
    // Out at once in phases 0 and 2, back at once in 1 and 3: no value in between.
    expect(new Set(frames.filter((f) => f.phase < SWING_PHASES).map((f) => `${f.phase}:${f.out}`))).toEqual(new Set(['0:1', '1:0', '2:1', '3:0']));
  });

  test('a late frame never skips a phase: every pose is shown, in order (the slow-machine case)', () => {
    // One frame of 990 ms, just under the timeline's cap, from a point just before a boundary.
    const late = advanceSwing({ elapsed: REDUCED_HOLD_MS * 2 - 10, phase: 1 }, 990, true);
    expect(late.phase).toBe(2);
    expect(late.elapsed).toBe(REDUCED_HOLD_MS * 2);
    fc.assert(
      // Frames 4 ms (a 240 Hz screen) to 1000 ms (the timeline's cap) apart.
      fc.property(fc.array(fc.double({ min: 4, max: 1000, noNaN: true }), { minLength: 1, maxLength: 20 }), fc.boolean(), (gaps, reduced) => {
        const phases = play(gaps, reduced).map((f) => f.phase);
        // 0, 1, 2, 3 and the end, in this order, each for at least one frame.
        expect(phases.filter((p, i) => i === 0 || p !== phases[i - 1])).toEqual([0, 1, 2, 3, 4]);
      }),
    );
  });
});
