/** The ways the site yields to the browser: a new task, a task after the next frame, and after the first paint is on the screen. */
import { afterEach, beforeEach, describe, expect, test, vi } from 'vitest';
import { afterFirstPaint, afterNextPaint, afterPainted, FIRST_PAINT_WAIT_MS, nextTask, PAINT_WAIT_MS } from '../../../src/ui/next-task';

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

describe('afterFirstPaint', () => {
  // A stand-in for the browser's paint timing: the observer's callback and the entries reported so far.
  let report: ((names: string[]) => void) | null;
  let reported: string[];
  let disconnected: boolean;
  let frames: FrameRequestCallback[];
  class FakeObserver {
    static supportedEntryTypes = ['paint', 'longtask'];
    constructor(private readonly callback: (list: { getEntries(): { name: string }[]; getEntriesByName(name: string): { name: string }[] }) => void) {}
    observe(options: { type: string; buffered?: boolean }): void {
      expect(options).toEqual({ type: 'paint', buffered: true });
      // A PerformanceObserverEntryList of paint entries (the browser's has both methods).
      report = (names) => this.callback({ getEntries: () => names.map((name) => ({ name })), getEntriesByName: (name) => names.filter((n) => n === name).map((n) => ({ name: n })) });
    }
    disconnect(): void {
      disconnected = true;
    }
  }
  beforeEach(() => {
    vi.useFakeTimers();
    report = null;
    reported = [];
    disconnected = false;
    frames = [];
    vi.stubGlobal('PerformanceObserver', FakeObserver);
    vi.spyOn(performance, 'getEntriesByName').mockImplementation(((name: string) => reported.filter((n) => n === name)) as never);
    vi.stubGlobal('requestAnimationFrame', (cb: FrameRequestCallback) => frames.push(cb));
  });
  afterEach(() => {
    vi.useRealTimers();
    vi.unstubAllGlobals();
    vi.restoreAllMocks();
  });

  test('resolves at once when the first contentful paint was already reported (a navigation inside the site)', async () => {
    reported = ['first-paint', 'first-contentful-paint'];
    let resolved = false;
    void afterFirstPaint().then(() => (resolved = true));
    await Promise.resolve();
    expect(resolved).toBe(true);
    expect(report).toBeNull(); // nothing observed
  });

  test('otherwise waits for the first contentful paint (not the first paint alone), then stops observing', async () => {
    let resolved = false;
    void afterFirstPaint().then(() => (resolved = true));
    await vi.advanceTimersByTimeAsync(FIRST_PAINT_WAIT_MS / 2);
    expect(resolved).toBe(false);
    report!(['first-paint']);
    await Promise.resolve();
    expect(resolved).toBe(false);
    report!(['first-contentful-paint']);
    await Promise.resolve();
    expect(resolved).toBe(true);
    expect(disconnected).toBe(true);
  });

  test('goes on after FIRST_PAINT_WAIT_MS when no paint is ever reported', async () => {
    let resolved = false;
    void afterFirstPaint().then(() => (resolved = true));
    await vi.advanceTimersByTimeAsync(FIRST_PAINT_WAIT_MS - 1);
    expect(resolved).toBe(false);
    await vi.advanceTimersByTimeAsync(1);
    expect(resolved).toBe(true);
    expect(disconnected).toBe(true);
  });

  test('a browser without paint timing waits for the next frame instead', async () => {
    FakeObserver.supportedEntryTypes = ['longtask'];
    try {
      let resolved = false;
      void afterFirstPaint().then(() => (resolved = true));
      expect(frames).toHaveLength(1);
      frames.shift()!(0);
      await vi.advanceTimersByTimeAsync(0);
      expect(resolved).toBe(true);
    } finally {
      FakeObserver.supportedEntryTypes = ['paint', 'longtask'];
    }
  });
});

describe('afterPainted (Element Timing)', () => {
  let report: ((entries: { element: unknown }[]) => void) | null;
  let disconnected: boolean;
  class FakeObserver {
    static supportedEntryTypes = ['paint', 'element'];
    constructor(private readonly callback: (list: { getEntries(): unknown[] }) => void) {}
    observe(options: { type: string; buffered?: boolean }): void {
      expect(options).toEqual({ type: 'element', buffered: true });
      report = (entries) => this.callback({ getEntries: () => entries });
    }
    disconnect(): void {
      disconnected = true;
    }
  }
  beforeEach(() => {
    vi.useFakeTimers();
    report = null;
    disconnected = false;
    vi.stubGlobal('PerformanceObserver', FakeObserver);
  });
  afterEach(() => {
    vi.useRealTimers();
    vi.unstubAllGlobals();
  });

  test('resolves when this element is reported painted, not another one, then stops observing', async () => {
    const mine = { id: 'mine' } as unknown as Element;
    let resolved = false;
    void afterPainted(mine).then(() => (resolved = true));
    report!([{ element: { id: 'other' } }]);
    await vi.advanceTimersByTimeAsync(10);
    expect(resolved).toBe(false);
    report!([{ element: mine }]);
    await Promise.resolve();
    expect(resolved).toBe(true);
    expect(disconnected).toBe(true);
  });

  test('goes on after FIRST_PAINT_WAIT_MS when the paint is never reported', async () => {
    let resolved = false;
    void afterPainted({} as Element).then(() => (resolved = true));
    await vi.advanceTimersByTimeAsync(FIRST_PAINT_WAIT_MS - 1);
    expect(resolved).toBe(false);
    await vi.advanceTimersByTimeAsync(1);
    expect(resolved).toBe(true);
  });

  test('in a background tab it does not wait at all', async () => {
    vi.stubGlobal('document', { visibilityState: 'hidden' });
    let resolved = false;
    void afterPainted({} as Element).then(() => (resolved = true));
    await Promise.resolve();
    expect(resolved).toBe(true);
    expect(report).toBeNull();
  });
});
