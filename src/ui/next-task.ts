/**
 * Resolves in a new task of the event loop (a microtask would run in the current one): work after
 * `await nextTask()` is a separate task, so the browser can paint and handle input in between, and
 * neither part counts as one long task.
 */
export function nextTask(): Promise<void> {
  return new Promise((resolve) => setTimeout(resolve, 0));
}

/** How long `afterNextPaint` waits for a frame at most (a hidden page draws none). */
export const PAINT_WAIT_MS = 100;

/**
 * Resolves in a task after the browser's next frame (so what is in the page now has been painted),
 * or after PAINT_WAIT_MS when no frame comes, as in a background tab.
 */
export function afterNextPaint(): Promise<void> {
  return untilOrTimeout(PAINT_WAIT_MS, (finish) => {
    if (typeof requestAnimationFrame === 'function') requestAnimationFrame(() => setTimeout(finish, 0));
  });
}

/**
 * Resolves when `start`'s `finish` is first called, or after `timeoutMs`, whichever comes first; the
 * clean-up `start` returns runs then (later calls of `finish` do nothing).
 */
function untilOrTimeout(timeoutMs: number, start: (finish: () => void) => (() => void) | void): Promise<void> {
  return new Promise((resolve) => {
    let settled = false;
    let cleanUp: (() => void) | void;
    const finish = (): void => {
      if (settled) return;
      settled = true;
      clearTimeout(timer);
      cleanUp?.();
      resolve();
    };
    const timer = setTimeout(finish, timeoutMs);
    cleanUp = start(finish);
    if (settled) cleanUp?.(); // finished inside start, before its clean-up was known
  });
}

/**
 * How long `afterFirstPaint` and `afterPainted` wait at most for the browser to report a paint (a
 * page that is not hidden paints; with SwiftShader the first paint reached the screen 1.2 s after
 * the navigation in a headless phone-sized run, so 500 ms was too short).
 */
export const FIRST_PAINT_WAIT_MS = 3000;

/** True in a background tab, which paints nothing: waiting for a paint there would only wait for the timeout. */
const hidden = (): boolean => typeof document !== 'undefined' && document.visibilityState === 'hidden';

/**
 * Resolves once the browser has reported the page's first contentful paint (at once if it already
 * has, as after a navigation inside the site), or after the next frame where it reports no paint
 * timing, or after FIRST_PAINT_WAIT_MS at most, or at once in a background tab (which paints nothing). Unlike
 * `afterNextPaint`, this waits until the paint is on the screen, not only until its frame has begun:
 * with a software GPU that comes tens of milliseconds later.
 */
export function afterFirstPaint(): Promise<void> {
  const reported = typeof PerformanceObserver === 'function' && (PerformanceObserver.supportedEntryTypes ?? []).includes('paint');
  if (!reported) return afterNextPaint();
  if (hidden() || performance.getEntriesByName('first-contentful-paint').length > 0) return Promise.resolve();
  return untilObserved('paint', (entry) => entry.name === 'first-contentful-paint');
}

/**
 * Resolves once `element`, which carries an `elementtiming` attribute, is on the screen, as the
 * browser's Element Timing reports it; where that is not reported, once the first contentful paint
 * is (`afterFirstPaint`); after FIRST_PAINT_WAIT_MS at most, at once in a background tab. For content added after the page's
 * first paint, whose own paint is the one that matters.
 */
export function afterPainted(element: Element): Promise<void> {
  const reported = typeof PerformanceObserver === 'function' && (PerformanceObserver.supportedEntryTypes ?? []).includes('element');
  if (!reported) return afterFirstPaint();
  if (hidden()) return Promise.resolve();
  return untilObserved('element', (entry) => (entry as PerformanceEntry & { element?: Element | null }).element === element);
}

/** Resolves once the browser reports an entry of `type` that `matches` (earlier ones included), or after FIRST_PAINT_WAIT_MS. */
function untilObserved(type: string, matches: (entry: PerformanceEntry) => boolean): Promise<void> {
  return untilOrTimeout(FIRST_PAINT_WAIT_MS, (finish) => {
    const observer = new PerformanceObserver((list) => {
      if (list.getEntries().some(matches)) finish();
    });
    observer.observe({ type, buffered: true });
    return () => observer.disconnect();
  });
}
