// @vitest-environment happy-dom
/** The one play/pause helper: button text and aria-pressed follow the state; reduced motion is passed on. */
import { describe, expect, test } from 'vitest';
import { createTimeline, frameDt, MAX_FRAME_DT_MS, type FrameLoop } from '../../../src/scene/timeline';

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
