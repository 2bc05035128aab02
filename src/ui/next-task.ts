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
  return new Promise((resolve) => {
    let settled = false;
    const finish = (): void => {
      if (settled) return;
      settled = true;
      clearTimeout(timer);
      resolve();
    };
    const timer = setTimeout(finish, PAINT_WAIT_MS);
    if (typeof requestAnimationFrame === 'function') requestAnimationFrame(() => setTimeout(finish, 0));
  });
}
