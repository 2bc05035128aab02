/**
 * One play/pause control for every animated demo: the button's text and `aria-pressed` follow the
 * state, nothing starts by itself, and under `prefers-reduced-motion: reduce` the step function is
 * told so (it then jumps in big steps or to the end instead of moving smoothly).
 */

/** Runs `step(dtMs)` every frame until it returns false; returns a function that stops it. */
export type FrameLoop = (step: (dtMs: number) => boolean) => () => void;

/** Options of `createTimeline`. */
export interface TimelineOptions {
  /** The play/pause button (the timeline handles its clicks, text and `aria-pressed`). */
  readonly button: HTMLButtonElement;
  /** Button texts: while stopped, while playing, and (optional) once the end is reached. */
  readonly labels: { readonly play: string; readonly pause: string; readonly again?: string };
  /** Advances the animation by `dtMs`; `reduced` under reduced motion. Returns false at the end. */
  step(dtMs: number, reduced: boolean): boolean;
  /** True when the animation stands at its end (play then starts again from the beginning). */
  atEnd?(): boolean;
  /** Called when play starts (e.g. go back to the start when at the end). */
  onStart?(): void;
  /** Called after play stops, by pause, by the end, or by `stop()`. */
  onStop?(): void;
  /** The frame loop: the stage's `animate` for 3D demos (it renders each frame); default requestAnimationFrame. */
  readonly frames?: FrameLoop;
  /** Reduced motion (default: the media query). */
  readonly reducedMotion?: () => boolean;
}

/** A play/pause timeline. */
export interface Timeline {
  readonly playing: boolean;
  play(): void;
  /** Stops playing (no-op when stopped). */
  stop(): void;
  /** Brings the button's text in line with the state (after the demo moved the state itself). */
  sync(): void;
  /** Stops and detaches from the button. */
  dispose(): void;
}

/** True when the user asked the system for less motion. */
export function prefersReducedMotion(): boolean {
  return typeof matchMedia === 'function' && matchMedia('(prefers-reduced-motion: reduce)').matches;
}

/**
 * The longest step one frame may take, in ms. Animations follow the clock even when frames are slow
 * (software WebGL or a weak phone draws 1–4 frames a second, 250–1000 ms apart); a longer gap means the
 * page was hidden or blocked (requestAnimationFrame stops in a background tab), and the animation goes
 * on from where it was instead of jumping ahead by the time nobody saw.
 */
export const MAX_FRAME_DT_MS = 1000;

/** The step of one frame: the clock's time since the last frame, at most `MAX_FRAME_DT_MS`. */
export function frameDt(now: number, last: number): number {
  return Math.min(Math.max(0, now - last), MAX_FRAME_DT_MS);
}

/** A frame loop on requestAnimationFrame, for demos without a 3D stage (SVG). */
export const animationFrames: FrameLoop = (step) => {
  let last = performance.now();
  let request = requestAnimationFrame(function frame(now) {
    const dt = frameDt(now, last);
    last = now;
    if (step(dt)) request = requestAnimationFrame(frame);
    else request = 0;
  });
  return () => {
    if (request) cancelAnimationFrame(request);
    request = 0;
  };
};

/** Wires a play/pause button to an animation. */
export function createTimeline(options: TimelineOptions): Timeline {
  const frames = options.frames ?? animationFrames;
  const reduced = options.reducedMotion ?? prefersReducedMotion;
  let stopFrames: (() => void) | null = null;

  const sync = (): void => {
    const playing = stopFrames !== null;
    const { play, pause, again } = options.labels;
    options.button.textContent = playing ? pause : again && options.atEnd?.() ? again : play;
    options.button.setAttribute('aria-pressed', String(playing));
  };
  const stop = (): void => {
    if (!stopFrames) return;
    stopFrames();
    stopFrames = null;
    sync();
    options.onStop?.();
  };
  const play = (): void => {
    if (stopFrames) return;
    options.onStart?.();
    // Driven by the clock (dtMs), not by the frame count, so a slow device plays at the same speed.
    stopFrames = frames((dt) => {
      const more = options.step(dt, reduced());
      if (!more) {
        // The loop ends itself after this frame; only the bookkeeping is left.
        stopFrames = null;
        sync();
        options.onStop?.();
      }
      return more;
    });
    sync();
  };
  const onClick = (): void => (stopFrames ? stop() : play());
  options.button.addEventListener('click', onClick);
  sync();
  return {
    get playing() {
      return stopFrames !== null;
    },
    play,
    stop,
    sync,
    dispose() {
      stop();
      options.button.removeEventListener('click', onClick);
    },
  };
}

/** Options of `createSweep`. */
export interface SweepOptions {
  /** The swept value's end (it starts wherever it is, from 0 again once at the end). */
  readonly max: number;
  /** Units per second while playing. */
  readonly perSecond: number;
  /** Under reduced motion: jump by this much (to the next multiple of it) … */
  readonly reducedStep: number;
  /** … every this many milliseconds. */
  readonly reducedStepMs: number;
  /** Stop exactly on this value for `holdMs` on the way (e.g. 360°, where q = −q₀). */
  readonly holdAt?: number;
  readonly holdMs?: number;
}

/** A value swept from where it is to `max` by a timeline's `step`. */
export interface Sweep {
  /** Starts a new sweep (clears the hold and the reduced-motion carry). */
  reset(): void;
  /** The value after `dtMs` more, from `value`; `null` while it holds still (nothing to redraw). */
  advance(value: number, dtMs: number, reduced: boolean): number | null;
}

/**
 * The motion shared by the demos that play an angle up to an end (double-cover, hypersphere): steady
 * at `perSecond`, or in discrete jumps under reduced motion, stopping for a moment on `holdAt`.
 */
export function createSweep(options: SweepOptions): Sweep {
  let carry = 0;
  let hold = 0;
  return {
    reset() {
      carry = 0;
      hold = 0;
    },
    advance(value, dtMs, reduced) {
      if (hold > 0) {
        hold -= dtMs;
        return null;
      }
      let next: number;
      if (reduced) {
        carry += dtMs;
        if (carry < options.reducedStepMs) return null;
        carry = 0;
        next = Math.min(options.max, Math.floor(value / options.reducedStep + 1) * options.reducedStep);
      } else {
        next = Math.min(options.max, value + (options.perSecond * dtMs) / 1000);
      }
      const at = options.holdAt;
      if (at !== undefined && value < at && next >= at) {
        next = at;
        hold = options.holdMs ?? 0;
      }
      return next;
    },
  };
}

/** Options of `sweepTimeline`: the sweep, the button, and how to read and set the value. */
export interface SweepTimelineOptions extends SweepOptions, Pick<TimelineOptions, 'button' | 'labels' | 'frames'> {
  get(): number;
  /** Sets the value and redraws. */
  set(value: number): void;
  /** Called first when play starts (e.g. to stop another animation). */
  onStart?(): void;
}

/**
 * The options for a timeline (give them to `ctx.timeline`) that plays a value from where it is to
 * `max` with `createSweep`, from 0 again once it stands at the end.
 */
export function sweepTimeline(options: SweepTimelineOptions): TimelineOptions {
  const sweep = createSweep(options);
  return {
    button: options.button,
    labels: options.labels,
    frames: options.frames,
    atEnd: () => options.get() >= options.max,
    onStart() {
      options.onStart?.();
      sweep.reset();
      options.set(options.get() >= options.max ? 0 : options.get());
    },
    step(dt, reduced) {
      const next = sweep.advance(options.get(), dt, reduced);
      if (next !== null) options.set(next);
      return options.get() < options.max;
    },
  };
}
