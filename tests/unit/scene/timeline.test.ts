// @vitest-environment happy-dom
/** The one play/pause helper: button text and aria-pressed follow the state; reduced motion is passed on. */
import { describe, expect, test } from 'vitest';
import { createSweep, createTimeline, frameDt, MAX_FRAME_DT_MS, type FrameLoop } from '../../../src/scene/timeline';

/** A frame loop driven by the test: `tick(dt)` runs one frame. */
function manualFrames() {
  let step: ((dt: number) => boolean) | null = null;
  const frames: FrameLoop = (s) => {
    step = s;
    return () => (step = null);
  };
  return { frames, tick: (dt: number) => step && !step(dt) && (step = null), running: () => step !== null };
}

describe('createTimeline', () => {
  test('plays, pauses and ends, with the button saying what a click will do', () => {
    const button = document.createElement('button');
    const loop = manualFrames();
    let t = 0;
    const timeline = createTimeline({
      button,
      labels: { play: 'Play', pause: 'Pause', again: 'Play again' },
      frames: loop.frames,
      atEnd: () => t >= 1,
      onStart: () => void (t >= 1 && (t = 0)),
      step: (dt) => (t = Math.min(1, t + dt / 1000)) < 1,
      reducedMotion: () => false,
    });
    expect([button.textContent, button.getAttribute('aria-pressed')]).toEqual(['Play', 'false']);
    button.click();
    expect([button.textContent, button.getAttribute('aria-pressed'), timeline.playing]).toEqual(['Pause', 'true', true]);
    loop.tick(400);
    button.click();
    expect([button.textContent, timeline.playing, t]).toEqual(['Play', false, 0.4]);
    expect(loop.running()).toBe(false);
    button.click();
    loop.tick(700);
    expect([button.textContent, button.getAttribute('aria-pressed'), t]).toEqual(['Play again', 'false', 1]);
    button.click();
    expect(t).toBe(0);
    timeline.dispose();
    expect(timeline.playing).toBe(false);
    button.click();
    expect(timeline.playing).toBe(false);
  });

  test('the step function is told about reduced motion', () => {
    const button = document.createElement('button');
    const loop = manualFrames();
    const seen: boolean[] = [];
    createTimeline({ button, labels: { play: 'Play', pause: 'Pause' }, frames: loop.frames, reducedMotion: () => true, step: (_dt, reduced) => (seen.push(reduced), false) });
    button.click();
    loop.tick(16);
    expect(seen).toEqual([true]);
    expect(button.getAttribute('aria-pressed')).toBe('false');
  });
});

describe('frameDt', () => {
  test('slow frames keep their real length, so a 4 s animation at 2 fps still ends after 4 s', () => {
    expect(frameDt(1680, 1000)).toBe(680);
    let clock = 0;
    let elapsed = 0;
    while (elapsed < 4000) {
      const now = clock + 680;
      elapsed += frameDt(now, clock);
      clock = now;
    }
    expect(clock).toBe(680 * Math.ceil(4000 / 680));
  });

  test('a gap longer than MAX_FRAME_DT_MS (a hidden tab) counts as MAX_FRAME_DT_MS', () => {
    expect(frameDt(60_000, 1000)).toBe(MAX_FRAME_DT_MS);
  });

  test('a clock that goes backwards gives 0, not a negative step', () => {
    expect(frameDt(900, 1000)).toBe(0);
  });
});

describe('createSweep', () => {
  const options = { max: 720, perSecond: 90, reducedStep: 45, reducedStepMs: 500, holdAt: 360, holdMs: 1000 };

  test('moves at its rate, stops exactly on holdAt for holdMs, then goes on to max and no further', () => {
    const sweep = createSweep(options);
    expect(sweep.advance(0, 1000, false)).toBe(90);
    expect(sweep.advance(350, 1000, false)).toBe(360); // would pass 360: stops on it
    expect(sweep.advance(360, 600, false)).toBeNull(); // holding
    expect(sweep.advance(360, 600, false)).toBeNull();
    expect(sweep.advance(360, 1000, false)).toBe(450);
    expect(sweep.advance(700, 1000, false)).toBe(720);
  });

  test('under reduced motion it jumps to the next multiple of the step, once per interval', () => {
    const sweep = createSweep(options);
    expect(sweep.advance(10, 300, true)).toBeNull();
    expect(sweep.advance(10, 300, true)).toBe(45);
    expect(sweep.advance(45, 500, true)).toBe(90);
    sweep.reset();
    expect(sweep.advance(315, 400, true)).toBeNull();
    expect(sweep.advance(315, 100, true)).toBe(360);
    expect(sweep.advance(360, 500, true)).toBeNull(); // the hold at 360° applies too
  });

  test('without holdAt it never holds', () => {
    const sweep = createSweep({ max: 1, perSecond: 0.25, reducedStep: 0.1, reducedStepMs: 450 });
    expect(sweep.advance(0.9, 1000, false)).toBe(1);
  });
});
