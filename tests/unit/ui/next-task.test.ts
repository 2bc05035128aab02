/** The two ways the site yields to the browser: a new task, and a task after the next painted frame. */
import { afterEach, beforeEach, describe, expect, test, vi } from 'vitest';
import { afterNextPaint, nextTask, PAINT_WAIT_MS } from '../../../src/ui/next-task';

describe('nextTask', () => {
  test('resolves after the tasks already queued, not in the current one', async () => {
    const order: string[] = [];
    setTimeout(() => order.push('queued task'), 0);
    void Promise.resolve().then(() => order.push('microtask'));
    await nextTask();
    expect(order).toEqual(['microtask', 'queued task']);
  });
});

describe('afterNextPaint', () => {
  let frames: FrameRequestCallback[];
  beforeEach(() => {
    vi.useFakeTimers();
    frames = [];
    vi.stubGlobal('requestAnimationFrame', (cb: FrameRequestCallback) => frames.push(cb));
  });
  afterEach(() => {
    vi.useRealTimers();
    vi.unstubAllGlobals();
  });

  test('waits for the next frame, then resolves in a task after it', async () => {
    let resolved = false;
    void afterNextPaint().then(() => (resolved = true));
    await vi.advanceTimersByTimeAsync(PAINT_WAIT_MS / 2);
    expect(resolved).toBe(false); // no frame yet
    frames.shift()!(0);
    await Promise.resolve();
    expect(resolved).toBe(false); // not inside the frame callback itself
    await vi.advanceTimersByTimeAsync(0);
    expect(resolved).toBe(true);
  });

  test('a page that paints no frame (a background tab) goes on after PAINT_WAIT_MS', async () => {
    let resolved = false;
    void afterNextPaint().then(() => (resolved = true));
    await vi.advanceTimersByTimeAsync(PAINT_WAIT_MS - 1);
    expect(resolved).toBe(false);
    await vi.advanceTimersByTimeAsync(1);
    expect(resolved).toBe(true);
    frames.shift()?.(0); // a late frame changes nothing
    await vi.advanceTimersByTimeAsync(0);
    expect(resolved).toBe(true);
  });
});
